// MainWindow: comparing runs — an earlier run of the history, or a run's CSV from disk, drawn
// faded on the plots with its figures beside the current run's.
#include <QFileDialog>
#include <QFileInfo>
#include <QSettings>
#include <QStatusBar>

#include "app/step_response_summary.h"
#include "ui/compare_table.h"
#include "ui/main_window.h"
#include "ui/plot_panel.h"
#include "ui/run_history.h"
#include "ui/run_trace.h"
#include "ui/runs_panel.h"
#include "ui/xy_plot.h"

namespace hil::ui {

namespace {

// A run's figures: its summary's when it has one, else read off its CSV (t_ss as `t_ss_s`).
CompareTable::Row row_of(const RunRecord& record, const RunTrace& trace, double t_ss_s) {
    CompareTable::Row row{record.label, {}, {}};
    if (record.summary) {
        row.metrics = record.summary->metrics();
        row.step = record.summary->step;
    } else {
        row.metrics = trace.metrics(t_ss_s);
        const StepResponse step = trace.step_response();
        if (step.valid) row.step = step;
    }
    return row;
}

}  // namespace

void MainWindow::connect_compare() {
    connect(runs_panel_, &RunsPanel::overlay_requested, this, [this](int index) {
        QString error;
        if (!overlay_run(index, &error))
            show_banner(error, Severity::Error, BannerOwner::Overlay);
        else
            action_succeeded(BannerOwner::Overlay, "Overlaid " + history_->runs()[index].label);
    });
    connect(runs_panel_, &RunsPanel::open_csv_requested, this, [this] {
        const QString path =
            QFileDialog::getOpenFileName(this, "Overlay a run's CSV", run_.folder(), "CSV (*.csv)");
        if (!path.isEmpty()) overlay_csv_file(path);
    });
    connect(runs_panel_, &RunsPanel::clear_overlay_requested, this, &MainWindow::clear_overlay);
}

void MainWindow::overlay_csv_file(const QString& path) {
    QString error;
    if (!open_overlay_csv(path, &error))
        show_banner(error, Severity::Error, BannerOwner::Overlay);
    else
        action_succeeded(BannerOwner::Overlay, "Overlaid " + path);
}

bool MainWindow::overlay_run(int index, QString* error) {
    if (index < 0 || index >= history_->size()) {
        *error = "No such run in the history";
        return false;
    }
    const RunRecord& record = history_->runs()[index];
    const auto trace = read_run_trace(record.csv_path, record.label, error);
    if (!trace) {
        *error = "Cannot overlay " + record.label + ": " + *error;
        return false;
    }
    plots_->set_overlay(*trace);
    xy_->set_overlay(&*trace);
    compare_->set_overlay(row_of(record, *trace, edited_config().t_ss_s));
    statusBar()->showMessage("overlay: " + record.label + " (faded on the plots)", 5000);
    return true;
}

bool MainWindow::add_run_from_disk(const QString& path, const QString& label, QString* error) {
    const auto trace = read_run_trace(path, label, error);
    if (!trace) return false;  // refused before it joins the history
    RunRecord record;
    record.csv_path = QFileInfo(path).absoluteFilePath();
    record.label = label;
    record.started = QFileInfo(path).lastModified();
    record.from_disk = true;
    record.disk_metrics = trace->metrics(edited_config().t_ss_s);  // as the compare table has it
    history_->add(record);
    return true;
}

bool MainWindow::open_overlay_csv(const QString& path, QString* error) {
    if (!add_run_from_disk(path, QFileInfo(path).fileName() + " (from disk)", error)) return false;
    runs_panel_->select(history_->size() - 1);
    return overlay_run(history_->size() - 1, error);
}

namespace {

constexpr char kLastSession[] = " (last session)";

// "Run 1 (last session) · preset ...": marked at the front, where the Run column shows it (this
// session numbers its runs from 1 too).
QString last_session_label(const QString& label) {
    if (!label.contains(" · ")) return label + kLastSession;
    return label.section(" · ", 0, 0) + kLastSession + " · " + label.section(" · ", 1);
}

}  // namespace

void MainWindow::save_session_runs() const {
    QStringList entries;  // "label\tpath", oldest first
    for (const RunRecord& r : history_->runs())
        entries << QString(r.label).remove(kLastSession) + "\t" + r.csv_path;
    QSettings().setValue("runs/last_session", entries);
}

int MainWindow::restore_session_runs() {
    int restored = 0;
    for (const QString& entry : QSettings().value("runs/last_session").toStringList()) {
        const QString label = entry.section('\t', 0, 0), path = entry.section('\t', 1);
        QString error;
        if (QFileInfo::exists(path) && history_->index_of(QFileInfo(path).absoluteFilePath()) < 0 &&
            add_run_from_disk(path, last_session_label(label), &error))
            ++restored;
    }
    if (restored)
        statusBar()->showMessage(
            restored == 1 ? QString("1 run of the last session is back in the Runs list (its "
                                    "CSV is where it was)")
                          : QString("%1 runs of the last session are back in the Runs list "
                                    "(their CSVs are where they were)")
                                .arg(restored),
            10000);
    return restored;
}

void MainWindow::clear_overlay() {
    plots_->clear_overlay();
    xy_->set_overlay(nullptr);
    compare_->set_overlay(std::nullopt);
}

void MainWindow::show_current_figures(const QString& label, const app::RunSummary* summary) {
    CompareTable::Row row{label, {}, {}};
    if (summary) {
        row.metrics = summary->metrics();
        row.step = summary->step;
    }
    compare_->set_current(row);
    if (!summary) return;
    QString error;  // the XY dock draws the run that ended, read back from its CSV
    if (const auto trace = read_run_trace(run_.csv_path(), label, &error)) xy_->set_run(*trace);
}

}  // namespace hil::ui
