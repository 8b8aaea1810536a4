// MainWindow: the Faults dock — its edits, Inject now, and a run's fault and safety events on
// the plots and in the dock's list.
#include <QStatusBar>
#include <algorithm>
#include <cmath>

#include "app/json_reader.h"
#include "ui/fault_list_editor.h"
#include "ui/faults_panel.h"
#include "ui/main_window.h"
#include "ui/plot_panel.h"
#include "ui/run_panel.h"

namespace hil::ui {

namespace {

bool theta_sensor_fault(const FaultList& faults) {
    for (std::size_t i = 0; i < faults.count; ++i)
        if (faults.items[i].target == FaultTarget::of(Sensor::theta)) return true;
    return false;
}

}  // namespace

void MainWindow::connect_faults() {
    connect(faults_, &FaultsPanel::changed, this, &MainWindow::update_title);
    connect(faults_, &FaultsPanel::changed, this, &MainWindow::refresh_setup_status);
    // An accepted edit of the tab supersedes its earlier refusal: that banner goes.
    connect(faults_, &FaultsPanel::changed, this,
            [this] { action_succeeded(BannerOwner::Faults, {}); });
    connect(faults_, &FaultsPanel::refused, this, [this](const QString& message) {
        show_banner(message, Severity::Error, BannerOwner::Faults);
    });
    connect(faults_, &FaultsPanel::inject_requested, this, [this](const FaultSpec& fault) {
        QString error;
        if (!inject_fault(fault, &error)) {
            faults_->faults()->show_message(error, true);
            show_banner(error, Severity::Error, BannerOwner::Faults);
        } else {
            action_succeeded(BannerOwner::Faults, {});  // inject_fault said what it did
        }
    });
    // The pressure sensors a fault may name follow the plant model (p1, p2 or p_L).
    connect(run_panel_, &RunPanel::changed, this,
            [this] { faults_->set_plant_model(edited_config().plant_model); });
}

bool MainWindow::inject_fault(const FaultSpec& fault, QString* error) {
    RunSession* session = run_.session();
    if (!run_.active() || !session) {
        *error =
            "Not injected: Inject now acts on a running loop; start a run first (a fault for "
            "the next run goes in the list with Add)";
        return false;
    }
    const std::size_t index = session->fault_count();
    const QString name = fault_text(index, fault);
    const std::string logged =
        (name + " injected (from this period to the end of the run)").toStdString();
    if (index >= kMaxFaults || !session->inject(fault, logged)) {
        *error = QString("Not injected: the run has %1 faults already, at most %1 are allowed")
                     .arg(kMaxFaults);
        return false;
    }
    run_faults_.add(fault);
    if (fault.target == FaultTarget::of(Sensor::theta)) plots_->set_measured_theta(true);
    faults_->faults()->show_message(
        name + " sent to the loop at t ≈ " + QString::number(run_.last_time_s(), 'f', 3) +
            " s: it takes effect at the next period (marked on the plots)",
        false);
    statusBar()->showMessage(name + " injected", 5000);
    return true;
}

void MainWindow::start_fault_events(const RunConfig& config) {
    run_faults_ = config.faults;
    seen_faults_ = 0;
    seen_safety_ = false;
    faults_->clear_events();
    plots_->set_measured_theta(theta_sensor_fault(config.faults));
}

void MainWindow::on_fault_samples(const std::vector<Sample>& batch) {
    // Each fault's bit coming on or going off in faults_active, and the safety flag coming on:
    // the period they happened in, as the CSV's columns show it.
    for (const Sample& s : batch) {
        const std::uint32_t began = s.faults_active & ~seen_faults_;
        const std::uint32_t cleared = seen_faults_ & ~s.faults_active;
        for (std::size_t i = 0; i < run_faults_.count; ++i) {
            const std::uint32_t bit = 1u << i;
            if (!((began | cleared) & bit)) continue;
            const bool on = began & bit;
            plots_->add_event(s.t_s, on ? PlotPanel::Event::FaultOn : PlotPanel::Event::FaultOff);
            faults_->add_event(
                s.t_s, fault_text(i, run_faults_.items[i]) + (on ? " took effect" : " cleared"));
        }
        seen_faults_ = s.faults_active;
        if (s.safety && !seen_safety_) {
            plots_->add_event(s.t_s, PlotPanel::Event::Safety);
            faults_->add_event(s.t_s, "safety: a rule is violated (named at the end of the run)");
        }
        seen_safety_ = s.safety;
    }
}

void MainWindow::show_fault_report(const app::RunSummary& summary) {
    faults_->show_report(summary.engine.faults, summary.engine.safety);
    // A rule that fired while another was still violated left the samples' flag at 1: its
    // marker comes from the summary (within the plots' kept history).
    const QVector<double> marked = plots_->event_marks_s();
    const double half_period = 0.5 * run_.session()->config().control_period_s;
    const double kept_from = plots_->last_time_s() - PlotPanel::kHistoryS;
    const SafetyReport& safety = summary.engine.safety;
    for (std::size_t i = 0; i < safety.count; ++i) {
        const double t = safety.events[i].t_s;
        const bool known = std::any_of(marked.begin(), marked.end(),
                                       [&](double m) { return std::abs(m - t) < half_period; });
        if (!known && t >= kept_from) plots_->add_event(t, PlotPanel::Event::Safety);
    }
}

}  // namespace hil::ui
