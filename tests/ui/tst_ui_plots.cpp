// The live plots: bounded history, Live vs inspect, the cursor readout, markers, what is shown.
#include <QCheckBox>
#include <QLabel>
#include <QMenu>
#include <QToolButton>
#include <string_view>

#include "ui/frame_rate.h"
#include "ui/live_plot.h"
#include "ui/plot_channels.h"
#include "ui/plot_panel.h"
#include "ui/status_panel.h"
#include "ui_test_support.h"

using hil::ui::LivePlot;
using hil::ui::MainWindow;
using hil::ui::PlotPanel;
using namespace ui_test;

namespace {

// Samples at 1 kHz from t0 on, one batch; θ = t (rad) so values are easy to check.
std::vector<hil::Sample> batch(double t0_s, int n, std::uint32_t generation = 0) {
    std::vector<hil::Sample> out(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        hil::Sample& s = out[static_cast<std::size_t>(i)];
        s.t_s = t0_s + i * 1e-3;
        s.theta_rad = s.t_s;
        s.u_a = 1e-3 * s.t_s;  // 1 mA per second
        s.settings_generation = generation;
    }
    return out;
}

QCPGraph* theta(PlotPanel& p) { return p.plot(PlotPanel::kTheta)->series_graph(0); }

int channel(std::string_view column) {
    for (std::size_t c = 0; c < std::size(hil::ui::kPlotChannels); ++c)
        if (hil::ui::kPlotChannels[c].column == column) return static_cast<int>(c);
    return -1;
}

// The Signals button's entry for `column` in the submenu of `plot`.
QAction* signal_action(PlotPanel& p, PlotPanel::PlotIndex plot, std::string_view column) {
    auto* submenu =
        p.signals_button()->menu()->findChild<QMenu*>(QString("signals_menu_%1").arg(plot));
    return submenu ? submenu->actions().value(channel(column)) : nullptr;
}

QCPGraph* signal_graph(PlotPanel& p, PlotPanel::PlotIndex plot, std::string_view column) {
    return p.plot(plot)->series_graph(p.series_of(plot, channel(column)));
}

}  // namespace

