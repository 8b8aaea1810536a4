// Comparing runs through the real widgets: an earlier run of the history (or a run's CSV from
// disk) drawn faded on the plots with its figures beside the current run's; the two measuring
// cursors' Δt and Δy equal the CSV's; e_2…e_5 each on its own axis of readable height; the XY
// dock draws any CSV column against any other.
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>

#include "test_files.h"
#include "ui/compare_table.h"
#include "ui/controller_panel.h"
#include "ui/live_plot.h"
#include "ui/plot_channels.h"
#include "ui/plot_panel.h"
#include "ui/run_history.h"
#include "ui/runs_panel.h"
#include "ui/xy_plot.h"
#include "ui_test_support.h"

using hil::ui::CompareTable;
using hil::ui::LivePlot;
using hil::ui::MainWindow;
using hil::ui::PlotPanel;
using namespace ui_test;

namespace {

// One column of a run's CSV, as numbers.
QVector<double> column(const QString& path, const QString& name) {
    const int c = csv_column(path, name);
    QVector<double> out;
    for (const QString& row : csv_rows(path)) out.append(row.split(',')[c].toDouble());
    return out;
}

bool near(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }

// Runs a preset free-running for `seconds` in the window.
bool run_preset(MainWindow& w, const QString& name, double seconds) {
    QString error;
    if (!w.open_config(hil::app::preset_path(name), &error)) return false;
    free_running(w, seconds);
    return run_to_end(w);
}

// A Table 5 run exported to `path`, then a Table 6 run with that CSV opened as its overlay;
// *table5_rms: the Table 5 run's rms error.
bool table5_csv_over_table6(MainWindow& w, const QString& path, double* table5_rms = nullptr) {
    QString error;
    if (!run_preset(w, "paper_backstepping_1", 0.5) || !w.export_csv(path, &error)) return false;
    if (table5_rms) *table5_rms = w.run().summary()->metrics().rms_error_deg;
    return run_preset(w, "paper_backstepping_2", 0.5) && w.open_overlay_csv(path, &error);
}

}  // namespace

