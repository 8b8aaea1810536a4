// MainWindow: menus and files — configs (open, save, recent, presets), CSV and plot exports.
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QKeySequence>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>

#include "app/config_json.h"
#include "core/controllers/controller_info.h"
#include "ui/about_box.h"
#include "ui/controller_panel.h"
#include "ui/dialog_folder.h"
#include "ui/exact_spin_box.h"
#include "ui/identify_dialog.h"
#include "ui/main_window.h"
#include "ui/parameter_panel.h"
#include "ui/parameter_table_model.h"
#include "ui/plot_panel.h"
#include "ui/recent_files.h"
#include "ui/tune_dialog.h"

namespace hil::ui {

TuneDialog* MainWindow::tune_dialog() {
    QStringList errors;
    const auto config = checked_config(&errors);
    if (!config) {
        show_banner("Tune: the config is not valid: " + errors.join("; "), Severity::Error);
        return nullptr;
    }
    auto* dialog = new TuneDialog(*config, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    // Apply: the tuned gains into the controller panel (a running loop takes them as typed).
    connect(dialog, &TuneDialog::applied, this, [this](ControllerKind kind, const GainValues& g) {
        for (const GainInfo& gain : controller_info(kind).gains) {
            if (ExactSpinBox* box = controller_->gain(kind, gain.key)) box->set_si(g[gain.member]);
        }
    });
    dialog->show();
    return dialog;
}

IdentifyDialog* MainWindow::identify_dialog() {
    QStringList errors;
    const auto config = checked_config(&errors);
    if (!config) {
        show_banner("Identify: the config is not valid: " + errors.join("; "), Severity::Error);
        return nullptr;
    }
    auto* dialog = new IdentifyDialog(*config, run_.folder(), this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    // Apply: each fitted plant parameter into the Parameters dock through its cell's own check,
    // exactly as typed (17 digits); the edit marks the config changed like any other.
    connect(dialog, &IdentifyDialog::applied, this,
            [this](const std::vector<ident::Estimate>& estimates, bool also_model,
                   const QString& recording) {
                ParameterTableModel* model = parameters_->model();
                int taken = 0;
                for (const ident::Estimate& e : estimates) {
                    const int row = model->row_of(e.name);
                    if (row < 0) continue;  // an offset: the sensors', not the plant's
                    const QString value = QString::number(e.value, 'g', 17);
                    taken += model->setData(model->index(row, ParameterTableModel::kPlant), value,
                                            Qt::EditRole)
                                 ? 1
                                 : 0;
                    if (also_model && !model->model_follows_plant())
                        model->setData(model->index(row, ParameterTableModel::kModel), value,
                                       Qt::EditRole);
                }
                statusBar()->showMessage(QString("%1 fitted values from %2 taken into the plant's "
                                                 "parameters")
                                             .arg(taken)
                                             .arg(QFileInfo(recording).fileName()),
                                         10000);
            });
    dialog->show();
    return dialog;
}

void MainWindow::build_menus() {
    QMenu* file = menuBar()->addMenu("&File");
    file->addAction("&Open config…", QKeySequence::Open, this, &MainWindow::open_dialog);
    recent_menu_ = file->addMenu("Open &recent");
    recent_ = new RecentFiles(recent_menu_, this);
    connect(recent_, &RecentFiles::open_requested, this, [this](const QString& path) {
        if (!edits_may_go("opening " + path)) return;
        QString error;
        if (!open_config(path, &error)) show_banner(error, Severity::Error, BannerOwner::Files);
    });
    QMenu* presets = file->addMenu("&Presets");
    for (const QString& name : app::preset_names()) {
        presets->addAction(name, this, [this, name] {
            if (!edits_may_go("opening the preset " + name)) return;
            QString error;
            if (!open_config(app::preset_path(name), &error))
                show_banner(error, Severity::Error, BannerOwner::Files);
        });
    }
    file->addAction("&Save config", QKeySequence::Save, this, [this] { save_dialog(false); });
    file->addAction("Save config &as…", QKeySequence::SaveAs, this, [this] { save_dialog(true); });
    file->addSeparator();
    file->addAction("Export run &CSV…", this, [this] { export_dialog("csv"); });
    file->addAction("Recordings &folder…", this, [this] {
        const QString folder =
            QFileDialog::getExistingDirectory(this, "Recordings folder", run_.folder());
        if (!folder.isEmpty()) set_recordings_folder(folder);
    });
    file->addAction("Export plots as &PNG…", this, [this] { export_dialog("png"); });
    file->addAction("Export &visible range as CSV…", this, [this] { export_dialog("visible"); });
    file->addAction("Export plots as P&DF…", this, [this] { export_dialog("pdf"); });
    file->addSeparator();
    file->addAction("&Quit", QKeySequence::Quit, this, &QWidget::close);

    QMenu* run = menuBar()->addMenu("&Run");
    run_actions_ = {
        run->addAction("&Start", QKeySequence(Qt::Key_F5), this, &MainWindow::start_run),
        run->addAction("&Pause", QKeySequence(Qt::Key_F6), this, &MainWindow::pause_run),
        run->addAction("&Resume", QKeySequence(Qt::Key_F7), this, &MainWindow::resume_run),
        run->addAction("S&top", QKeySequence(Qt::SHIFT | Qt::Key_F5), this, &MainWindow::stop_run),
        run->addAction("R&eset", this, &MainWindow::reset_run)};
    const char* names[] = {"start", "pause", "resume", "stop", "reset"};
    for (int i = 0; i < 5; ++i) run_actions_[i]->setObjectName(QString("action_") + names[i]);
    update_run_actions();
    run->addSeparator();
    run->addAction("T&une…", this, [this] { tune_dialog(); })->setObjectName("action_tune");
    run->addAction("&Identify from recording…", this, [this] { identify_dialog(); })
        ->setObjectName("action_identify");
    QAction* ask_drop = run->addAction("&Ask before dropping unexported runs");
    ask_drop->setObjectName("action_ask_before_dropping");
    ask_drop->setCheckable(true);
    ask_drop->setChecked(QSettings().value(kAskBeforeDroppingKey, true).toBool());
    connect(ask_drop, &QAction::toggled, this,
            [](bool on) { QSettings().setValue(kAskBeforeDroppingKey, on); });

    QMenu* view = menuBar()->addMenu("&View");
    for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());
    view->addSeparator();
    view->addAction("&Reset layout", this, qOverload<>(&MainWindow::reset_layout))
        ->setObjectName("action_reset_layout");

    QMenu* help = menuBar()->addMenu("&Help");
    help->addAction("&About HIL Bench", this, [this] { show_about(this); })
        ->setObjectName("action_about");
}

bool MainWindow::open_config(const QString& path, QString* error) {
    QStringList errors;
    auto config = app::load_config(path, {}, &errors);
    if (!config) {
        *error = "Cannot open " + path + ":\n" + errors.join("\n");
        return false;
    }
    // The files a config names relative to itself (a trajectory, a stimulus table, a replay's
    // recording) made absolute: the window checks its settings from its working folder, and
    // they stay found wherever the config is saved next.
    const QDir base = path.startsWith(":") ? QDir::current() : QFileInfo(path).absoluteDir();
    for (std::string* file :
         {&config->reference.table_file, &config->stimulus.table_file, &config->replay.path}) {
        if (!file->empty() && QFileInfo(QString::fromStdString(*file)).isRelative())
            *file = base.absoluteFilePath(QString::fromStdString(*file)).toStdString();
    }
    load(*config, path);
    if (recent_) recent_->add(path);
    show_banner({}, Severity::Info);
    statusBar()->showMessage("opened " + path, 5000);
    return true;
}

bool MainWindow::save_config_to(const QString& path, QString* error) {
    QStringList errors;
    if (!checked_config(&errors)) {
        *error =
            "Not saved, the setup has problems (--batch would refuse it):\n" + errors.join("\n");
        return false;
    }
    // The panels' config itself: reading the file back gives exactly what the window runs.
    if (!app::save_config(edited_config(), path, error)) return false;
    config_path_ = path;
    title_source_ = QFileInfo(path).fileName();
    saved_json_ = app::config_to_json(edited_config());
    update_title();
    if (recent_) recent_->add(path);
    statusBar()->showMessage("saved " + path, 5000);
    return true;
}

bool MainWindow::export_plots(const QString& path, QString* error, QSize png_size) const {
    if (path.endsWith(".pdf", Qt::CaseInsensitive)) return plots_->export_pdf(path, error);
    return plots_->export_png(path, error, png_size);
}

std::optional<QSize> MainWindow::ask_png_size() {
    const QSize screen = plots_->plot_area()->size();
    const QString as_shown =
        QString("as on the screen (%1 × %2)").arg(screen.width()).arg(screen.height());
    const QStringList sizes{as_shown, "1280 × 720", "1920 × 1080", "2560 × 1440", "3840 × 2160"};
    bool ok = false;
    const QString choice =
        QInputDialog::getItem(this, "Export plots as PNG", "Size in pixels:", sizes, 0, false, &ok);
    if (!ok) return std::nullopt;
    if (choice == as_shown) return QSize();
    const QStringList wh = choice.split(" × ");
    return QSize(wh[0].toInt(), wh[1].toInt());
}

bool MainWindow::edits_may_go(const QString& what) {
    if (!asks_before_discarding_ || !unsaved()) return true;
    const QString name = config_path_.isEmpty()
                             ? QString("The config")
                             : "The config " + QFileInfo(config_path_).fileName();
    const int choice = ask("Unsaved changes",
                           name + " has changes that are not saved. Save them before " + what + "?",
                           {"Save", "Discard", "Cancel"});
    if (choice == 0) return save_dialog(config_path_.isEmpty() || config_path_.startsWith(':'));
    return choice == 1;
}

void MainWindow::open_dialog() {
    if (!edits_may_go("opening another config")) return;
    const QString from = config_path_.isEmpty() || config_path_.startsWith(':')
                             ? dialog_folder("config")
                             : QFileInfo(config_path_).absolutePath();
    const QString path = QFileDialog::getOpenFileName(this, "Open config", from,
                                                      "Run configs (*.json);;All files (*)");
    if (path.isEmpty()) return;
    remember_dialog_folder("config", path);
    QString error;
    if (!open_config(path, &error)) show_banner(error, Severity::Error, BannerOwner::Files);
}

bool MainWindow::save_dialog(bool ask) {
    QString path = config_path_;
    if (ask || path.isEmpty()) {
        path = QFileDialog::getSaveFileName(
            this, "Save config",
            path.isEmpty() || path.startsWith(':') ? dialog_start("config", "run.json") : path,
            "Run configs (*.json)");
        remember_dialog_folder("config", path);
    }
    if (path.isEmpty()) return false;
    QString error;
    if (!save_config_to(path, &error)) {
        show_banner(error, Severity::Error, BannerOwner::Files);
        return false;
    }
    action_succeeded(BannerOwner::Files, "saved " + path);
    return true;
}

void MainWindow::export_dialog(const QString& what) {
    if ((what == "csv" || what == "visible") && !run_.session()) {  // said before any dialog
        show_banner("Nothing to export yet: start a run first (every run is recorded)",
                    Severity::Warning, BannerOwner::Files);
        return;
    }
    const bool csv = what == "csv" || what == "visible";
    const QString filter = csv ? "CSV (*.csv)" : what == "pdf" ? "PDF (*.pdf)" : "PNG (*.png)";
    const QString path = QFileDialog::getSaveFileName(
        this, "Export",
        dialog_start("export",
                     what == "visible" ? "run_range.csv" : "run." + QString(csv ? "csv" : what)),
        filter);
    if (path.isEmpty()) return;
    remember_dialog_folder("export", path);
    std::optional<QSize> size = QSize();
    if (what == "png" && !(size = ask_png_size())) return;
    QString error;
    const bool ok = what == "csv"       ? export_csv(path, &error)
                    : what == "visible" ? export_visible_csv(path, &error)
                                        : export_plots(path, &error, *size);
    if (ok) {
        action_succeeded(BannerOwner::Files, "exported " + path);
    } else {
        show_banner(error, Severity::Error, BannerOwner::Files);
    }
}

}  // namespace hil::ui
