// MainWindow: comparing runs — up to four earlier runs of the history, or runs' CSVs from disk,
// drawn under the current run on the plots and the XY dock, with their figures beside its own.
#include <QFileDialog>
#include <QFileInfo>
#include <QSettings>
#include <QStatusBar>
#include <algorithm>

#include "app/step_response_summary.h"
#include "ui/compare_table.h"
#include "ui/live_plot.h"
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
    // Overlay on a run not overlaid adds it; on one that is (the button says Remove overlay)
    // takes it off.
    connect(runs_panel_, &RunsPanel::overlay_requested, this, [this](int index) {
        const RunRecord& record = history_->runs()[index];
        if (is_overlaid(record.csv_path)) {
            remove_overlay(record.csv_path);
            action_succeeded(BannerOwner::Overlay, "Removed the overlay of " + record.label);
            return;
        }
        QString error;
        if (!overlay_run(index, &error))
            show_banner(error, Severity::Error, BannerOwner::Overlay);
        else
            action_succeeded(BannerOwner::Overlay, "Overlaid " + record.label);
    });
    connect(runs_panel_, &RunsPanel::open_csv_requested, this, [this] {
        const QString path =
            QFileDialog::getOpenFileName(this, "Overlay a run's CSV", run_.folder(), "CSV (*.csv)");
        if (!path.isEmpty()) overlay_csv_file(path);
    });
    connect(runs_panel_, &RunsPanel::clear_overlay_requested, this, &MainWindow::clear_overlay);
    connect(runs_panel_, &RunsPanel::rename_requested, this, &MainWindow::rename_run);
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
    if (is_overlaid(record.csv_path)) return true;  // drawn already
    if (overlay_count() >= LivePlot::kMaxOverlays) {
        *error = QString(
                     "Cannot overlay %1: %2 runs are overlaid already, the most the plots "
                     "draw (select one and press Remove overlay, or No overlay)")
                     .arg(record.label)
                     .arg(LivePlot::kMaxOverlays);
        return false;
    }
    const auto trace = read_run_trace(record.csv_path, record.label, error);
    if (!trace) {
        *error = "Cannot overlay " + record.label + ": " + *error;
        return false;
    }
    // The first free slot: the runs overlaid already keep theirs, and their pens.
    const auto shared = std::make_shared<const RunTrace>(*trace);
    const qsizetype free = overlays_.indexOf(nullptr);
    if (free >= 0)
        overlays_[free] = shared;
    else
        overlays_ << shared;
    show_overlays();
    statusBar()->showMessage("overlay: " + record.label + " (under the current run)", 5000);
    return true;
}

bool MainWindow::is_overlaid(const QString& csv_path) const {
    return std::any_of(overlays_.begin(), overlays_.end(),
                       [&](const auto& trace) { return trace && trace->path == csv_path; });
}

int MainWindow::overlay_count() const {
    return static_cast<int>(std::count_if(overlays_.begin(), overlays_.end(),
                                          [](const auto& trace) { return trace != nullptr; }));
}

void MainWindow::remove_overlay(const QString& csv_path) {
    for (auto& trace : overlays_)
        if (trace && trace->path == csv_path) trace.reset();  // its slot is free again
    while (!overlays_.isEmpty() && !overlays_.back()) overlays_.removeLast();
    show_overlays();
}

void MainWindow::show_overlays() {
    plots_->set_overlays(overlays_);
    xy_->set_overlays(overlays_);
    QList<CompareTable::Row> rows;
    QStringList paths;
    for (int slot = 0; slot < overlays_.size(); ++slot) {
        const RunTrace* trace = overlays_[slot].get();
        paths << (trace ? trace->path : QString());
        if (!trace) continue;
        const int index = history_->index_of(trace->path);
        RunRecord record;
        if (index >= 0) record = history_->runs()[index];
        record.label = trace->label;
        CompareTable::Row row = row_of(record, *trace, edited_config().t_ss_s);
        row.slot = slot;
        rows << row;
    }
    compare_->set_overlays(rows);
    runs_panel_->set_overlaid(paths);
}

void MainWindow::rename_run(int index, const QString& typed) {
    if (index < 0 || index >= history_->size()) return;
    const RunRecord& record = history_->runs()[index];
    const QString label = typed.simplified();
    if (label.isEmpty()) {
        show_banner("A run's label cannot be empty: \"" + record.label + "\" is kept",
                    Severity::Error, BannerOwner::Overlay);
        history_->rename(index, record.label);  // the cell shows the kept label again
        return;
    }
    const QString path = record.csv_path, before = record.label;
    history_->rename(index, label);
    for (auto& trace : overlays_) {
        if (!trace || trace->path != path) continue;
        auto renamed = std::make_shared<RunTrace>(*trace);
        renamed->label = label;
        trace = renamed;
    }
    if (is_overlaid(path)) show_overlays();
    action_succeeded(BannerOwner::Overlay, "\"" + before + "\" is now \"" + label + "\"");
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
    overlays_.clear();
    show_overlays();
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
