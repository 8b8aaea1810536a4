// MainWindow: running — start, pause, resume, stop, reset, live changes, what the run says.
#include <QAction>
#include <QDateTime>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QStatusBar>

#include "app/config_json.h"
#include "app/json_reader.h"
#include "core/controllers/controller_info.h"
#include "core/controllers/replay.h"
#include "core/enum_names.h"
#include "core/units.h"
#include "ui/config_diff.h"
#include "ui/controller_panel.h"
#include "ui/exact_spin_box.h"
#include "ui/faults_panel.h"
#include "ui/main_window.h"
#include "ui/parameter_panel.h"
#include "ui/parameter_table_model.h"
#include "ui/plot_panel.h"
#include "ui/run_history.h"
#include "ui/run_panel.h"
#include "ui/runs_panel.h"
#include "ui/sensing_panel.h"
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
    connect(&run_, &RunBridge::samples_arrived, this, &MainWindow::on_samples);
    connect(&run_, &RunBridge::state_changed, this, &MainWindow::on_state);
    connect(&run_, &RunBridge::run_ended, this, &MainWindow::on_ended);
    connect(&run_, &RunBridge::disk_low, this, [this](const QString& message, bool stopped) {
        show_banner(message, stopped ? Severity::Error : Severity::Warning);
    });
    // A refused value in any field: said in the banner, with the range; nothing was applied.
    for (ExactSpinBox* box : findChildren<ExactSpinBox*>()) {
        connect(box, &ExactSpinBox::refused, this, [this](const QString& message) {
            show_banner(message, Severity::Error, BannerOwner::Edit);
        });
        // A value taken resolves an earlier refusal: its banner would only mislead now.
        connect(box, &ExactSpinBox::edited, this,
                [this] { action_succeeded(BannerOwner::Edit, {}); });
    }
    connect(run_panel_, &RunPanel::notice, this,
            [this](const QString& text) { statusBar()->showMessage(text, 10000); });
    connect(runs_panel_, &RunsPanel::export_requested, this, &MainWindow::export_run_dialog);
    connect(runs_panel_, &RunsPanel::keep_requested, this, &MainWindow::set_keep);
    connect(runs_panel_, &RunsPanel::folder_requested, this, [this] {
        const QString folder =
            QFileDialog::getExistingDirectory(this, "Recordings folder", run_.folder());
        if (!folder.isEmpty()) set_recordings_folder(folder);
    });
    connect(controller_, &ControllerPanel::recording_chosen, this, &MainWindow::check_recording);
    // Anything edited: the title's unsaved mark follows.
    connect(controller_, &ControllerPanel::changed, this, &MainWindow::update_title);
    connect(reference_, &WaveEditor::changed, this, &MainWindow::update_title);
    connect(parameters_, &ParameterPanel::changed, this, &MainWindow::update_title);
    connect(run_panel_, &RunPanel::changed, this, &MainWindow::update_title);
}

bool MainWindow::start_run() {
    QStringList errors;
    const auto config = checked_config(&errors);
    if (!config) {
        show_banner("Cannot start, the setup has problems:\n" + errors.join("\n"), Severity::Error);
        return false;
    }
    if (!make_room_for_a_run()) return false;
    QString error;
    // The previous run, its plots and its CSV stay as they are unless the new one starts.
    if (!run_.start(*config, run_panel_->mode(), &error)) {
        show_banner("Cannot start: " + error +
                        (run_.session() ? "\nThe previous run is kept as it was." : ""),
                    Severity::Error);
        return false;
    }
    history_->make_room(1);
    live_json_ = app::config_to_json(*config);
    ++run_number_;
    plots_->clear();
    plots_->set_two_chamber(config->plant_model == PlantKind::TwoChamber);
    plots_->set_controller(config->controller);
    start_fault_events(*config);
    plots_->set_estimates(config->observer.kind != ObserverKind::None);
    show_current_figures(QString("Run %1 (running)").arg(run_number_), nullptr);
    warned_endstop_ = false;
    show_banner({}, Severity::Info);
    statusBar()->showMessage(running_text());
    return true;
}

