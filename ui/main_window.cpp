#include "ui/main_window.h"

#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QTabBar>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>

#include "app/config_json.h"
#include "app/json_reader.h"
#include "ui/about_box.h"
#include "ui/compare_table.h"
#include "ui/controller_panel.h"
#include "ui/dock_scroll.h"
#include "ui/faults_panel.h"
#include "ui/parameter_panel.h"
#include "ui/plot_panel.h"
#include "ui/recent_files.h"
#include "ui/run_history.h"
#include "ui/run_panel.h"
#include "ui/runs_panel.h"
#include "ui/sensing_panel.h"
#include "ui/status_panel.h"
#include "ui/units.h"
#include "ui/wave_editor.h"
#include "ui/wheel_guard.h"
#include "ui/xy_plot.h"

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
      compare_(new CompareTable),
      xy_(new XyPlot),
      history_(new RunHistory(this)),
      faults_(new FaultsPanel),
      sensing_(new SensingPanel),
      asks_before_discarding_(restore_layout) {
    runs_panel_ = new RunsPanel(*history_, this);
    setWindowTitle("HIL Bench");
    setWindowIcon(app_icon());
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
    layout->addWidget(compare_);
    layout->addWidget(plots_, 1);
    setCentralWidget(central);
    build_docks();
    build_menus();
    connect_panels();
    connect_compare();
    connect_faults();
    connect_sensing();
    WheelGuard::install(this);
    QString error;
    open_config(app::preset_path("paper_backstepping_2"), &error);  // the paper's Table 6 case
    fit_to_screen();
    if (screen()) run_.set_display_hz(qRound(screen()->refreshRate()));  // the plots follow it
    QSettings settings;
    set_recordings_folder(
        settings.value("recording/folder", RunBridge::default_folder()).toString());
    first_layout_ = saveState();
    if (restore_layout) {
        restoreGeometry(settings.value("window/geometry").toByteArray());
        if (restoreState(settings.value("window/state").toByteArray()))
            size_docks_pending_ = false;  // the user's own layout
        plots_->set_window_s(
            settings.value("plots/window_s", PlotPanel::kDefaultWindowS).toDouble());
    }
    statusBar()->showMessage("Table 6 case loaded: press Start (F5)");
    if (restore_layout) restore_session_runs();  // says so in the status bar when any came back
}

MainWindow::~MainWindow() = default;

QSize MainWindow::default_size(const QSize& available, const QSize& minimum) {
    // 1600×1000 where there is room; on a smaller screen (1366×768) what it has, less the window
    // manager's title bar and borders.
    return kDefaultSize.boundedTo(available - kFrameAllowance).expandedTo(minimum);
}

QRect MainWindow::available_geometry() const {
    return screen() ? screen()->availableGeometry() : QRect({0, 0}, kDefaultSize);
}

void MainWindow::fit_to_screen() { fit_to_screen(available_geometry()); }

void MainWindow::fit_to_screen(const QRect& available) {
    const QSize size = default_size(available.size(), minimumSizeHint());
    resize(size);
    // Sized once the window is laid out at its new size: resizeDocks before that is undone by
    // the layout that the resize brings.
    size_docks_pending_ = true;
    if (isVisible()) QTimer::singleShot(0, this, &MainWindow::size_docks);
    move(available.center() -
         QPoint(size.width() / 2, (size.height() + kFrameAllowance.height()) / 2));
}

QDockWidget* MainWindow::dock(const QString& title, const QString& name, QWidget* content,
                              Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                   QDockWidget::DockWidgetClosable);
    // In a scroll area: a dock never forces the window taller or wider than a small screen, and
    // nothing in it is clipped (it scrolls instead).
    auto* scroll = new DockScroll(content);
    scroll->setObjectName(name + "_scroll");
    d->setWidget(scroll);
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
    QDockWidget* xy = dock("XY", "dock_xy", xy_, Qt::RightDockWidgetArea);
    QDockWidget* faults = dock("Faults", "dock_faults", faults_, Qt::RightDockWidgetArea);
    QDockWidget* sensing = dock("Sensing", "dock_sensing", sensing_, Qt::RightDockWidgetArea);
    QDockWidget* parameters =
        dock("Parameters (Table 3)", "dock_parameters", parameters_, Qt::RightDockWidgetArea);
    splitDockWidget(run, controller, Qt::Vertical);
    splitDockWidget(controller, reference, Qt::Vertical);
    splitDockWidget(status, parameters, Qt::Vertical);
    tabifyDockWidget(status, runs);
    tabifyDockWidget(runs, xy);
    tabifyDockWidget(xy, faults);
    tabifyDockWidget(faults, sensing);
    status->raise();
}

void MainWindow::showEvent(QShowEvent* event) {
    QMainWindow::showEvent(event);
    if (size_docks_pending_) QTimer::singleShot(0, this, &MainWindow::size_docks);
}

void MainWindow::reset_layout() { reset_layout(available_geometry()); }

