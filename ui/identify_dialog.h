#pragma once

#include <QDialog>
#include <QStringList>
#include <memory>
#include <optional>

#include "app/identify.h"
#include "app/run_config.h"
#include "ui/background_work.h"

class QCheckBox;
class QCustomPlot;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace hil::ui {

class ExactSpinBox;

// Run ▸ Identify from recording…: `hilbench identify` on a recording, from the window's config
// (its plant parameters as the starts), on a thread of its own with progress and Cancel; the
// report's estimates in a table, θ measured against simulated in a plot, and Apply, which hands
// the fitted plant parameters to the window (applied()) for its Parameters dock.
class IdentifyDialog : public QDialog {
    Q_OBJECT
  public:
    // folder: where Browse… starts (the window's recordings folder).
    IdentifyDialog(const RunConfig& base, const QString& folder, QWidget* parent = nullptr);

    QLineEdit* recording() const { return recording_; }
    QLineEdit* params() const { return params_; }
    QLineEdit* validation() const { return validation_; }  // optional: a second recording
    ExactSpinBox* segment() const { return segment_; }     // multiple shooting's segment, s
    QPushButton* start_button() const { return start_; }
    QPushButton* cancel_button() const { return cancel_; }
    QPushButton* apply_button() const { return apply_; }
    QCheckBox* also_model() const { return also_model_; }
    QLabel* progress_label() const { return label_; }
    QTableWidget* table() const { return table_; }
    QCustomPlot* plot() const { return plot_; }
    bool running() const { return work_.running(); }
    const std::optional<app::IdentifyOutcome>& outcome() const { return outcome_; }

  signals:
    // The fitted plant parameters (offsets are not: they belong to the sensors); also_model:
    // into the controller's model as well where it has values of its own.
    void applied(const std::vector<ident::Estimate>& estimates, bool also_model,
                 const QString& recording);
    void finished_fitting();

  private:
    void browse(QLineEdit* field, const QString& title);
    void start();
    void on_progress(const app::IdentifyProgress& p);
    void on_finished(std::optional<app::IdentifyOutcome> outcome, const QStringList& errors);
    void show_outcome(const app::IdentifyOutcome& o);

    RunConfig base_;
    QString folder_;
    std::optional<app::IdentifyOutcome> outcome_;
    QLineEdit* recording_;
    QLineEdit* params_;
    QLineEdit* validation_;
    ExactSpinBox* segment_;
    QLabel* label_;
    QTableWidget* table_;
    QCustomPlot* plot_;
    QCheckBox* also_model_;
    QPushButton* start_;
    QPushButton* cancel_;
    QPushButton* apply_;
    BackgroundWork work_;  // last: cancelled and joined before anything the fit reads goes
};

}  // namespace hil::ui
