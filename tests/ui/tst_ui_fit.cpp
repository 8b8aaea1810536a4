// The window on a small screen (1366×768): its minimum size with every panel is at most
// 1280×720, its default size fits the screen, and nothing in it (or in the Tune… dialog) is cut
// off; the title names the config and carries Qt's unsaved mark while anything edited differs
// from the file as loaded or saved.
#include <QAbstractButton>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QScrollBar>
#include <QSpinBox>
#include <QStatusBar>

#include "core/controllers/controller_info.h"
#include "ui/controller_panel.h"
#include "ui/dock_scroll.h"
#include "ui/enum_combo.h"
#include "ui/fault_list_editor.h"
#include "ui/faults_panel.h"
#include "ui/live_plot.h"
#include "ui/plot_panel.h"
#include "ui/runs_panel.h"
#include "ui/sensing_panel.h"
#include "ui/tune_dialog.h"
#include "ui/wave_editor.h"
#include "ui_test_support.h"

using hil::ControllerKind;
using hil::ui::DockScroll;
using hil::ui::MainWindow;
using hil::ui::PlotPanel;
using hil::ui::TuneDialog;
using namespace ui_test;

namespace {

// Every button, combo box and spin box shown in `top` is at least as large as its minimum size
// hint (its text whole); the names of those that are not.
QStringList cut_off(QWidget* top) {
    QStringList bad;
    QList<QWidget*> widgets;
    for (auto* w : top->findChildren<QAbstractButton*>()) widgets << w;
    for (auto* w : top->findChildren<QComboBox*>()) widgets << w;
    for (auto* w : top->findChildren<QAbstractSpinBox*>()) widgets << w;
    for (auto* w : top->findChildren<QProgressBar*>()) widgets << w;
    for (QWidget* w : widgets) {
        if (!w->isVisibleTo(top) || qobject_cast<QScrollBar*>(w->parentWidget())) continue;
        if (w->inherits("QDockWidgetTitleButton") || w->inherits("QToolBarExtension")) continue;
        const QSize need = w->minimumSizeHint();
        if (w->width() < need.width() || w->height() < need.height())
            bad << QString("%1 '%2' %3x%4 < %5x%6")
                       .arg(w->metaObject()->className(),
                            w->property("text").toString() + w->objectName())
                       .arg(w->width())
                       .arg(w->height())
                       .arg(need.width())
                       .arg(need.height());
    }
    return bad;
}

// `widget` shown whole and inside the window `top`, with no scrolling: a tabbed dock is raised
// first, and a widget a scroll area's viewport cuts into counts as not shown.
QString not_on_screen(QWidget* top, QWidget* widget) {
    for (QWidget* p = widget; p; p = p->parentWidget())
        if (auto* dock = qobject_cast<QDockWidget*>(p)) dock->raise();
    QCoreApplication::processEvents();
    const QString name = widget->objectName() + " '" + widget->property("text").toString() + "'";
    if (!widget->isVisible()) return name + " hidden";
    const QRect in_top(widget->mapTo(top, QPoint(0, 0)), widget->size());
    if (!top->rect().contains(in_top)) return name + " outside the window";
    if (widget->visibleRegion().boundingRect() != widget->rect())
        return name + " cut by a scroll area (scroll to reach it)";
    return {};
}

// Start/Stop, every gain of every controller, Inject now, the observer's choice and the runs
// table with its Overlay button: what of them is out of sight (not_on_screen's words).
QStringList main_actions_out_of_reach(MainWindow& w) {
    QStringList bad;
    auto check = [&](QWidget* widget) {
        const QString why = widget ? not_on_screen(&w, widget) : QString("a widget is missing");
        if (!why.isEmpty()) bad << why;
    };
    check(w.run_panel()->start_button());
    check(w.run_panel()->stop_button());
    for (const hil::ControllerInfo& row : hil::controller_table()) {
        hil::ui::set_enum_value(w.controller()->kind(), row.kind);
        QCoreApplication::processEvents();
        for (const hil::GainInfo& gain : row.gains) check(w.controller()->gain(row.kind, gain.key));
    }
    check(w.faults_panel()->faults()->inject_button());
    check(w.sensing_panel()->observer_type());
    check(w.runs_panel()->table());
    check(w.runs_panel()->overlay_button());
    return bad;
}

}  // namespace