class TestUiCompare : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

  private slots:
    void initTestCase() { isolate_settings(dir_); }

    void an_earlier_run_is_drawn_faded_with_its_figures() {
        MainWindow w(false);
        w.show();
        QVERIFY(run_preset(w, "paper_backstepping_1", 1.0));  // Table 5
        QVERIFY(run_preset(w, "paper_backstepping_2", 1.0));  // Table 6
        QCOMPARE(w.history().size(), 2);
        const hil::ui::RunRecord table5 = w.history().runs()[0];
        // Runs you can tell apart: by their config, controller and gains.
        const QString table6_label = w.history().runs()[1].label;
        QVERIFY2(table5.label.contains("preset paper_backstepping_1 · backstepping k_1 "),
                 qPrintable(table5.label));
        QVERIFY2(table6_label.contains("preset paper_backstepping_2"), qPrintable(table6_label));
        QVERIFY(table5.label.section(" · ", 2, 2) != table6_label.section(" · ", 2, 2));
        w.runs_panel()->select(0);
        QTest::mouseClick(w.runs_panel()->overlay_button(), Qt::LeftButton);

        // θ and p_L of the Table 5 run, row for row as its CSV has them, under Table 6's lines.
        const QVector<double> theta = column(table5.csv_path, "theta_deg");
        const QVector<double> p_L = column(table5.csv_path, "p_L_Pa");
        const QVector<double> t = column(table5.csv_path, "t_s");
        QCOMPARE(theta.size(), 1000);
        for (auto [plot, series, values, scale] :
             {std::tuple{PlotPanel::kTheta, 0, theta, 1.0},
              std::tuple{PlotPanel::kPressure, 0, p_L, 1e-6}}) {
            QCPGraph* overlay = w.plots()->plot(plot)->overlay_graph(series);
            QVERIFY(overlay);
            QCOMPARE(overlay->dataCount(), values.size());
            for (int i = 0; i < values.size(); i += 97) {
                QCOMPARE(overlay->data()->at(i)->key, t[i]);
                QVERIFY(near(overlay->data()->at(i)->value, values[i] * scale));
            }
            QVERIFY(overlay->pen().color().alpha() < 255);  // faded
            // Its own look and a legend entry naming it: a dash, another shade, thinner.
            const QPen own = w.plots()->plot(plot)->series_graph(series)->pen();
            QVERIFY(overlay->pen().style() != own.style());
            QVERIFY(overlay->pen().color().rgb() != own.color().rgb());
            QVERIFY(overlay->pen().widthF() < own.widthF());
            LivePlot* shown = w.plots()->plot(plot);
            QVERIFY(shown->legend && shown->legend->hasItemWithPlottable(overlay));
            QVERIFY2(overlay->name().endsWith(" · Run 1"), qPrintable(overlay->name()));
            QCOMPARE(w.plots()->plot(plot)->series_graph(series)->dataCount(), 1000);
        }
        // The cursor reads both runs.
        const QString readout = w.plots()->plot(PlotPanel::kTheta)->readout(0.5);
        QVERIFY2(readout.contains("(θ · Run 1 "), qPrintable(readout));
        // Its label and figures beside the current run's.
        CompareTable* compare = w.compare();
        QVERIFY(compare->isVisible());
        QTableWidget* table = compare->table();
        QCOMPARE(table->item(1, CompareTable::kRun)->text(), table5.label);
        QCOMPARE(table->item(1, CompareTable::kRms)->text(),
                 QString::number(table5.summary->metrics().rms_error_deg, 'g', 4));
        QCOMPARE(table->item(0, CompareTable::kRun)->text(), w.history().runs()[1].label);
        QCOMPARE(table->item(0, CompareTable::kSsMax)->text(),
                 QString::number(w.run().summary()->metrics().ss_max_error_deg, 'g', 4));
        QVERIFY(table->item(0, CompareTable::kRms)->text() !=
                table->item(1, CompareTable::kRms)->text());

        // A new run keeps the overlay; "No overlay" removes it.
        QVERIFY(run_to_end(w));
        QCOMPARE(w.plots()->plot(PlotPanel::kTheta)->overlay_graph(0)->dataCount(), 1000);
        QCOMPARE(w.history().size(), 3);
        QTest::mouseClick(w.runs_panel()->no_overlay_button(), Qt::LeftButton);
        QVERIFY(!w.plots()->plot(PlotPanel::kTheta)->overlay_graph(0));
        QVERIFY(!compare->isVisible());
    }

    void a_csv_from_disk_is_an_overlay_too() {
        MainWindow w(false);
        w.show();
        const QString path = dir_.filePath("table5.csv");
        double rms = 0.0;
        QVERIFY(table5_csv_over_table6(w, path, &rms));
        QString error;
        const hil::ui::RunRecord& record = w.history().runs().back();
        QVERIFY(record.from_disk);
        QCOMPARE(w.plots()->plot(PlotPanel::kTheta)->overlay_graph(0)->dataCount(), 500);
        QCOMPARE(w.plots()->plot(PlotPanel::kInternal)->overlay_graph(0)->dataCount(), 500);
        // Its figures come from its rows: the rms error the run's summary had.
        const QString cell = w.compare()->table()->item(1, CompareTable::kRms)->text();
        QCOMPARE(cell, QString::number(rms, 'g', 4));
        // A sine's CSV has no step figures (its θ_d changes every row): the step columns stay
        // hidden, as for the sine run beside it.
        QCOMPARE(w.compare()->table()->item(1, CompareTable::kRise)->text(), QString("—"));
        QVERIFY(w.compare()->table()->isColumnHidden(CompareTable::kRise));
        // Not a run's CSV: refused in words, the history as it was.
        const QString bad = dir_.filePath("other.csv");
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("x,y\n1,2\n");
        f.close();
        const int before = w.history().size();
        QVERIFY(!w.open_overlay_csv(bad, &error));
        QVERIFY2(error.contains("no column t_s"), qPrintable(error));
        QCOMPARE(w.history().size(), before);
    }

    // An overlay holds 60 s of a run per series (1 MB): only the series shown get theirs.
    void an_overlay_is_held_only_for_the_series_shown() {
        MainWindow w(false);
        w.show();
        QVERIFY(table5_csv_over_table6(w, dir_.filePath("held.csv")));
        PlotPanel& plots = *w.plots();
        const int p_L = 3;  // kPlotChannels: p_L, which the θ plot can show but does not
        QCOMPARE(QString(hil::ui::kPlotChannels[p_L].column), QString("p_L_Pa"));
        LivePlot& theta = *plots.plot(PlotPanel::kTheta);
        const int series = plots.series_of(PlotPanel::kTheta, p_L);
        QVERIFY(!plots.signal_shown(PlotPanel::kTheta, p_L));
        QVERIFY(!theta.overlay_graph(series));
        plots.set_signal_shown(PlotPanel::kTheta, p_L, true);
        QVERIFY(theta.overlay_graph(series));
        QCOMPARE(theta.overlay_graph(series)->dataCount(), 500);
        QCOMPARE(theta.overlay_graph(series)->data()->at(10)->value,
                 plots.plot(PlotPanel::kPressure)->overlay_graph(0)->data()->at(10)->value);
        plots.set_signal_shown(PlotPanel::kTheta, p_L, false);
        QVERIFY(!theta.overlay_graph(series));
        QCOMPARE(theta.overlay_graph(0)->dataCount(), 500);  // θ's own stays
    }

    void a_step_csv_from_disk_has_the_step_figures_of_its_run() {
        MainWindow w(false);
        w.show();
        const QString config = write_file(
            dir_.filePath("step.json"),
            R"({"reference": {"type": "step", "step_time_s": 0.1, "amplitude_deg": 5}})");
        QString error;
        QVERIFY2(w.open_config(config, &error), qPrintable(error));
        free_running(w, 1.0);
        QVERIFY(run_to_end(w));
        const QString path = dir_.filePath("step.csv");
        QVERIFY2(w.export_csv(path, &error), qPrintable(error));
        QVERIFY2(w.open_overlay_csv(path, &error), qPrintable(error));
        QTableWidget* table = w.compare()->table();
        QVERIFY(!table->isColumnHidden(CompareTable::kRise));
        for (int c : {CompareTable::kRise, CompareTable::kOvershoot, CompareTable::kSsError}) {
            QVERIFY(table->item(0, c)->text() != "—");
            QCOMPARE(table->item(1, c)->text(), table->item(0, c)->text());
        }
    }

    void the_cursors_read_the_csvs_differences() {
        MainWindow w(false);
        w.show();
        QVERIFY(run_preset(w, "paper_backstepping_2", 2.0));
        const QString csv = w.run().csv_path();
        PlotPanel* plots = w.plots();
        QTest::mouseClick(plots->measure_box(), Qt::LeftButton);
        QVERIFY(plots->measuring());
        plots->set_measure(0.5004, 1.5);  // snapped to the rows at 0.5 s and 1.5 s
        QCOMPARE(plots->measure(0), 0.5);
        QCOMPARE(plots->measure(1), 1.5);
        const QVector<double> theta = column(csv, "theta_deg");
        const QVector<double> p_L = column(csv, "p_L_Pa");
        const QVector<double> u = column(csv, "u_A");
        QVERIFY(near(plots->measure_delta(PlotPanel::kTheta, 0), theta[1500] - theta[500]));
        QVERIFY(near(plots->measure_delta(PlotPanel::kPressure, 0), (p_L[1500] - p_L[500]) * 1e-6));
        QVERIFY(near(plots->measure_delta(PlotPanel::kValve, 1), (u[1500] - u[500]) * 1e3));
        const QString text = plots->measure_readout()->text();
        QVERIFY2(text.contains("Δt</b> 1.000 s"), qPrintable(text));
        QVERIFY2(text.contains("Δθ " + QString::number(theta[1500] - theta[500], 'g', 4) + " deg"),
                 qPrintable(text));
        QVERIFY(plots->measure_readout()->wordWrap());

        // Dragging cursor A with the mouse moves it (and not the plot).
        LivePlot* plot = plots->plot(PlotPanel::kTheta);
        QCPAxis* time = plot->axisRect(0)->axis(QCPAxis::atBottom);
        const QCPRange before = time->range();
        const int y = plot->axisRect(0)->rect().center().y();
        const QPoint from(static_cast<int>(time->coordToPixel(plots->measure(0))), y);
        const QPoint to = from + QPoint(40, 0);
        QTest::mousePress(plot, Qt::LeftButton, {}, from);
        QMouseEvent move(QEvent::MouseMove, to, plot->mapToGlobal(to), Qt::NoButton, Qt::LeftButton,
                         {});
        QCoreApplication::sendEvent(plot, &move);
        QTest::mouseRelease(plot, Qt::LeftButton, {}, to);
        QVERIFY2(plots->measure(0) > 0.55, qPrintable(QString::number(plots->measure(0))));
        QCOMPARE(time->range().lower, before.lower);
        QVERIFY(near(plots->measure_delta(PlotPanel::kTheta, 0),
                     theta[1500] - theta[static_cast<int>(std::lround(plots->measure(0) * 1000))]));

        // Reset clears the readout.
        QTest::mouseClick(w.run_panel()->reset_button(), Qt::LeftButton);
        QVERIFY(!plots->measuring());
        QVERIFY(plots->measure_readout()->text().isEmpty());
    }

    void e2_to_e5_each_have_their_own_readable_axis() {
        MainWindow w(false);
        w.show();
        w.resize(1350, 720);  // a 1366×768 screen
        w.plots()->set_internal_visible(true);
        QVERIFY(run_preset(w, "paper_backstepping_2", 0.5));
        LivePlot* internal = w.plots()->plot(PlotPanel::kInternal);
        QCOMPARE(internal->axisRectCount(), 4);
        QStringList labels;
        for (int r = 0; r < 4; ++r) {
            QCPAxisRect* rect = internal->axisRect(r);
            QVERIFY2(rect->height() >= 40, qPrintable(QString::number(rect->height())));
            labels << rect->axis(QCPAxis::atLeft)->label();
            // Its own scale: the axis spans that signal's values, not the others'.
            bool ok = false;
            const QCPRange values = internal->series_graph(r)->getValueRange(ok);
            QVERIFY(ok);
            const QCPRange axis = rect->axis(QCPAxis::atLeft)->range();
            QVERIFY(axis.size() < 10 * std::max(values.size(), 1e-300));
        }
        QCOMPARE(labels.size(), 4);
        QVERIFY(labels[1].contains("e_3"));
    }

    void the_xy_dock_draws_any_column_against_any() {
        MainWindow w(false);
        w.show();
        QVERIFY(run_preset(w, "paper_backstepping_2", 0.5));
        const QString csv = w.run().csv_path();
        hil::ui::XyPlot* xy = w.xy();
        QCOMPARE(xy->x_column()->count(), csv_rows(csv).isEmpty() ? 0 : xy->x_column()->count());
        // The columns by their symbols and the plots' units, not the CSV's names and SI.
        QVERIFY(xy->x_column()->findText("e_3 [MPa]") >= 0);
        QVERIFY(xy->x_column()->findText("x_v [mm]") >= 0);
        QVERIFY(xy->x_column()->findText("x_v_m") < 0);
        struct Pair {
            const char *x, *y;
            double x_scale, y_scale;
            const char *x_label, *y_label;
        };
        for (const Pair& p :
             {Pair{"x_v_m", "p_L_Pa", 1e3, 1e-6, "x_v [mm]", "p_L [MPa]"},
              Pair{"theta_deg", "theta_dot_rad_s", 1.0, 1.0, "θ [deg]", "dθ/dt [rad/s]"}}) {
            xy->choose(p.x, p.y);
            QCOMPARE(xy->x_column_name(), QString(p.x));
            QCOMPARE(xy->plot()->xAxis->label(), QString(p.x_label));
            QCOMPARE(xy->plot()->yAxis->label(), QString(p.y_label));
            const QVector<double> xs = column(csv, p.x), ys = column(csv, p.y);
            QCOMPARE(xy->curve()->dataCount(), xs.size());
            for (int i = 0; i < xs.size(); i += 53) {
                QCOMPARE(xy->curve()->data()->at(i)->key, xs[i] * p.x_scale);
                QCOMPARE(xy->curve()->data()->at(i)->value, ys[i] * p.y_scale);
            }
        }
        QString error;
        QVERIFY(run_preset(w, "paper_backstepping_1", 0.3));
        QVERIFY2(w.overlay_run(0, &error), qPrintable(error));
        QCOMPARE(xy->overlay_curve()->dataCount(), 500);
        QCOMPARE(xy->curve()->dataCount(), 300);
    }

    // Four earlier runs at once, each in its own pen, named in the legends, the compare table,
    // the XY dock and the Runs list; a fifth is refused in words; Remove overlay takes one off.
    void four_overlays_each_with_its_label_and_colour() {
        MainWindow w(false);
        w.show();
        const char* presets[] = {"paper_pid", "paper_backstepping_1", "paper_backstepping_2",
                                 "paper_backstepping_1", "paper_backstepping_2"};
        for (const char* preset : presets) QVERIFY(run_preset(w, preset, 0.2));
        QCOMPARE(w.history().size(), 5);
        for (int i = 0; i < 4; ++i) {
            w.runs_panel()->select(i);
            QCOMPARE(w.runs_panel()->overlay_button()->text(), QString("Overlay"));
            QTest::mouseClick(w.runs_panel()->overlay_button(), Qt::LeftButton);
            QCOMPARE(w.runs_panel()->overlay_button()->text(), QString("Remove overlay"));
        }
        QCOMPARE(w.overlay_count(), 4);
        LivePlot* theta = w.plots()->plot(PlotPanel::kTheta);
        QSet<QRgb> colours;
        QSet<int> dashes;
        for (int slot = 0; slot < 4; ++slot) {
            QCPGraph* g = theta->overlay_graph(0, slot);
            QVERIFY(g);
            QCOMPARE(g->dataCount(), 200);
            QCOMPARE(g->name(), QString("θ · Run %1").arg(slot + 1));
            QVERIFY(theta->legend->hasItemWithPlottable(g));
            colours.insert(g->pen().color().rgb());
            dashes.insert(static_cast<int>(g->pen().style()));
            // The compare table: its label in its θ line's colour.
            QTableWidgetItem* cell = w.compare()->table()->item(slot + 1, CompareTable::kRun);
            QCOMPARE(cell->text(), w.history().runs()[slot].label);
            QCOMPARE(cell->foreground().color().rgb(), g->pen().color().rgb());
            QCOMPARE(w.runs_panel()->table()->item(slot, 0)->foreground().color().rgb(),
                     g->pen().color().rgb());
            QVERIFY(w.xy()->overlay_curve(slot)->visible());
            QCOMPARE(w.xy()->overlay_curve(slot)->name(), QString("Run %1").arg(slot + 1));
        }
        QCOMPARE(colours.size(), 4);
        QCOMPARE(dashes.size(), 4);
        QCOMPARE(w.compare()->table()->rowCount(), 5);
        QVERIFY(w.xy()->plot()->legend->visible());
        const QString readout = theta->readout(0.1);
        for (int run = 1; run <= 4; ++run)
            QVERIFY2(readout.contains(QString("(θ · Run %1 ").arg(run)), qPrintable(readout));

        // A fifth: refused in words, nothing changed.
        w.runs_panel()->select(4);
        QTest::mouseClick(w.runs_panel()->overlay_button(), Qt::LeftButton);
        QVERIFY2(w.banner()->isVisible() && w.banner()->text().contains("4 runs are overlaid"),
                 qPrintable(w.banner()->text()));
        QCOMPARE(w.overlay_count(), 4);
        // Remove overlay on Run 2: the others keep their slots and pens; Run 5 then takes the
        // free slot.
        const QPen run3 = theta->overlay_graph(0, 2)->pen();
        w.runs_panel()->select(1);
        QTest::mouseClick(w.runs_panel()->overlay_button(), Qt::LeftButton);
        QCOMPARE(w.overlay_count(), 3);
        QVERIFY(!w.is_overlaid(w.history().runs()[1].csv_path));
        QVERIFY(!theta->overlay_graph(0, 1));
        QVERIFY(!w.xy()->overlay_curve(1)->visible());
        QCOMPARE(theta->overlay_graph(0, 2)->pen(), run3);
        QCOMPARE(w.compare()->table()->rowCount(), 4);
        QCOMPARE(w.compare()->table()->item(2, CompareTable::kRun)->text(),
                 w.history().runs()[2].label);
        w.runs_panel()->select(4);
        QTest::mouseClick(w.runs_panel()->overlay_button(), Qt::LeftButton);
        QCOMPARE(w.overlay_count(), 4);
        QCOMPARE(theta->overlay_graph(0, 1)->name(), QString("θ · Run 5"));
        QCOMPARE(w.compare()->table()->item(2, CompareTable::kRun)->text(),
                 w.history().runs()[4].label);

        // While a run streams the overlays are drawn solid (a dashed line costs a frame 3-4 ms
        // per plot more: gui-bench), in their colours; dashed again once it has ended.
        w.runs_panel()->keep()->setValue(10);    // a sixth run without the history-full question
        w.run_panel()->set_mode({true, false});  // paced: it stays Running long enough to look
        type_into(w.run_panel()->duration(), "1");
        QTest::mouseClick(w.run_panel()->start_button(), Qt::LeftButton);
        QVERIFY(wait_for_state(w, hil::ui::RunBridge::State::Running, 10000));
        for (int slot = 0; slot < 4; ++slot) {
            QCOMPARE(theta->overlay_graph(0, slot)->pen().style(), Qt::SolidLine);
            QCOMPARE(
                theta->overlay_graph(0, slot)->pen().color().rgb(),
                LivePlot::overlay_pen(theta->series(0).color, Qt::SolidLine, slot).color().rgb());
        }
        QVERIFY(wait_for_state(w, hil::ui::RunBridge::State::Ended, 30000));
        QSet<int> after;
        for (int slot = 0; slot < 4; ++slot)
            after.insert(static_cast<int>(theta->overlay_graph(0, slot)->pen().style()));
        QCOMPARE(after, dashes);
    }

    // A run's label is typed in its Run cell: the legends, the compare table and the next
    // session's list take it; an empty one is refused and the label kept.
    void a_run_label_is_the_users_to_type() {
        {
            MainWindow w(false);
            w.show();
            QVERIFY(run_preset(w, "paper_backstepping_1", 0.2));
            QVERIFY(run_preset(w, "paper_backstepping_2", 0.2));
            QString error;
            QVERIFY2(w.overlay_run(0, &error), qPrintable(error));
            w.findChild<QDockWidget*>("dock_runs")->raise();
            QTableWidget* runs = w.runs_panel()->table();
            QTableWidgetItem* cell = runs->item(0, 0);
            QVERIFY(cell->flags() & Qt::ItemIsEditable);
            QVERIFY(!(runs->item(0, 1)->flags() & Qt::ItemIsEditable));
            runs->editItem(cell);
            auto* editor = qobject_cast<QLineEdit*>(runs->indexWidget(runs->model()->index(0, 0)));
            QVERIFY(editor);
            editor->selectAll();
            QTest::keyClicks(editor, "Table 5 · stiff");
            QTest::keyClick(editor, Qt::Key_Return);  // the delegate commits on the next loop
            QTRY_COMPARE(w.history().runs()[0].label, QString("Table 5 · stiff"));
            QCOMPARE(w.plots()->plot(PlotPanel::kTheta)->overlay_graph(0)->name(),
                     QString("θ · Table 5"));
            QCOMPARE(w.compare()->table()->item(1, CompareTable::kRun)->text(),
                     QString("Table 5 · stiff"));
            // Empty: refused, kept.
            runs->editItem(runs->item(0, 0));
            editor = qobject_cast<QLineEdit*>(runs->indexWidget(runs->model()->index(0, 0)));
            QVERIFY(editor);
            editor->selectAll();
            QTest::keyClick(editor, Qt::Key_Delete);
            QTest::keyClick(editor, Qt::Key_Return);
            QTRY_VERIFY2(w.banner()->text().contains("cannot be empty"),
                         qPrintable(w.banner()->text()));
            QCOMPARE(w.history().runs()[0].label, QString("Table 5 · stiff"));
            QCOMPARE(runs->item(0, 0)->text(), QString("Table 5 · stiff"));
            w.save_session_runs();  // as closing the interactive window does
        }
        MainWindow again(false);
        QCOMPARE(again.restore_session_runs(), 2);
        QVERIFY2(again.history().runs()[0].label.startsWith("Table 5 (last session)"),
                 qPrintable(again.history().runs()[0].label));
    }
};

QTEST_MAIN(TestUiCompare)
#include "tst_ui_compare.moc"