QString MainWindow::running_text() const {
    return run_panel_->mode().paced ? "running in real time" : "running free (as fast as it goes)";
}

void MainWindow::pause_run() { run_.pause(); }
void MainWindow::resume_run() { run_.resume(); }
void MainWindow::stop_run() { run_.stop(); }

void MainWindow::reset_run() {
    if (run_.active() && asks_before_discarding_ &&
        ask("Reset during a run",
            "A run is going on. Stop it and clear the plots? The run so far is kept in the Runs "
            "history.",
            {"Stop and reset", "Cancel"}) != 0)
        return;
    if (run_.active()) {
        run_.stop();  // kept in the run history, not thrown away
        statusBar()->showMessage("the run was stopped and kept in the Runs history: " +
                                 run_.csv_path());
    }
    run_.reset();
    plots_->clear();
    show_banner({}, Severity::Info);
    refresh_setup_status();
}

QString MainWindow::card_scaling_change(const RunConfig& edited) const {
    // The card model scales its channels from k_v, i_max and ω_v when the run starts
    // (daq/channel_map.h: x_v ↔ ±k_v·i_max, ẋ_v ↔ ±k_v·i_max·ω_v, u ↔ ±i_max on ±10 V); the
    // loop cannot rescale them live, so a change of those is refused rather than half applied.
    const RunSession* session = run_.session();
    if (!session || session->config().daq.backend == daq::Backend::Ideal) return {};
    const PlantParameters& running = session->config().plant;
    QStringList changed;
    if (edited.plant.k_v != running.k_v) changed << "k_v";
    if (edited.plant.i_max != running.i_max) changed << "i_max";
    if (edited.plant.omega_v != running.omega_v) changed << "omega_v";
    if (changed.isEmpty()) return {};
    return changed.join(", ") + " set the scaling of the card model's channels (daq.backend \"" +
           app::qt_name(session->config().daq.backend) +
           "\"), fixed when the run starts: stop the run and start it again to use the new value";
}

void MainWindow::post_live() {
    if (!run_.active()) {
        refresh_setup_status();
        return;
    }
    QStringList errors;
    const auto config = checked_config(&errors);
    if (!config) {
        show_banner("Not sent to the running loop:\n" + errors.join("\n"), Severity::Error,
                    BannerOwner::Edit);
        return;
    }
    if (const QString fixed = card_scaling_change(*config); !fixed.isEmpty()) {
        show_banner("Not sent to the running loop: " + fixed, Severity::Error, BannerOwner::Edit);
        return;
    }
    const QJsonObject now = app::config_to_json(*config);
    const std::vector<std::string> changes = config_changes(live_json_, now);
    if (changes.empty()) return;  // nothing new for the loop (e.g. Enter on the same value)
    run_.post(live_settings(*config), changes);
    live_json_ = now;
    action_succeeded(BannerOwner::Edit,
                     QString("live change sent to the loop at t ≈ %1 s (marked on the plots)")
                         .arg(run_.last_time_s(), 0, 'f', 3));
}