void MainWindow::reset_layout(const QRect& available) {
    restoreState(first_layout_);
    fit_to_screen(available);
    statusBar()->showMessage("layout reset: the docks as at a first start", 10000);
}

void MainWindow::size_docks() {
    if (!size_docks_pending_) return;
    size_docks_pending_ = false;
    // At 1600×1000 the docks take 330 and 470 px and the plots the rest; on a smaller screen
    // each side gives up the same share. Down the columns, no dock's main action needs
    // scrolling: the tabs show the Faults form down to Inject now, the Controller dock every
    // gain of the controller with the most, the Reference its form, the Run dock the rest (and
    // when that is too short for Start and the run's settings, the Reference goes behind the
    // Controller, as a tab).
    auto* run = findChild<QDockWidget*>("dock_run");
    auto* controller = findChild<QDockWidget*>("dock_controller");
    auto* reference = findChild<QDockWidget*>("dock_reference");
    auto* status = findChild<QDockWidget*>("dock_status");
    auto* parameters = findChild<QDockWidget*>("dock_parameters");
    const double w = std::min(1.0, width() / double(kDefaultSize.width()));
    const double h = std::min(1.0, height() / double(kDefaultSize.height()));
    auto px = [](double v) { return static_cast<int>(v); };
    // A dock's title bar and frame around its panel (the Status dock is shown: the window is).
    const int around = status->height() - status->widget()->height();
    const int column = height() - menuBar()->sizeHint().height() - statusBar()->sizeHint().height();
    const auto* bar = findChild<QTabBar*>(QString(), Qt::FindDirectChildrenOnly);
    const int tab_bar = bar ? bar->sizeHint().height() : fontMetrics().height() + 16;
    resizeDocks({run, status}, {px(330 * std::max(w, 0.9)), px(470 * w * w)}, Qt::Horizontal);

    const int tabs = std::max(px(430 * h), around + tab_bar + faults_->inject_height_hint());
    resizeDocks({status, parameters}, {tabs, column - tabs}, Qt::Vertical);

    const int gains = around + controller_->gains_height_hint();
    const int reference_px =
        around + static_cast<QScrollArea*>(reference->widget())->widget()->sizeHint().height();
    const int run_share = px(330 * h);
    // The Run dock takes what the gains, the reference and the two splitters between the three
    // leave, up to its whole panel.
    const int splitters =
        2 * style()->pixelMetric(QStyle::PM_DockWidgetSeparatorExtent, nullptr, this);
    const int run_px = std::min(around + run_panel_->sizeHint().height(),
                                column - splitters - gains - reference_px);
    if (run_px >= kMinRunDockPx) {
        if (!tabifiedDockWidgets(reference).isEmpty()) {  // an earlier fit tabbed it
            removeDockWidget(reference);
            addDockWidget(Qt::LeftDockWidgetArea, reference);
            splitDockWidget(controller, reference, Qt::Vertical);
            reference->show();
        }
        resizeDocks({run, controller, reference},
                    {run_px, gains, column - splitters - run_px - gains}, Qt::Vertical);
    } else {
        tabifyDockWidget(controller, reference);
        controller->raise();
        resizeDocks({run, controller}, {run_share, column - run_share}, Qt::Vertical);
    }
}

void MainWindow::show_banner(const QString& text, Severity severity, BannerOwner owner) {
    if (text.isEmpty()) {
        banner_->hide();
        return;
    }
    banner_owner_ = owner;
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

void MainWindow::action_succeeded(BannerOwner owner, const QString& what) {
    if (banner_->isVisible() && banner_owner_ == owner) {
        banner_->hide();
        if (what.isEmpty()) statusBar()->clearMessage();  // it repeated the banner's first line
    }
    if (!what.isEmpty()) statusBar()->showMessage(what, 10000);
}

RunConfig MainWindow::edited_config() const {
    RunConfig config = base_;
    parameters_->write(config);
    controller_->write(config);
    const WaveConfig reference = reference_->wave();
    config.reference.shape = reference.shape;
    config.reference.table_file = reference.table_file;
    run_panel_->write(config);
    faults_->write(config);
    sensing_->write(config);  // after run_panel_: it needs the plant model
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
    faults_->read(config);
    sensing_->read(config);
    refresh_sensing();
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
    // "HIL Bench — run.json*: description": Qt's windowModified mark (the [*]) while the
    // settings differ from the file as opened or saved.
    QString description = QString::fromStdString(base_.description);
    description.replace("[*]", "[ * ]");  // only our placeholder may be one
    setWindowTitle(QString("HIL Bench — %1[*]%2")
                       .arg(title_source_, description.isEmpty() ? QString() : ": " + description));
    setWindowModified(unsaved());
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!closing_ && !edits_may_go("quitting")) {
        event->ignore();
        return;
    }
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
    if (asks_before_discarding_) save_session_runs();  // the interactive window's list only
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState());
    settings.setValue("plots/window_s", plots_->window_s());
    QMainWindow::closeEvent(event);
}

}  // namespace hil::ui
