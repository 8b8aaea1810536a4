#pragma once

#include <QObject>
#include <QString>
#include <QTemporaryDir>
#include <QTimer>
#include <memory>
#include <vector>

#include "core/metrics.h"
#include "rt_worker/sequence_checker.h"
#include "ui/run_session.h"

namespace hil::ui {

// The bridge between the RT loop and the window: starts a RunSession, and on a QTimer
// (30–60 Hz) drains the live ring into one batch per tick, which it hands on with one signal
// (never one signal per sample). Notices the end of the run and says how it went.
class RunController : public QObject {
    Q_OBJECT
  public:
    enum class State { Idle, Running, Paused, Ended };
    static constexpr int kDefaultTickHz = 40;  // 30–60 Hz; 40 leaves the RT loop more room

    explicit RunController(QObject* parent = nullptr);
    ~RunController() override;

    // Starts a run of a validated config; false with *error in words if it cannot start.
    bool start(const RunConfig& config, RunMode mode, QString* error);
    void pause();
    void resume();
    void stop();   // ends the run now; the CSV keeps every row so far
    void reset();  // ends any run and forgets it: back to Idle, t = 0
    // A live change (gains, reference shape, parameters) for the running loop's mailbox.
    bool post(const LiveSettings& settings);

    State state() const { return state_; }
    bool active() const { return state_ == State::Running || state_ == State::Paused; }
    RunSession* session() { return session_.get(); }
    const RunSession* session() const { return session_.get(); }
    // The recorder's CSV of the last run (complete once the run has ended).
    QString csv_path() const;
    const app::RunSummary* summary() const;  // once Ended

    // What the view has seen of this run (from the drained samples).
    double last_time_s() const { return last_time_s_; }
    std::uint64_t samples_seen() const { return samples_seen_; }
    std::uint64_t view_lost() const { return checker_.lost(); }
    std::uint64_t live_ring_overruns() const {
        return session_ && session_->engine().live_ring()
                   ? session_->engine().live_ring()->overruns()
                   : 0;
    }
    const RunMetrics live_metrics() const { return metrics_ ? metrics_->result() : RunMetrics{}; }
    std::uint64_t ticks() const { return ticks_; }
    void set_tick_hz(int hz) { timer_.setInterval(1000 / hz); }

  signals:
    void state_changed(hil::ui::RunController::State state);
    // Once per timer tick: the samples drained since the last tick (may be empty).
    void samples_arrived(const std::vector<hil::Sample>& batch);
    void run_ended(const hil::app::RunSummary& summary);
    void run_reset();

  private:
    void on_tick();
    void end_run();
    void drain();
    void set_state(State state);

    QTemporaryDir dir_;
    std::unique_ptr<RunSession> session_;
    QTimer timer_;
    State state_ = State::Idle;
    std::vector<Sample> batch_;
    rt::SequenceChecker checker_;
    std::unique_ptr<MetricsAccumulator> metrics_;
    double last_time_s_ = 0.0;
    std::uint64_t samples_seen_ = 0;
    std::uint64_t ticks_ = 0;
};

}  // namespace hil::ui
