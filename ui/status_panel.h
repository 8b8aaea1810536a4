#pragma once

#include <QElapsedTimer>
#include <QWidget>

#include "app/batch_run.h"
#include "app/run_config.h"
#include "ui/run_session.h"

class QFormLayout;
class QLabel;

namespace hil::ui {

class LatencyChart;
class RunBridge;

// The Status dock: real-time or not (and why), period, wake-up latency min/mean/p99/max,
// overruns (missed deadlines, ring overruns), end-stop hits, clipped time, what the plots and
// the CSV received, the run's metrics, and a latency histogram. Live while a run goes on (read
// from the engine's live counters, never from the RT thread's unsynchronised statistics).
class StatusPanel : public QWidget {
    Q_OBJECT
  public:
    enum Field {
        kState,
        kRealtime,
        kPeriod,
        kLatency,
        kOverruns,
        kEndstops,
        kClipped,
        kView,
        kCsv,
        kMetrics,
        kStep,   // a step or square reference's step response (hidden for other references)
        kBoard,  // a run on a Comedi board: which, its insnlists, clips, safe outputs (else hidden)
        kFieldCount
    };

    explicit StatusPanel(QWidget* parent = nullptr);

    void show_setup(const RunConfig& config, RunMode mode);  // before a run
    void show_live(const RunBridge& run);                    // each tick while running
    void show_result(const RunBridge& run);                  // once it ended

    QLabel* field(Field f) const { return fields_[f]; }
    LatencyChart* histogram() const { return histogram_; }

  private:
    void show_common(const RunBridge& run, bool final);
    void show_step_row(bool shown);

    QLabel* fields_[kFieldCount];
    QFormLayout* form_;
    LatencyChart* histogram_;
    QElapsedTimer histogram_age_;
    QElapsedTimer text_age_;
};

}  // namespace hil::ui