void MainWindow::on_samples(const std::vector<Sample>& batch) {
    plots_->append(batch);
    on_fault_samples(batch);
    plots_->refresh();
    status_->show_live(run_);
    for (const Sample& s : batch) {
        if (!s.endstop_hit) continue;
        const RunMetrics m = run_.live_metrics();
        show_banner(QString("End stop hit at t = %1 s (θ = %2°): the joint is held at the stop; %3 "
                            "hit(s) so far. "
                            "The run goes on; reduce the amplitude or check the gains.")
                        .arg(s.t_s, 0, 'f', 3)
                        .arg(s.theta_rad * kDegPerRad, 0, 'f', 1)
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

void MainWindow::on_state(RunBridge::State state) {
    run_panel_->set_state(state);
    update_run_actions();
    const bool active = run_.active();
    controller_->set_running(active);
    reference_->set_running(active);
    faults_->set_running(active);
    sensing_->set_running(active);
    plots_->set_overlay_dashes(state != RunBridge::State::Running);
    if (state == RunBridge::State::Running || state == RunBridge::State::Paused)
        status_->show_live(run_);
    // The status bar tells the state the loop is in now, not the one it started in.
    if (state == RunBridge::State::Paused)
        statusBar()->showMessage(QString("paused at t = %1 s: Resume (F7) goes on from there")
                                     .arg(run_.last_time_s(), 0, 'f', 3));
    else if (state == RunBridge::State::Running && was_paused_)
        statusBar()->showMessage(running_text());
    was_paused_ = state == RunBridge::State::Paused;
}

// "Run 3 · preset paper_backstepping_2 · backstepping k_1 200, k_2 200, ... · 14:02:11": what
// tells runs apart in the Runs list, the compare table and the overlay's legend.
namespace {

QString run_label(int number, const QString& source, const RunConfig& config,
                  const QDateTime& when) {
    const ControllerInfo& info = controller_info(config.controller);
    const GainValues& values = config.gains.get(config.controller);
    QStringList gains;
    for (const GainInfo& g : info.gains)
        gains << QString::fromUtf8(g.symbol.data(), qsizetype(g.symbol.size())) + " " +
                     QString::number(values[g.member], 'g', 6);
    QString text = QString("Run %1").arg(number);
    if (!source.isEmpty()) text += " · " + source;
    text += " · " + QString::fromUtf8(info.json_name.data(), qsizetype(info.json_name.size()));
    if (!gains.isEmpty()) text += " " + gains.join(", ");
    return text + " · " + when.toString("HH:mm:ss");
}

}  // namespace

void MainWindow::on_ended(const app::RunSummary& summary) {
    RunRecord record;
    record.csv_path = run_.csv_path();
    record.started = QDateTime::currentDateTime();
    record.config = run_.session()->config();
    record.summary = summary;
    record.label = run_label(run_number_, title_source_, *record.config,
                             QFileInfo(record.csv_path).lastModified());
    history_->add(record);
    runs_panel_->select(history_->size() - 1);
    show_current_figures(record.label, &summary);
    show_fault_report(summary);
    plots_->refresh();
    status_->show_result(run_);
    const QString rows = QString("%1 rows").arg(summary.csv_rows);
    const char* ended[] = {"Finished", "Failed",      "CSV incomplete", "Stopped",
                           "Failed",   "Safety stop", "DAQ failed",     "Plant failed"};
    static_assert(std::size(ended) == std::size_t(app::RunOutcome::PlantFailed) + 1,
                  "one word per RunOutcome, in its order");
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
        case app::RunOutcome::SafetyStop:
        case app::RunOutcome::DaqFailed:
        case app::RunOutcome::PlantFailed:
            show_banner(QString::fromStdString(summary.message) + ". The CSV keeps the " + rows +
                            " (File ▸ Export CSV).",
                        Severity::Error);
            break;
    }
}

void MainWindow::update_run_actions() {
    // The menu's actions are enabled exactly when the Run panel's buttons are.
    const QPushButton* buttons[] = {run_panel_->start_button(), run_panel_->pause_button(),
                                    run_panel_->resume_button(), run_panel_->stop_button(),
                                    run_panel_->reset_button()};
    for (int i = 0; i < run_actions_.size() && i < 5; ++i)
        run_actions_[i]->setEnabled(buttons[i]->isEnabled());
}

void MainWindow::check_recording() {
    QStringList errors;
    const auto config = checked_config(&errors);
    const QStringList refused = errors.filter("controller.replay");
    if (!refused.isEmpty()) {
        show_banner("The recording cannot be replayed:\n" + refused.join("\n"), Severity::Error,
                    BannerOwner::Edit);
        return;
    }
    QString what = "replay: " + controller_->recording()->text();
    if (config && config->replay.track) {
        const ReplayTrack& track = *config->replay.track;
        what += QString(", %1 rows at %2 s (%3 s)")
                    .arg(track.u_a.size())
                    .arg(track.dt_s)
                    .arg(track.covered_s());
    }
    action_succeeded(BannerOwner::Edit, what);
}

void MainWindow::refresh_setup_status() {
    if (run_.active()) return;
    if (run_.state() == RunBridge::State::Idle)
        status_->show_setup(edited_config(), run_panel_->mode());
}

}  // namespace hil::ui
