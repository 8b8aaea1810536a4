// MainWindow: running — start, pause, resume, stop, reset, live changes, what the run says.
#include <QLabel>
#include <QStatusBar>

#include "ui/controller_panel.h"
#include "ui/main_window.h"
#include "ui/parameter_panel.h"
#include "ui/parameter_table_model.h"
#include "ui/plot_panel.h"
#include "ui/run_panel.h"
#include "ui/status_panel.h"
#include "ui/wave_editor.h"

namespace hil::ui {

void MainWindow::connect_panels() {
    connect(run_panel_, &RunPanel::start_requested, this, &MainWindow::start_run);
    connect(run_panel_, &RunPanel::pause_requested, this, &MainWindow::pause_run);
    connect(run_panel_, &RunPanel::resume_requested, this, &MainWindow::resume_run);
    connect(run_panel_, &RunPanel::stop_requested, this, &MainWindow::stop_run);
    connect(run_panel_, &RunPanel::reset_requested, this, &MainWindow::reset_run);
    connect(run_panel_, &RunPanel::changed, this, &MainWindow::refresh_setup_status);
    // Live settings: gains, the reference's values and the parameters reach a running loop.
    connect(controller_, &ControllerPanel::gains_changed, this, &MainWindow::post_live);
    connect(reference_, &WaveEditor::changed, this, &MainWindow::post_live);
    connect(parameters_, &ParameterPanel::changed, this, &MainWindow::post_live);
    connect(&run_, &RunController::samples_arrived, this, &MainWindow::on_samples);
    connect(&run_, &RunController::state_changed, this, &MainWindow::on_state);
    connect(&run_, &RunController::run_ended, this, &MainWindow::on_ended);
}

bool MainWindow::start_run() {
    QStringList errors;
    const auto config = checked_config(&errors);
    if (!config) {
        show_banner("Cannot start, the setup has problems:\n" + errors.join("\n"), Severity::Error);
        return false;
    }
    plots_->clear();
    plots_->set_two_chamber(config->plant_model == PlantKind::TwoChamber);
    plots_->set_controller(config->controller);
    warned_endstop_ = false;
    QString error;
    if (!run_.start(*config, run_panel_->mode(), &error)) {
        show_banner("Cannot start: " + error, Severity::Error);
        return false;
    }
    show_banner({}, Severity::Info);
    statusBar()->showMessage(run_panel_->mode().paced ? "running in real time"
                                                      : "running free (as fast as it goes)");
    return true;
}

void MainWindow::pause_run() { run_.pause(); }
void MainWindow::resume_run() { run_.resume(); }
void MainWindow::stop_run() { run_.stop(); }

void MainWindow::reset_run() {
    run_.reset();
    plots_->clear();
    show_banner({}, Severity::Info);
    refresh_setup_status();
}

void MainWindow::post_live() {
    if (!run_.active()) {
        refresh_setup_status();
        return;
    }
    QStringList errors;
    const auto config = checked_config(&errors);
    if (!config) {
        show_banner("Not sent to the running loop:\n" + errors.join("\n"), Severity::Error);
        return;
    }
    run_.post(live_settings(*config));
    statusBar()->showMessage(
        QString("live change sent to the loop at t ≈ %1 s (marked on the plots)")
            .arg(run_.last_time_s(), 0, 'f', 3),
        5000);
}

void MainWindow::on_samples(const std::vector<Sample>& batch) {
    plots_->append(batch);
    plots_->refresh();
    status_->show_live(run_);
    for (const Sample& s : batch) {
        if (!s.endstop_hit) continue;
        const RunMetrics m = run_.live_metrics();
        show_banner(QString("End stop hit at t = %1 s (θ = %2°): the joint is held at the stop; %3 "
                            "hit(s) so far. "
                            "The run goes on; reduce the amplitude or check the gains.")
                        .arg(s.t_s, 0, 'f', 3)
                        .arg(s.theta_rad * 180.0 / 3.141592653589793, 0, 'f', 1)
                        .arg(m.endstop_hits),
                    Severity::Warning);
        warned_endstop_ = true;
    }
    if (run_.view_lost() && !warned_endstop_) {
        show_banner(QString("The plots missed %1 samples (the window fell behind the loop); the "
                            "CSV is unaffected.")
                        .arg(run_.view_lost()),
                    Severity::Warning);
    }
}

void MainWindow::on_state(RunController::State state) {
    run_panel_->set_state(state);
    const bool active = run_.active();
    controller_->set_running(active);
    reference_->set_running(active);
    if (state == RunController::State::Running || state == RunController::State::Paused)
        status_->show_live(run_);
}

void MainWindow::on_ended(const app::RunSummary& summary) {
    plots_->refresh();
    status_->show_result(run_);
    const QString rows = QString("%1 rows").arg(summary.csv_rows);
    const char* ended[] = {"Finished", "Failed", "CSV incomplete", "Stopped",
                           "Failed"};  // RunOutcome's order
    run_panel_->state_label()->setText(ended[static_cast<int>(summary.outcome)]);
    switch (summary.outcome) {
        case app::RunOutcome::Completed:
            if (!warned_endstop_) show_banner({}, Severity::Info);
            statusBar()->showMessage("run finished: " + rows + " ready for File ▸ Export CSV");
            break;
        case app::RunOutcome::Interrupted:
            statusBar()->showMessage("run stopped: " + rows + " ready for File ▸ Export CSV");
            break;
        case app::RunOutcome::NonFinite:
            show_banner("The run stopped: " + QString::fromStdString(summary.message) +
                            ". The CSV keeps the " + rows +
                            " before it (File ▸ Export CSV). Check the parameters and gains.",
                        Severity::Error);
            break;
        case app::RunOutcome::CsvFailed:
            show_banner("The run's CSV is incomplete: " + QString::fromStdString(summary.message),
                        Severity::Error);
            break;
        case app::RunOutcome::Failed:
            show_banner("The run failed: " + QString::fromStdString(summary.message),
                        Severity::Error);
            break;
    }
}

void MainWindow::refresh_setup_status() {
    if (run_.active()) return;
    if (run_.state() == RunController::State::Idle)
        status_->show_setup(edited_config(), run_panel_->mode());
}

}  // namespace hil::ui
