#pragma once

#include <QDialog>
#include <memory>
#include <optional>

#include "app/run_config.h"
#include "app/tuner.h"
#include "ui/background_work.h"

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace hil::ui {

// Run ▸ Tune…: `hilbench tune` on the window's config (every gain of its controller), on a
// thread of its own (never the GUI thread, never the RT thread), with progress, Cancel and
// Apply, which hands the tuned gains to the window (applied()) for its controller panel.
class TuneDialog : public QDialog {
    Q_OBJECT
  public:
    explicit TuneDialog(const RunConfig& config, QWidget* parent = nullptr);

    QComboBox* objective() const { return objective_; }
    QSpinBox* max_evals() const { return max_evals_; }
    QPushButton* start_button() const { return start_; }
    QPushButton* cancel_button() const { return cancel_; }
    QPushButton* apply_button() const { return apply_; }
    QLabel* progress_label() const { return label_; }
    bool running() const { return work_.running(); }
    const std::optional<app::TuneResult>& result() const { return result_; }

  signals:
    void applied(ControllerKind kind, const GainValues& gains);
    void finished_tuning();

  private:
    void start();
    void on_progress(const app::TuneProgress& p);
    void on_finished(const app::TuneResult& r);

    RunConfig config_;
    std::unique_ptr<app::Tuner> tuner_;
    std::optional<app::TuneResult> result_;
    QComboBox* objective_;
    QSpinBox* max_evals_;
    QProgressBar* bar_;
    QLabel* label_;
    QPushButton* start_;
    QPushButton* cancel_;
    QPushButton* apply_;
    BackgroundWork work_;  // last: cancelled and joined before tuner_ goes
};

}  // namespace hil::ui
