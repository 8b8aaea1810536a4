// MainWindow: keeping runs — the history, exports (also mid-run), the recordings folder, asking
// before anything unexported is dropped, quitting on a signal.
#include <qcustomplot.h>

#include <QAction>
#include <QCheckBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <algorithm>
#include <cmath>

#include "app/exit_status.h"
#include "app/output_file.h"
#include "ui/dialog_folder.h"
#include "ui/live_plot.h"
#include "ui/main_window.h"
#include "ui/plot_panel.h"
#include "ui/run_history.h"
#include "ui/runs_panel.h"

namespace hil::ui {

const char* const kAskBeforeDroppingKey = "runs/ask_before_dropping";

int MainWindow::ask(const QString& title, const QString& text, const QStringList& buttons) {
    return ask(title, text, buttons, {}, nullptr);
}

int MainWindow::ask(const QString& title, const QString& text, const QStringList& buttons,
                    const QString& check_box, bool* checked) {
    QMessageBox box(QMessageBox::Question, title, text, QMessageBox::NoButton, this);
    if (checked && !check_box.isEmpty()) box.setCheckBox(new QCheckBox(check_box, &box));
    QList<QAbstractButton*> added;
    for (const QString& b : buttons) added << box.addButton(b, QMessageBox::ActionRole);
    if (!added.isEmpty()) box.setDefaultButton(static_cast<QPushButton*>(added.front()));
    box.setEscapeButton(added.isEmpty() ? nullptr : added.back());
    box.exec();
    if (checked && box.checkBox()) *checked = box.checkBox()->isChecked();
    return static_cast<int>(added.indexOf(box.clickedButton()));
}

QString MainWindow::stop_for_signal() {
    closing_ = true;
    if (!run_.session()) return "no run was recorded";
    const bool was_running = run_.active();
    run_.stop();
    return QString("%1; its CSV (%2 rows) is kept at %3")
        .arg(was_running ? "the run was stopped" : "the last run had ended")
        .arg(run_.csv_rows_so_far())
        .arg(run_.csv_path());
}

void MainWindow::set_recordings_folder(const QString& folder) {
    run_.set_folder(folder);
    runs_panel_->set_folder(folder);
    QSettings().setValue("recording/folder", folder);
}

bool MainWindow::copy_csv(const QString& source, const QString& path, bool partial,
                          QString* error) const {
    if (QFileInfo(path).absoluteFilePath() == QFileInfo(source).absoluteFilePath()) return true;
    QFile in(source);
    if (!in.open(QIODevice::ReadOnly)) {
        *error = "Cannot read the recording " + source;
        return false;
    }
    QByteArray data = in.readAll();
    // Mid-run the recorder may be half-way through a line: keep whole rows only.
    if (partial) data.truncate(static_cast<qsizetype>(data.lastIndexOf('\n') + 1));
    QString why;
    if (app::write_whole_file(path, data, &why) == app::kExitOk) return true;
    *error = "Cannot write " + why;
    return false;
}

bool MainWindow::export_csv(const QString& path, QString* error) {
    if (!run_.session()) {
        *error = "Nothing to export yet: start a run first (every run is recorded)";
        return false;
    }
    const bool partial = run_.active();
    if (!copy_csv(run_.csv_path(), path, partial, error)) return false;
    if (!partial) history_->mark_exported(run_.csv_path());
    return true;
}

bool MainWindow::export_visible_csv(const QString& path, QString* error) {
    if (!run_.session()) {
        *error = "Nothing to export yet: start a run first (every run is recorded)";
        return false;
    }
    // Between the cursors when both are set, else the plots' visible time range.
    const double a = plots_->measure(0), b = plots_->measure(1);
    const bool cursors = plots_->measuring() && std::isfinite(a) && std::isfinite(b);
    const QCPRange view = plots_->plot(PlotPanel::kTheta)->xAxis->range();
    const double t0 = cursors ? std::min(a, b) : view.lower;
    const double t1 = cursors ? std::max(a, b) : view.upper;
    QFile in(run_.csv_path());
    if (!in.open(QIODevice::ReadOnly)) {
        *error = "Cannot read the recording " + run_.csv_path();
        return false;
    }
    QByteArray data = in.readAll();
    data.truncate(static_cast<qsizetype>(data.lastIndexOf('\n') + 1));  // whole rows only
    QByteArray out;
    bool header_seen = false;
    qsizetype rows = 0;
    for (const QByteArray& line : data.split('\n')) {
        if (line.isEmpty()) continue;
        if (line.startsWith('#')) {
            out += line + '\n';
            continue;
        }
        if (!header_seen) {  // the selection said where the header's comments end
            out += QString("# rows with t_s in [%1, %2] s: %3\n")
                       .arg(t0, 0, 'g', 12)
                       .arg(t1, 0, 'g', 12)
                       .arg(cursors ? "between cursors A and B" : "the plots' visible range")
                       .toUtf8();
            out += line + '\n';
            header_seen = true;
            continue;
        }
        const double t = line.left(line.indexOf(',')).toDouble();  // t_s is the first column
        if (t >= t0 - 1e-12 && t <= t1 + 1e-12) {
            out += line + '\n';
            ++rows;
        }
    }
    if (rows == 0) {
        *error = QString("No rows between t = %1 s and %2 s: zoom or move the cursors onto the run")
                     .arg(t0, 0, 'g', 6)
                     .arg(t1, 0, 'g', 6);
        return false;
    }
    QString why;
    if (app::write_whole_file(path, out, &why) == app::kExitOk) return true;
    *error = "Cannot write " + why;
    return false;
}

bool MainWindow::export_run(int index, const QString& path, QString* error) {
    if (index < 0 || index >= history_->size()) {
        *error = "No such run in the history";
        return false;
    }
    const RunRecord& record = history_->runs()[index];
    if (!copy_csv(record.csv_path, path, false, error)) return false;
    history_->mark_exported(record.csv_path);
    return true;
}

void MainWindow::export_run_dialog(int index) {
    if (index < 0 || index >= history_->size()) return;
    const QString path =
        QFileDialog::getSaveFileName(this, "Export " + history_->runs()[index].label,
                                     dialog_start("export", "run.csv"), "CSV (*.csv)");
    if (path.isEmpty()) return;
    remember_dialog_folder("export", path);
    QString error;
    if (export_run(index, path, &error)) {
        action_succeeded(BannerOwner::Files, "exported " + path);
    } else {
        show_banner(error, Severity::Error, BannerOwner::Files);
    }
}

// Before a start: the history keeps N runs; one never exported is dropped only if the user says.
bool MainWindow::make_room_for_a_run() {
    QSettings settings;
    for (int victim = history_->would_drop(); victim >= 0; victim = history_->would_drop()) {
        const RunRecord& r = history_->runs()[victim];
        const bool overlaid = is_overlaid(r.csv_path);
        // Asked once: "don't ask again" drops the oldest unexported run quietly (said in the
        // status bar); never the overlay without asking (Run ▸ Ask before dropping runs undoes it).
        if (!settings.value(kAskBeforeDroppingKey, true).toBool() && !overlaid) {
            statusBar()->showMessage("dropped " + r.label + " from the full run history", 10000);
            history_->remove(victim);
            continue;
        }
        bool dont_ask = false;
        const int choice = ask(
            "Run history full",
            QString("The history keeps the last %1 runs: starting drops \"%2\", which was "
                    "never exported (%3).%4")
                .arg(history_->capacity())
                .arg(r.label, r.csv_path,
                     overlaid ? " It is overlaid: dropping it removes its overlay." : ""),
            {"Export it first…", "Drop it", "Cancel"},
            "Don't ask again: drop the oldest unexported run when the history is full", &dont_ask);
        if (choice == 0) {
            export_run_dialog(victim);
            if (!history_->runs()[victim].exported) return false;  // the dialog was cancelled
        } else if (choice == 1) {
            if (dont_ask) {
                settings.setValue(kAskBeforeDroppingKey, false);
                if (auto* a = findChild<QAction*>("action_ask_before_dropping")) {
                    const QSignalBlocker quiet(a);
                    a->setChecked(false);  // the Run menu shows it
                }
            }
            if (overlaid) remove_overlay(r.csv_path);
            history_->remove(victim);
        } else {
            return false;
        }
    }
    return true;
}

void MainWindow::set_keep(int runs) {
    const int before = history_->capacity();
    history_->set_capacity(runs);
    while (history_->would_drop(0) >= 0) {
        const int victim = history_->would_drop(0);
        const int choice = ask("Keep fewer runs",
                               QString("Keeping %1 runs drops \"%2\", which was never exported.")
                                   .arg(runs)
                                   .arg(history_->runs()[victim].label),
                               {"Drop it", QString("Keep %1 runs").arg(before)});
        if (choice != 0) {
            history_->set_capacity(before);
            return;
        }
        history_->remove(victim);
    }
    history_->make_room(0);
}

QAction* MainWindow::run_action(const QString& name) const {
    for (QAction* a : run_actions_) {
        if (a->objectName() == "action_" + name) return a;
    }
    return nullptr;
}

}  // namespace hil::ui
