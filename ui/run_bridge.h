#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>
#include <memory>
#include <vector>

#include "core/metrics.h"
#include "core/step_response.h"
#include "rt_worker/sequence_checker.h"
#include "ui/frame_rate.h"
#include "ui/run_session.h"

namespace hil::ui {

// The bridge between the RT loop and the window: starts a RunSession, and on a QTimer
// (30–60 Hz) drains the live ring into one batch per tick, which it hands on with one signal
// (never one signal per sample). Notices the end of the run and says how it went.
class RunBridge : public QObject {
    Q_OBJECT
  public:
    enum class State { Idle, Running, Paused, Ended };
    static constexpr int kDefaultTickHz = 60;  // a screen's rate, where the window has no screen

    explicit RunBridge(QObject* parent = nullptr);
    ~RunBridge() override;

    // Starts a run of a validated config, recorded into a new file of the recordings folder;
    // false with *error in words if it cannot start, and then the previous run (its session,
    // summary and CSV) is left exactly as it was.
    bool start(const RunConfig& config, RunMode mode, QString* error);
    void pause();
    void resume();
    void stop();   // ends the run now; the CSV keeps every row so far
    void reset();  // ends any run and lets it go (its file stays): back to Idle, t = 0
    // A live change (gains, reference shape, parameters) for the running loop's mailbox, with the
    // lines the CSV logs for it ("key old -> new").
    bool post(const LiveSettings& settings, const std::vector<std::string>& description = {});

    // Where runs are recorded (created when needed). Default: the application's data folder
    // (QStandardPaths::AppDataLocation)/runs.
    static QString default_folder();
    void set_folder(const QString& folder) { folder_ = folder; }
    QString folder() const { return folder_; }
    // A running recording stops cleanly (the run is stopped, its CSV complete) when the disk
    // holding the folder has less than this free; a warning comes at twice that.
    void set_min_free_bytes(qint64 bytes) { min_free_bytes_ = bytes; }
    qint64 min_free_bytes() const { return min_free_bytes_; }
    qint64 free_bytes() const;  // on the folder's disk; -1 if unknown
    qint64 csv_bytes() const;   // the current run's file so far
    std::uint64_t csv_rows_so_far() const;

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
    // The step response so far (from the drained samples), for a step or square reference.
    StepResponse live_step() const { return step_.result(); }
    std::uint64_t ticks() const { return ticks_; }
    // The drain (and redraw) rate: the display's, stepped down when the window falls behind
    // (frame_rate.h); set_tick_hz holds one (gui-bench --tick-hz), set_display_hz follows a screen.
    void set_tick_hz(int hz);
    void set_display_hz(int hz);
    const FrameRate& frame_rate() const { return rate_; }

  signals:
    void state_changed(hil::ui::RunBridge::State state);
    // Once per timer tick: the samples drained since the last tick (may be empty).
    void samples_arrived(const std::vector<hil::Sample>& batch);
    void run_ended(const hil::app::RunSummary& summary);
    void run_reset();
    // The disk is filling: warning (the run goes on) or stopped (the recording was ended).
    void disk_low(const QString& message, bool stopped);

  private:
    void on_tick();
    void end_run();
    void drain();
    void set_state(State state);
    void check_disk();

    QString folder_ = default_folder();
    qint64 min_free_bytes_ = 200LL * 1024 * 1024;
    bool warned_disk_ = false;
    std::unique_ptr<RunSession> session_;
    QTimer timer_;
    FrameRate rate_{kDefaultTickHz};
    QElapsedTimer since_tick_;
    State state_ = State::Idle;
    std::vector<Sample>
        batch_;  // one tick's samples; grows to the largest tick, never reserved whole
    rt::SequenceChecker checker_;
    std::unique_ptr<MetricsAccumulator> metrics_;
    StepResponseAccumulator step_;
    double last_time_s_ = 0.0;
    std::uint64_t samples_seen_ = 0;
    std::uint64_t ticks_ = 0;
};

}  // namespace hil::ui