class TestUiFit : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

  private slots:
    void initTestCase() { isolate_settings(dir_); }

    void the_window_fits_1366_by_768() {
        MainWindow w(false);
        w.plots()->set_internal_visible(true);  // every panel and every plot
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const QSize minimum = w.minimumSizeHint();
        QVERIFY2(minimum.width() <= 1280 && minimum.height() <= 720,
                 qPrintable(QString("%1x%2").arg(minimum.width()).arg(minimum.height())));
        // The default size: 1600×1000 on a large screen, within a 1366×768 one with room for the
        // window manager's frame.
        QCOMPARE(MainWindow::default_size({2560, 1440}, minimum), QSize(1600, 1000));
        const QSize small = MainWindow::default_size({1366, 768}, minimum);
        QVERIFY(small.width() + MainWindow::kFrameAllowance.width() <= 1366);
        QVERIFY(small.height() + MainWindow::kFrameAllowance.height() <= 768);

        for (const QSize size : {QSize(1280, 720), small}) {
            w.resize(size);
            QTest::qWait(50);
            QCOMPARE(w.size(), size);
            const QStringList bad = cut_off(&w);
            QVERIFY2(bad.isEmpty(), qPrintable(bad.join("\n")));
            // A dock scrolls up and down, never sideways: its panel is as wide as the dock.
            for (auto* scroll : w.findChildren<DockScroll*>()) {
                if (!scroll->isVisibleTo(&w)) continue;
                QVERIFY2(scroll->widget()->width() <= scroll->viewport()->width(),
                         qPrintable(scroll->objectName()));
                QVERIFY2(scroll->width() >= scroll->widget()->minimumSizeHint().width(),
                         qPrintable(scroll->objectName()));
            }
            for (int p = 0; p < PlotPanel::kPlotCount; ++p) {
                const auto* plot = w.plots()->plot(static_cast<PlotPanel::PlotIndex>(p));
                QVERIFY(plot->isVisible());
                QVERIFY2(plot->height() >= PlotPanel::kMinPlotHeightPx,
                         qPrintable(QString::number(plot->height())));
            }
            // Everything shown lies inside the window.
            for (QWidget* child : w.findChildren<QDockWidget*>()) {
                if (child->visibleRegion().isEmpty()) continue;  // a tab behind another
                const QRect r(child->mapTo(&w, QPoint(0, 0)), child->size());
                QVERIFY2(w.rect().contains(r), qPrintable(child->objectName()));
            }
        }
    }

    // Each dock's main action without scrolling, in the layout a new user gets on a 1366×768,
    // 1600×1000 and 1920×1080 screen: Start and Stop, every gain of every controller, Inject
    // now, the observer's choice, the runs table and its Overlay button.
    void every_main_action_is_reachable_without_scrolling_data() {
        QTest::addColumn<QSize>("screen");
        QTest::newRow("1366x768") << QSize(1366, 768);
        QTest::newRow("1600x1000") << QSize(1600, 1000);
        QTest::newRow("1920x1080") << QSize(1920, 1080);
    }
    void every_main_action_is_reachable_without_scrolling() {
        QFETCH(QSize, screen);
        MainWindow w(false);
        w.fit_to_screen(QRect({0, 0}, screen));
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QTest::qWait(50);
        const QStringList bad = main_actions_out_of_reach(w);
        QVERIFY2(bad.isEmpty(), qPrintable(bad.join("\n")));
    }

    // A saved layout wins over the first one; View ▸ Reset layout brings the first one back.
    void reset_layout_brings_the_first_layout_back() {
        MainWindow w(false);
        w.fit_to_screen(QRect(0, 0, 1366, 768));
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QDockWidget* controller = nullptr;
        QDockWidget* faults = nullptr;
        for (QDockWidget* d : w.findChildren<QDockWidget*>()) {
            if (d->isAncestorOf(w.faults_panel())) faults = d;
            if (d->isAncestorOf(w.controller())) controller = d;
        }
        QVERIFY(controller && faults);
        controller->hide();
        faults->setFloating(true);
        QTest::qWait(50);
        QVERIFY(!main_actions_out_of_reach(w).isEmpty());
        QAction* reset = w.findChild<QAction*>("action_reset_layout");
        QVERIFY(reset);
        w.reset_layout(QRect(0, 0, 1366, 768));
        QTest::qWait(50);
        QVERIFY(controller->isVisible() && !faults->isFloating());
        const QStringList bad = main_actions_out_of_reach(w);
        QVERIFY2(bad.isEmpty(), qPrintable(bad.join("\n")));
        QVERIFY(w.statusBar()->currentMessage().contains("layout reset"));
    }

    // At 1366×768 the observer's σ cells show their values and units whole ("8.8e-05 rad/s"
    // was cut to "8.8e-05 rad/").
    void the_sensing_sigmas_are_whole_at_1366_by_768() {
        MainWindow w(false);
        w.fit_to_screen(QRect({0, 0}, QSize(1366, 768)));
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        hil::ui::SensingPanel* sensing = w.sensing_panel();
        hil::ui::set_enum_value(sensing->observer_type(), hil::ObserverKind::Ekf);
        w.findChild<QDockWidget*>("dock_sensing")->raise();
        QTest::qWait(50);
        QStringList cut;
        for (hil::Sensor s : {hil::Sensor::theta, hil::Sensor::theta_dot, hil::Sensor::p1,
                              hil::Sensor::p2, hil::Sensor::x_v}) {
            for (hil::ui::ExactSpinBox* box :
                 {sensing->measurement_sigma(s), sensing->process_sigma(s)}) {
                if (!box || !box->isVisible()) continue;
                const auto* edit = box->findChild<QLineEdit*>();  // the text's own field
                const int need = box->fontMetrics().horizontalAdvance(box->text()) + 4;
                if (edit->width() < need)
                    cut << QString("%1 '%2' %3 < %4 px")
                               .arg(box->objectName(), box->text())
                               .arg(edit->width())
                               .arg(need);
            }
        }
        QVERIFY2(cut.isEmpty(), qPrintable(cut.join("\n")));
        // And the panel no wider than its dock (a dock never scrolls sideways).
        auto* scroll = w.findChild<hil::ui::DockScroll*>("dock_sensing_scroll");
        QVERIFY2(scroll->widget()->minimumSizeHint().width() <= scroll->viewport()->width(),
                 qPrintable(QString("%1 > %2")
                                .arg(scroll->widget()->minimumSizeHint().width())
                                .arg(scroll->viewport()->width())));
    }

    void the_tune_dialog_shows_its_title_and_progress_whole() {
        MainWindow w(false);
        w.show();
        TuneDialog* dialog = w.tune_dialog();
        QVERIFY(dialog);
        QVERIFY(QTest::qWaitForWindowExposed(dialog));
        // Room for the title beside a window manager's buttons.
        QVERIFY(dialog->width() >=
                dialog->fontMetrics().horizontalAdvance(dialog->windowTitle()) + 150);
        QVERIFY(cut_off(dialog).isEmpty());
        dialog->max_evals()->setValue(12);
        QTest::mouseClick(dialog->start_button(), Qt::LeftButton);
        QLabel* label = dialog->progress_label();
        auto whole = [&] {
            QCoreApplication::processEvents();
            const QStringList bad = cut_off(dialog);
            QVERIFY2(bad.isEmpty(), qPrintable(bad.join("\n")));
            QVERIFY2(label->heightForWidth(label->width()) <= label->height(),
                     qPrintable(QString("%1 > %2: %3")
                                    .arg(label->heightForWidth(label->width()))
                                    .arg(label->height())
                                    .arg(label->text())));
        };
        QVERIFY(QTest::qWaitFor([&] { return label->text().startsWith("iteration"); }, 30000));
        QVERIFY(label->text().contains("k_5 = "));
        whole();
        QVERIFY(QTest::qWaitFor([&] { return dialog->result().has_value(); }, 60000));
        QVERIFY(label->text().contains("k_5 = "));
        whole();
    }

    void the_title_names_the_file_and_marks_unsaved_changes() {
        MainWindow w(false);
        w.show();
        QVERIFY(w.windowTitle().contains("preset paper_backstepping_2[*]"));
        QVERIFY(!w.isWindowModified());
        auto* k_1 = w.controller()->gain(ControllerKind::Backstepping, "k_1");
        type_into(k_1, "250");
        QVERIFY(w.isWindowModified());
        type_into(k_1, "200");  // Table 6's value again: nothing differs from what was loaded
        QVERIFY(!w.isWindowModified());
        type_into(w.run_panel()->duration(), "7");
        QVERIFY(w.isWindowModified());

        const QString path = dir_.filePath("my_run.json");
        QString error;
        QVERIFY2(w.save_config_to(path, &error), qPrintable(error));
        QVERIFY(w.windowTitle().contains("my_run.json[*]"));
        QVERIFY(!w.isWindowModified());
        type_into(w.reference()->field(hil::ui::WaveEditor::kAmplitude), "3");
        QVERIFY(w.isWindowModified());
        QVERIFY2(w.open_config(path, &error), qPrintable(error));
        QVERIFY(!w.isWindowModified());
        QVERIFY(w.windowTitle().contains("my_run.json[*]"));
    }
};

QTEST_MAIN(TestUiFit)
#include "tst_ui_fit.moc"
