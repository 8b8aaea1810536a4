#include "ui/main_window.h"

#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QVBoxLayout>

#include "app/config_json.h"
#include "app/json_reader.h"
#include "ui/controller_panel.h"
#include "ui/parameter_panel.h"
#include "ui/plot_panel.h"
#include "ui/recent_files.h"
#include "ui/run_history.h"
#include "ui/run_panel.h"
#include "ui/runs_panel.h"
#include "ui/status_panel.h"
#include "ui/units.h"
#include "ui/wave_editor.h"

namespace hil::ui {

MainWindow::MainWindow(bool restore_layout, QWidget* parent)
    : QMainWindow(parent),
      parameters_(new ParameterPanel),
      controller_(new ControllerPanel),
      reference_(new WaveEditor({"deg", kDegPerRad, 0.0, 89.0, true})),
      run_panel_(new RunPanel),
      plots_(new PlotPanel),
      status_(new StatusPanel),
      banner_(new QLabel),
      history_(new RunHistory(this)) {
    runs_panel_ = new RunsPanel(*history_, this);
    setWindowTitle("HIL Bench");
    setDockNestingEnabled(true);
    banner_->setObjectName("banner");
    banner_->setWordWrap(true);
    banner_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    banner_->hide();
    auto* central = new QWidget;
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addWidget(banner_);
    layout->addWidget(plots_, 1);
    setCentralWidget(central);
    build_docks();
    build_menus();
    connect_panels();
    QString error;
    open_config(app::preset_path("paper_backstepping_2"), &error);  // the paper's Table 6 case
    resize(1600, 1000);
    QSettings settings;
    set_recordings_folder(
        settings.value("recording/folder", RunController::default_folder()).toString());
    if (restore_layout) {
        restoreGeometry(settings.value("window/geometry").toByteArray());
        restoreState(settings.value("window/state").toByteArray());
        plots_->set_window_s(
            settings.value("plots/window_s", PlotPanel::kDefaultWindowS).toDouble());
    }
    statusBar()->showMessage("Table 6 case loaded: press Start (F5)");
}

MainWindow::~MainWindow() = default;

QDockWidget* MainWindow::dock(const QString& title, const QString& name, QWidget* content,
                              Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                   QDockWidget::DockWidgetClosable);
    d->setWidget(content);
    addDockWidget(area, d);
    return d;
}

void MainWindow::build_docks() {
    auto* reference_box = new QWidget;
    auto* reference_layout = new QVBoxLayout(reference_box);
    reference_layout->setContentsMargins(4, 4, 4, 4);
    reference_layout->addWidget(reference_);
    reference_layout->addStretch();
    QDockWidget* run = dock("Run", "dock_run", run_panel_, Qt::LeftDockWidgetArea);
    QDockWidget* controller =
        dock("Controller", "dock_controller", controller_, Qt::LeftDockWidgetArea);
    QDockWidget* reference =
        dock("Reference θ_d", "dock_reference", reference_box, Qt::LeftDockWidgetArea);
    QDockWidget* status = dock("Status", "dock_status", status_, Qt::RightDockWidgetArea);
    QDockWidget* runs = dock("Runs", "dock_runs", runs_panel_, Qt::RightDockWidgetArea);
    QDockWidget* parameters =
        dock("Parameters (MODEL.md §1)", "dock_parameters", parameters_, Qt::RightDockWidgetArea);
    splitDockWidget(run, controller, Qt::Vertical);
    splitDockWidget(controller, reference, Qt::Vertical);
    splitDockWidget(status, parameters, Qt::Vertical);
    tabifyDockWidget(status, runs);  // more panels (faults, filters) can join these tabs
    status->raise();
    resizeDocks({run, status}, {330, 470}, Qt::Horizontal);
    resizeDocks({status, parameters}, {430, 520}, Qt::Vertical);
    resizeDocks({run, controller, reference}, {330, 300, 260}, Qt::Vertical);
}

void MainWindow::show_banner(const QString& text, Severity severity) {
    if (text.isEmpty()) {
        banner_->hide();
        return;
    }
    const char* style = severity == Severity::Error
                            ? "background:#fde2e2; color:#8a0000; border:1px solid #d08080;"
                        : severity == Severity::Warning
                            ? "background:#fff1d6; color:#6a4300; border:1px solid #d8b060;"
                            : "background:#e6f0fb; color:#123a66; border:1px solid #90b0d8;";
    banner_->setStyleSheet(QString("QLabel { %1 padding: 6px; font-weight: bold; }").arg(style));
    banner_->setText(text);
    banner_->show();
    statusBar()->showMessage(text.section('\n', 0, 0), 10000);
}

RunConfig MainWindow::edited_config() const {
    RunConfig config = base_;
    parameters_->write(config);
    controller_->write(config);
    const WaveConfig reference = reference_->wave();
    config.reference.shape = reference.shape;
    config.reference.table_file = reference.table_file;
    run_panel_->write(config);
    return config;
}

std::optional<RunConfig> MainWindow::checked_config(QStringList* errors) const {
    // Through the JSON the window would save: what runs here is what `--batch` would read.
    app::ConfigErrors collected("the window's settings");
    auto config =
        app::parse_config(app::config_to_json(edited_config()), QDir::currentPath(), collected);
    if (!config) *errors = collected.lines();
    return config;
}

void MainWindow::load(const RunConfig& config, const QString& source) {
    if (run_.active()) reset_run();
    base_ = config;
    parameters_->read(config);
    controller_->read(config);
    reference_->read(config.reference);
    run_panel_->read(config);
    plots_->set_two_chamber(config.plant_model == PlantKind::TwoChamber);
    plots_->set_controller(config.controller);
    config_path_ = source.startsWith(":") ? QString() : source;
    title_source_ = source.startsWith(":/presets/")
                        ? "preset " + QFileInfo(source).completeBaseName()
                        : QFileInfo(source).fileName();
    saved_json_ = app::config_to_json(edited_config());
    update_title();
    refresh_setup_status();
}

bool MainWindow::unsaved() const { return app::config_to_json(edited_config()) != saved_json_; }

void MainWindow::update_title() {
    // "HIL Bench — run.json*: description", the star while the settings differ from the file.
    setWindowTitle(QString("HIL Bench — %1%2%3")
                       .arg(title_source_, unsaved() ? "*" : "",
                            base_.description.empty()
                                ? QString()
                                : ": " + QString::fromStdString(base_.description)));
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (run_.active() && !closing_) {
        const int choice =
            ask("Quit during a run",
                "A run is going. Its CSV is kept in " + run_.folder() + " when you stop it.",
                {"Stop and keep", "Export first…", "Cancel"});
        if (choice == 2 || choice < 0) {
            event->ignore();
            return;
        }
        run_.stop();
        if (choice == 1) export_run_dialog(history_->size() - 1);
        statusBar()->showMessage("the run's CSV is kept at " + run_.csv_path());
    }
    run_.reset();
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState());
    settings.setValue("plots/window_s", plots_->window_s());
    QMainWindow::closeEvent(event);
}

}  // namespace hil::ui