class TestUiPlots : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

  private slots:
    // The plots follow the display (60 Hz), step down to 40 and 30 Hz when more than half the
    // ticks of a second come late, and a rate set by hand is held.
    void the_redraw_rate_follows_the_display_and_steps_down_when_behind() {
        using hil::ui::FrameRate;
        FrameRate rate(75);
        QCOMPARE(rate.hz(), 60);                                                // clamped
        for (int i = 0; i < 60; ++i) QVERIFY(!rate.tick(i % 2 ? 17.0 : 30.0));  // half late: not
        bool changed = false;
        for (int i = 0; i < 60; ++i) changed = rate.tick(i < 31 ? 30.0 : 16.7) || changed;
        QVERIFY(changed);
        QCOMPARE(rate.hz(), 40);
        QVERIFY(rate.slowed());
        for (int i = 0; i < 40; ++i) rate.tick(80.0);
        QCOMPARE(rate.hz(), 30);
        for (int i = 0; i < 100; ++i) QVERIFY(!rate.tick(500.0));  // no lower than 30
        rate.restart();
        QCOMPARE(rate.hz(), 60);
        rate.hold(45);
        for (int i = 0; i < 200; ++i) QVERIFY(!rate.tick(500.0));
        QCOMPARE(rate.hz(), 45);

        // The window: Status says the rate it draws at.
        MainWindow w(false);
        w.show();
        QVERIFY(run_to_end(w));
        const QString plots = w.status()->field(hil::ui::StatusPanel::kView)->text();
        QVERIFY2(plots.contains(QString("drawn at %1 Hz").arg(w.run().frame_rate().hz())),
                 qPrintable(plots));
    }

    void initTestCase() { isolate_settings(dir_); }

    void history_is_bounded_and_the_window_follows() {
        PlotPanel panel;
        panel.resize(800, 900);
        panel.show();
        for (int second = 0; second < 150; ++second) {
            panel.append(batch(second, 1000));
            panel.refresh();
        }
        const double last = 149.999;
        QCOMPARE(panel.last_time_s(), last);
        // Only the last 60 s are kept (60 000 samples at 1 kHz), in order, up to the newest.
        QVERIFY(theta(panel)->dataCount() <= 60001);
        QVERIFY(theta(panel)->dataCount() >= 59999);
        QVERIFY(theta(panel)->data()->constBegin()->key >= last - PlotPanel::kHistoryS - 1e-9);
        QCOMPARE((theta(panel)->data()->constEnd() - 1)->key, last);
        const QCPRange range = panel.plot(PlotPanel::kTheta)->time_range();
        QCOMPARE(range.upper, last);
        QCOMPARE(range.size(), PlotPanel::kDefaultWindowS);
        // θ = t rad, shown in degrees.
        QCOMPARE((theta(panel)->data()->constEnd() - 1)->value, last * 180.0 / M_PI);
    }

    void dragging_holds_the_view_for_inspection_and_live_returns() {
        PlotPanel panel;
        panel.resize(800, 900);
        panel.show();
        panel.append(batch(0.0, 12000));
        panel.refresh();
        LivePlot* plot = panel.plot(PlotPanel::kTheta);
        QVERIFY(panel.following());
        QTest::mousePress(plot, Qt::LeftButton, {}, plot->rect().center());
        QTest::mouseMove(plot, plot->rect().center() + QPoint(120, 0));
        QTest::mouseRelease(plot, Qt::LeftButton, {}, plot->rect().center() + QPoint(120, 0));
        QVERIFY(!panel.following());
        const QCPRange held = plot->time_range();
        QVERIFY(held.upper < 12.0);  // dragged to the right: earlier times come into view
        // Every plot shows the same time span.
        QCOMPARE(panel.plot(PlotPanel::kError)->time_range().lower, held.lower);
        panel.append(batch(12.0, 3000));
        panel.refresh();
        QCOMPARE(plot->time_range().lower, held.lower);  // new data does not move the view
        panel.set_following(true);
        QCOMPARE(plot->time_range().upper, 14.999);
    }

    void cursor_readout_names_the_values_at_the_mouse() {
        PlotPanel panel;
        panel.resize(800, 900);
        panel.show();
        panel.append(batch(0.0, 10000));
        panel.refresh();
        LivePlot* plot = panel.plot(PlotPanel::kTheta);
        QCPAxis* t_axis = plot->series_graph(0)->keyAxis();
        plot->replot();
        const int x = static_cast<int>(t_axis->coordToPixel(5.0));
        QTest::mouseMove(plot, QPoint(x, plot->height() / 2));
        const QString text = panel.readout()->text();
        QVERIFY2(text.startsWith("t = 5.0") || text.startsWith("t = 4.9"), qPrintable(text));
        QVERIFY2(text.contains("θ 28") || text.contains("θ 2.8e+02"),
                 qPrintable(text));  // 5 rad ≈ 286°
        QVERIFY(text.contains("deg"));
    }

    void a_live_change_is_marked_where_the_generation_changes() {
        PlotPanel panel;
        panel.show();
        panel.append(batch(0.0, 500, 0));
        panel.append(batch(0.5, 500, 1));
        panel.append(batch(1.0, 500, 1));
        panel.append(batch(1.5, 500, 2));
        QCOMPARE(panel.change_marks_s(), (QVector<double>{0.5, 1.5}));
        panel.clear();
        QVERIFY(panel.change_marks_s().isEmpty());
        QCOMPARE(theta(panel)->dataCount(), 0);
    }

    void any_signal_can_join_any_plot_through_the_signals_menu() {
        PlotPanel panel;
        panel.resize(800, 900);
        panel.show();
        panel.append(batch(0.0, 2000));
        panel.refresh();
        // θ into the e_1 plot: its kept history at once, on the left axis (both in deg).
        LivePlot* error = panel.plot(PlotPanel::kError);
        QAction* theta_in_error = signal_action(panel, PlotPanel::kError, "theta_deg");
        QVERIFY(theta_in_error && !theta_in_error->isChecked());
        theta_in_error->trigger();
        QVERIFY(panel.signal_shown(PlotPanel::kError, channel("theta_deg")));
        QCPGraph* joined = signal_graph(panel, PlotPanel::kError, "theta_deg");
        QVERIFY(joined->visible());
        QCOMPARE(joined->dataCount(), 2000);
        QCOMPARE(joined->valueAxis(), error->axisRect()->axis(QCPAxis::atLeft));
        QVERIFY(error->legend);  // two series now: which is which
        // u into the θ plot: another unit, so its right axis, labelled, in mA.
        LivePlot* theta_plot = panel.plot(PlotPanel::kTheta);
        QVERIFY(!theta_plot->axisRect()->axis(QCPAxis::atRight)->visible());
        signal_action(panel, PlotPanel::kTheta, "u_A")->trigger();
        QCPGraph* u = signal_graph(panel, PlotPanel::kTheta, "u_A");
        QCPAxis* right = theta_plot->axisRect()->axis(QCPAxis::atRight);
        QCOMPARE(u->valueAxis(), right);
        QVERIFY(right->visible());
        QCOMPARE(right->label(), QString("u [mA]"));
        // Both keep recording: the next samples reach them, in display units.
        panel.append(batch(2.0, 500));
        panel.refresh();
        QCOMPARE(joined->dataCount(), 2500);
        QCOMPARE((u->data()->constEnd() - 1)->value, 2.499);  // 1 mA/s at t = 2.499 s
        QCOMPARE((joined->data()->constEnd() - 1)->value, 2.499 * 180.0 / M_PI);
        // θ_d out of its own plot; the readout names what is shown, with units.
        signal_action(panel, PlotPanel::kTheta, "theta_ref_deg")->trigger();
        QVERIFY(!theta_plot->series_graph(1)->visible());
        QVERIFY(theta_plot->readout(1.0).contains("u 1 mA"));
        // The default layout again: e_1 alone, no right axis on θ, θ_d back; the joined copies
        // are dropped (an unchosen signal costs no memory).
        QAction* reset = nullptr;
        for (QAction* a : panel.signals_button()->menu()->actions())
            if (a->text() == "Default layout") reset = a;
        QVERIFY(reset);
        reset->trigger();
        QVERIFY(!joined->visible() && !u->visible());
        QCOMPARE(joined->dataCount(), 0);
        QVERIFY(!right->visible());
        QVERIFY(theta_plot->series_graph(1)->visible());
        QVERIFY(!signal_action(panel, PlotPanel::kError, "theta_deg")->isChecked());
    }

    // The observer's θ̂ and x̂_v are signals of the Signals menu, with their units: offered only
    // while an observer runs, off until chosen, then drawn from the samples' estimates.
    void the_observers_estimates_are_in_the_signals_menu() {
        PlotPanel panel;
        panel.resize(800, 900);
        panel.show();
        QAction* theta_hat = signal_action(panel, PlotPanel::kTheta, "theta_hat_deg");
        QAction* x_v_hat = signal_action(panel, PlotPanel::kValve, "x_v_hat_m");
        QVERIFY(theta_hat && x_v_hat);
        QCOMPARE(theta_hat->text(), QString("θ̂ (observer) [deg]"));
        QCOMPARE(x_v_hat->text(), QString("x̂_v (observer) [mm]"));
        QVERIFY(!theta_hat->isEnabled());  // no observer
        panel.set_estimates(true);
        QVERIFY(theta_hat->isEnabled() && !theta_hat->isChecked());
        std::vector<hil::Sample> samples = batch(0.0, 100);
        for (hil::Sample& sample : samples) {
            sample.estimated = true;
            sample.p1_pa = 1e6;  // two chambers: x_v is the state's fifth entry
            sample.estimate[0] = sample.theta_rad + 0.01;
            sample.estimate[4] = 2e-4;
        }
        panel.append(samples);
        theta_hat->trigger();
        x_v_hat->trigger();
        panel.refresh();
        QCPGraph* theta_graph = signal_graph(panel, PlotPanel::kTheta, "theta_hat_deg");
        QCPGraph* x_v_graph = signal_graph(panel, PlotPanel::kValve, "x_v_hat_m");
        QVERIFY(theta_graph->visible() && x_v_graph->visible());
        QCOMPARE(theta_graph->dataCount(), 100);
        QCOMPARE((theta_graph->data()->constEnd() - 1)->value, (0.099 + 0.01) * 180.0 / M_PI);
        QCOMPARE((x_v_graph->data()->constEnd() - 1)->value, 0.2);  // mm
        panel.set_estimates(false);
        QVERIFY(!theta_graph->visible());
    }

    void reduced_model_hides_p1_p2_and_e2_e5_come_on_request() {
        MainWindow w(false);
        w.show();
        LivePlot* pressure = w.plots()->plot(PlotPanel::kPressure);
        QVERIFY(pressure->series_graph(1)->visible());
        w.run_panel()->plant_model()->setCurrentIndex(1);  // reduced
        free_running(w, 0.5);
        QVERIFY(run_to_end(w));
        QVERIFY(!pressure->series_graph(1)->visible() && !pressure->series_graph(2)->visible());
        QVERIFY(pressure->series_graph(0)->visible());
        // Nor can they join another plot: their Signals entries are disabled.
        QVERIFY(!signal_action(*w.plots(), PlotPanel::kTheta, "p1_Pa")->isEnabled());
        QVERIFY(!w.plots()->plot(PlotPanel::kInternal)->isVisible());
        w.plots()->set_internal_visible(true);
        QVERIFY(w.plots()->plot(PlotPanel::kInternal)->isVisible());
        QCOMPARE(w.plots()->plot(PlotPanel::kInternal)->series_graph(0)->dataCount(), 500);
    }
};

QTEST_MAIN(TestUiPlots)
#include "tst_ui_plots.moc"
