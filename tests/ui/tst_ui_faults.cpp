// The Faults dock through the real widgets: a fault preset's rows, torque and safety shown and
// saved back equal; a bad fault or safety value refused in the reader's words and never in the
// config; a run's fault and safety events marked on every plot at their periods and listed; the
// measured θ beside the true one; Inject now reaching the loop at a period boundary, logged in
// the CSV and reported in the summary.
#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QSignalSpy>
#include <QTableWidget>
#include <cmath>

#include "app/config_json.h"
#include "ui/enum_combo.h"
#include "ui/fault_list_editor.h"
#include "ui/faults_panel.h"
#include "ui/live_plot.h"
#include "ui/plot_panel.h"
#include "ui/safety_editor.h"
#include "ui/wave_editor.h"
#include "ui_test_support.h"

using hil::FaultKind;
using hil::FaultTarget;
using hil::Sensor;
using hil::ui::FaultListEditor;
using hil::ui::LivePlot;
using hil::ui::MainWindow;
using hil::ui::PlotPanel;
using hil::ui::SafetyEditor;
using namespace ui_test;

namespace {

void type_line(QLineEdit* edit, const QString& text) {
    edit->setFocus();
    edit->selectAll();
    if (text.isEmpty()) {
        QTest::keyClick(edit, Qt::Key_Delete);
    } else {
        QTest::keyClicks(edit, text);
    }
    QTest::keyClick(edit, Qt::Key_Return);
}

// Fills the fault form as a user does (target, kind, then the numbers).
void fill_form(FaultListEditor* e, FaultTarget target, FaultKind kind, const QString& at,
               const QString& value, const QString& until = {}) {
    hil::ui::set_enum_value(e->target(), target);
    hil::ui::set_enum_value(e->kind(), kind);
    type_line(e->at(), at);
    if (e->value()->isEnabled()) type_line(e->value(), value);
    type_line(e->until(), until);
}

bool contains_near(const QVector<double>& times, double t, double tol = 1e-9) {
    for (double x : times)
        if (std::abs(x - t) <= tol) return true;
    return false;
}

QStringList comment_lines(const QString& path) {
    QFile file(path);
    QStringList out;
    if (!file.open(QIODevice::ReadOnly)) return out;
    for (const QByteArray& line : file.readAll().split('\n'))
        if (line.startsWith('#')) out << QString::fromUtf8(line);
    return out;
}

}  // namespace

class TestUiFaults : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

  private slots:
    void initTestCase() { isolate_settings(dir_); }

    void a_preset_shows_its_faults_torque_and_safety_and_saves_back_equal() {
        MainWindow w(false);
        w.show();
        QString error;
        QVERIFY2(w.open_config(":/presets/valve_stuck.json", &error), qPrintable(error));
        FaultListEditor* list = w.faults_panel()->faults();
        QCOMPARE(list->table()->rowCount(), 1);
        QCOMPARE(list->table()->item(0, FaultListEditor::kAt)->text(), QString("3"));
        QCOMPARE(list->table()->item(0, FaultListEditor::kTarget)->text(), QString("valve"));
        QCOMPARE(list->table()->item(0, FaultListEditor::kKind)->text(), QString("stuck_spool"));
        SafetyEditor* safety = w.faults_panel()->safety();
        QVERIFY(safety->enabled()->isChecked());
        QCOMPARE(safety->field(SafetyEditor::kMaxError)->text(), QString("1"));
        QCOMPARE(safety->field(SafetyEditor::kArmAfter)->text(), QString("0.5"));
        QCOMPARE(safety->field(SafetyEditor::kThetaMargin)->text(), QString("5"));
        QVERIFY(safety->field(SafetyEditor::kMaxSpeed)->text().isEmpty());  // off
        QCOMPARE(hil::ui::enum_value<hil::SafetyReaction>(safety->reaction()),
                 hil::SafetyReaction::Stop);
        QVERIFY(!w.faults_panel()->torque_on()->isChecked());
        // The config the run starts with is the preset's, as --batch reads it.
        QStringList errors;
        const auto checked = w.checked_config(&errors);
        QVERIFY2(checked, qPrintable(errors.join("\n")));
        QCOMPARE(hil::app::config_to_json(*checked),
                 hil::app::config_to_json(preset("valve_stuck")));

        QVERIFY2(w.open_config(":/presets/wearer_push.json", &error), qPrintable(error));
        QVERIFY(w.faults_panel()->torque_on()->isChecked());
        hil::ui::WaveEditor* torque = w.faults_panel()->torque();
        QCOMPARE(hil::ui::enum_value<hil::WaveKind>(torque->kind()), hil::WaveKind::Step);
        QCOMPARE(torque->field(hil::ui::WaveEditor::kAmplitude)->si(), 5.0);
        QCOMPARE(torque->field(hil::ui::WaveEditor::kStepTime)->si(), 2.5);
        QCOMPARE(list->table()->rowCount(), 0);

        // Edit: a second fault, the torque's amplitude, a safety limit, the seed; save; reopen.
        // Typed in the plots' unit (MPa/s), kept in SI by the config.
        fill_form(list, FaultTarget::of(Sensor::p1), FaultKind::Drift, "2", "1", "4.5");
        QTest::mouseClick(list->add_button(), Qt::LeftButton);
        QCOMPARE(list->table()->rowCount(), 1);
        type_into(torque->field(hil::ui::WaveEditor::kAmplitude), "-7.25");
        safety->enabled()->setChecked(true);
        type_line(safety->field(SafetyEditor::kPressureMax), "22");  // MPa
        hil::ui::set_enum_value(safety->reaction(), hil::SafetyReaction::CentreValve);
        type_into(w.faults_panel()->seed(), "42");
        QVERIFY(w.unsaved());
        const hil::RunConfig edited = w.edited_config();
        QCOMPARE(edited.faults.count, std::size_t{1});
        QCOMPARE(edited.faults.items[0].value, 1e6);
        QCOMPARE(edited.faults.items[0].until_s, 4.5);
        QCOMPARE(edited.disturbance.torque.shape.amplitude, -7.25);
        QCOMPARE(edited.safety.pressure_max_pa, 2.2e7);
        QCOMPARE(edited.safety.reaction, hil::SafetyReaction::CentreValve);
        QCOMPARE(edited.faults_seed, 42ULL);
        const QString path = dir_.filePath("edited_faults.json");
        QVERIFY2(w.save_config_to(path, &error), qPrintable(error));
        MainWindow again(false);
        QVERIFY2(again.open_config(path, &error), qPrintable(error));
        QCOMPARE(again.faults_panel()->faults()->table()->rowCount(), 1);
        QCOMPARE(again.faults_panel()->safety()->field(SafetyEditor::kPressureMax)->text(),
                 QString("22"));
        QCOMPARE(hil::app::config_to_json(again.edited_config()),
                 hil::app::config_to_json(w.edited_config()));

        // Change the row, then remove it.
        list->table()->selectRow(0);
        QCOMPARE(list->at()->text(), QString("2"));     // the form shows the selected row
        QCOMPARE(list->value()->text(), QString("1"));  // MPa/s, as typed
        QCOMPARE(list->table()->item(0, FaultListEditor::kValue)->text(), QString("1 MPa/s"));
        type_line(list->value(), "-0.3");
        QTest::mouseClick(list->apply_button(), Qt::LeftButton);
        QCOMPARE(w.edited_config().faults.items[0].value, -3e5);
        list->table()->selectRow(0);
        QTest::mouseClick(list->remove_button(), Qt::LeftButton);
        QCOMPARE(w.edited_config().faults.count, std::size_t{0});
    }

    void a_bad_fault_or_safety_value_is_refused_in_words_and_never_used() {
        MainWindow w(false);
        w.show();
        FaultListEditor* list = w.faults_panel()->faults();
        // f of a blockage is in [0, 1]: 2 is refused, not clamped to 1.
        fill_form(list, FaultTarget::valve(), FaultKind::Blockage, "1", "2");
        QTest::mouseClick(list->add_button(), Qt::LeftButton);
        QCOMPARE(list->table()->rowCount(), 0);
        QCOMPARE(w.edited_config().faults.count, std::size_t{0});
        QVERIFY(list->message()->isVisible());
        const QString message = list->message()->text();
        QVERIFY2(message.contains("faults[0].value") && message.contains("value 2") &&
                     message.contains("[0, 1]"),
                 qPrintable(message));
        QVERIFY2(w.banner()->text().contains("faults[0].value"), qPrintable(w.banner()->text()));
        QCOMPARE(w.run().state(), hil::ui::RunBridge::State::Idle);  // nothing was started
        // A good fault added after it: the refusal's banner is resolved and goes.
        fill_form(list, FaultTarget::valve(), FaultKind::Blockage, "1", "0.5");
        QTest::mouseClick(list->add_button(), Qt::LeftButton);
        QCOMPARE(list->table()->rowCount(), 1);
        QVERIFY2(!w.banner()->isVisible(), qPrintable(w.banner()->text()));
        list->table()->selectRow(0);
        QTest::mouseClick(list->remove_button(), Qt::LeftButton);
        QCOMPARE(list->table()->rowCount(), 0);

        type_line(list->value(), "half");
        QTest::mouseClick(list->add_button(), Qt::LeftButton);
        QVERIFY2(list->message()->text().contains("expected a number"),
                 qPrintable(list->message()->text()));
        fill_form(list, FaultTarget::of(Sensor::theta), FaultKind::Offset, "3", "0.01", "2");
        QTest::mouseClick(list->add_button(), Qt::LeftButton);
        QVERIFY2(list->message()->text().contains("faults[0].until_s") &&
                     list->message()->text().contains("must be after at_s = 3"),
                 qPrintable(list->message()->text()));
        fill_form(list, FaultTarget::of(Sensor::theta), FaultKind::Offset, "-1", "0.01");
        QTest::mouseClick(list->add_button(), Qt::LeftButton);
        QVERIFY2(list->message()->text().contains("faults[0].at_s: value -1 s is outside"),
                 qPrintable(list->message()->text()));
        QCOMPARE(w.edited_config().faults.count, std::size_t{0});

        // The valid one goes in exactly as typed.
        fill_form(list, FaultTarget::valve(), FaultKind::Blockage, "1.5", "0.35");
        QTest::mouseClick(list->add_button(), Qt::LeftButton);
        QCOMPARE(w.edited_config().faults.count, std::size_t{1});
        QCOMPARE(w.edited_config().faults.items[0].value, 0.35);
        QCOMPARE(w.edited_config().faults.items[0].at_s, 1.5);

        // Safety: 200° is outside [0, 180] deg; the field goes back, the monitor keeps its limit.
        SafetyEditor* safety = w.faults_panel()->safety();
        safety->enabled()->setChecked(true);
        type_line(safety->field(SafetyEditor::kMaxError), "1.5");
        QCOMPARE(w.edited_config().safety.max_error_rad, 1.5 * hil::kRadPerDeg);
        type_line(safety->field(SafetyEditor::kMaxError), "200");
        QVERIFY2(safety->message()->text().contains("safety.max_error_deg") &&
                     safety->message()->text().contains("value 200 deg is outside") &&
                     safety->message()->text().contains("[0, 180] deg"),
                 qPrintable(safety->message()->text()));
        QCOMPARE(safety->field(SafetyEditor::kMaxError)->text(), QString("1.5"));
        QCOMPARE(w.edited_config().safety.max_error_rad, 1.5 * hil::kRadPerDeg);

        // Pressures are typed in MPa and refused in MPa: p1 and p2 are absolute (≥ 0), and the
        // reduced model's p_L may be negative.
        QLineEdit* p_min = safety->field(SafetyEditor::kPressureMin);
        QLineEdit* p_max = safety->field(SafetyEditor::kPressureMax);
        type_line(p_max, "21.5");
        QCOMPARE(w.edited_config().safety.pressure_max_pa, 21.5e6);
        type_line(p_min, "-2");
        QVERIFY2(safety->message()->text().contains("safety p min [MPa]: value -2 MPa") &&
                     safety->message()->text().contains("value -2 MPa is outside") &&
                     safety->message()->text().contains("[0, 100] MPa"),
                 qPrintable(safety->message()->text()));
        QVERIFY(p_min->text().isEmpty());
        type_line(p_min, "25");
        QVERIFY2(safety->message()->text().contains("p min = 25 MPa is not below p max = 21.5 MPa"),
                 qPrintable(safety->message()->text()));
        QVERIFY(std::isnan(w.edited_config().safety.pressure_min_pa));
        safety->set_plant_model(hil::PlantKind::Reduced);
        type_line(p_min, "-2");
        QVERIFY(safety->message()->isHidden());
        QCOMPARE(w.edited_config().safety.pressure_min_pa, -2e6);
        QCOMPARE(w.run().state(), hil::ui::RunBridge::State::Idle);
    }

    void a_run_marks_its_faults_and_safety_events_on_every_plot() {
        MainWindow w(false);
        w.show();
        QString error;
        QVERIFY2(w.open_config(":/presets/valve_stuck.json", &error), qPrintable(error));
        w.run_panel()->set_mode({false, false});
        QVERIFY(run_to_end(w));
        const hil::app::RunSummary& summary = *w.run().summary();
        QCOMPARE(summary.outcome, hil::app::RunOutcome::SafetyStop);
        const double effective = summary.engine.faults.times[0].effective_s;
        const double fired = summary.engine.safety.events[0].t_s;
        QCOMPARE(effective, 3.0);
        for (int p = 0; p < PlotPanel::kPlotCount; ++p) {
            const QVector<double> marks =
                w.plots()->plot(static_cast<PlotPanel::PlotIndex>(p))->event_markers();
            QVERIFY2(contains_near(marks, effective) && contains_near(marks, fired),
                     qPrintable(QString("plot %1: %2 markers").arg(p).arg(marks.size())));
        }
        QCOMPARE(w.plots()->event_marks_s().size(), 2);  // each once (live, not again at the end)
        QVERIFY(w.plots()->change_marks_s().isEmpty());  // not live changes
        const QListWidget* events = w.faults_panel()->events();
        QCOMPARE(events->count(), 2);
        QCOMPARE(events->item(0)->text(),
                 QString("3.000 s  faults[0] valve stuck_spool took effect"));
        QVERIFY2(events->item(1)->text().startsWith(QString::number(fired, 'f', 3) +
                                                    " s  safety max_error"),
                 qPrintable(events->item(1)->text()));
        QVERIFY(!w.plots()
                     ->plot(PlotPanel::kTheta)
                     ->series_graph(PlotPanel::kMeasuredThetaSeries)
                     ->visible());  // no sensor fault: one θ
    }

    // A fault's value is typed in the unit the plots show (θ in degrees, pressures in MPa, the
    // spool in mm), its range written in that unit; the config keeps SI and the form says so.
    void fault_values_are_typed_in_the_plots_units() {
        MainWindow w(false);
        w.show();
        FaultListEditor* list = w.faults_panel()->faults();
        fill_form(list, FaultTarget::of(Sensor::theta), FaultKind::Offset, "1", "2");
        QLabel* rule = list->findChild<QLabel*>("fault_value_rule");
        QVERIFY(rule);
        QVERIFY2(rule->text().contains("deg") && rule->text().contains("the config keeps rad") &&
                     !rule->text().contains("] rad"),
                 qPrintable(rule->text()));
        QTest::mouseClick(list->add_button(), Qt::LeftButton);
        QCOMPARE(w.edited_config().faults.items[0].value, 2.0 * hil::kRadPerDeg);
        QCOMPARE(list->table()->item(0, FaultListEditor::kValue)->text(), QString("2 deg"));
        fill_form(list, FaultTarget::of(Sensor::x_v), FaultKind::Noise, "1", "0.05");
        QVERIFY2(rule->text().contains("mm"), qPrintable(rule->text()));
        QTest::mouseClick(list->add_button(), Qt::LeftButton);
        QCOMPARE(w.edited_config().faults.items[1].value, 0.05 * 1e-3);
        // Out of range: refused in the shown unit, nothing added.
        fill_form(list, FaultTarget::of(Sensor::theta), FaultKind::Offset, "1", "1e12");
        QTest::mouseClick(list->add_button(), Qt::LeftButton);
        QCOMPARE(list->table()->rowCount(), 2);
        QVERIFY2(list->message()->text().contains("faults[2].value: value 1e+12 deg is outside") &&
                     list->message()->text().contains(" deg ("),
                 qPrintable(list->message()->text()));
    }

    // After Inject now the form holds the injected fault: the selected row is let go, so that
    // Change row (once the run is over) cannot overwrite it with the injected values.
    void inject_now_lets_go_of_the_selected_row() {
        FaultListEditor list;
        hil::FaultList faults;
        faults.add({1.0, FaultTarget::of(Sensor::theta), FaultKind::Offset, 0.01});
        list.read(faults);
        list.show();
        list.set_running(true);
        list.table()->selectRow(0);
        QCOMPARE(list.at()->text(), QString("1"));
        QSignalSpy injected(&list, &FaultListEditor::inject_requested);
        fill_form(&list, FaultTarget::of(Sensor::p1), FaultKind::Offset, "", "0.5");
        QTest::mouseClick(list.inject_button(), Qt::LeftButton);
        QCOMPARE(injected.count(), 1);
        QVERIFY(list.table()->selectedItems().isEmpty());
        list.set_running(false);
        QVERIFY(!list.apply_button()->isEnabled());
        QCOMPARE(list.faults().items[0].target, FaultTarget::of(Sensor::theta));  // row 0 kept
    }

    void a_theta_sensor_fault_plots_the_measured_theta_beside_the_true_one() {
        MainWindow w(false);
        w.show();
        free_running(w, 1.0);
        FaultListEditor* list = w.faults_panel()->faults();
        fill_form(list, FaultTarget::of(Sensor::theta), FaultKind::Offset, "0.5", "0.573");  // deg
        QTest::mouseClick(list->add_button(), Qt::LeftButton);
        QVERIFY(run_to_end(w));
        const LivePlot* theta = w.plots()->plot(PlotPanel::kTheta);
        const QCPGraph* measured = theta->series_graph(PlotPanel::kMeasuredThetaSeries);
        QVERIFY(measured->visible());
        const auto* truth = theta->series_graph(0)->data().data();
        const auto* seen = measured->data().data();
        QCOMPARE(seen->size(), truth->size());
        const double offset_deg = 0.573;
        for (int k : {100, 499, 500, 900}) {
            const double d = (seen->constBegin() + k)->value - (truth->constBegin() + k)->value;
            QVERIFY2(std::abs(d - (k >= 500 ? offset_deg : 0.0)) < 1e-9,
                     qPrintable(QString("k %1: %2").arg(k).arg(d)));
        }
        QVERIFY(contains_near(w.plots()->event_marks_s(), 0.5));
    }

    void inject_now_reaches_the_loop_at_a_period_boundary() {
        MainWindow w(false);
        w.show();
        QString error;
        QVERIFY2(w.open_config(":/presets/wearer_push.json", &error), qPrintable(error));
        w.run_panel()->set_mode({true, false});  // real time: there is time to click
        type_into(w.run_panel()->duration(), "1.5");
        FaultListEditor* list = w.faults_panel()->faults();
        QVERIFY(!list->inject_button()->isEnabled());  // only while running
        QTest::mouseClick(w.run_panel()->start_button(), Qt::LeftButton);
        QVERIFY(QTest::qWaitFor([&] { return w.run().last_time_s() > 0.4; }, 5000));
        QVERIFY(list->inject_button()->isEnabled());
        QVERIFY(!list->add_button()->isEnabled());  // the run's list is fixed
        // A bad value is refused here too, and nothing reaches the loop.
        fill_form(list, FaultTarget::of(Sensor::theta), FaultKind::Gain, "", "20");
        QTest::mouseClick(list->inject_button(), Qt::LeftButton);
        QVERIFY2(list->message()->text().contains("faults[0].value") &&
                     list->message()->text().contains("[-1, 10]"),
                 qPrintable(list->message()->text()));
        fill_form(list, FaultTarget::of(Sensor::theta), FaultKind::Offset, "", "1.15");  // deg
        const double clicked_at = w.run().last_time_s();
        QTest::mouseClick(list->inject_button(), Qt::LeftButton);
        QVERIFY(wait_for_state(w, hil::ui::RunBridge::State::Ended));
        const hil::app::RunSummary& summary = *w.run().summary();
        QCOMPARE(summary.outcome, hil::app::RunOutcome::Completed);
        const hil::FaultReport& faults = summary.engine.faults;
        QCOMPARE(faults.faults.count, std::size_t{1});
        const hil::FaultSpec& f = faults.faults.items[0];
        QCOMPARE(f.target, FaultTarget::of(Sensor::theta));
        QCOMPARE(f.value, 1.15 * hil::kRadPerDeg);
        QVERIFY2(f.at_s > clicked_at && f.at_s < 1.5, qPrintable(QString::number(f.at_s)));
        const double k = f.at_s / 1e-3;
        QCOMPARE(std::round(k) * 1e-3, f.at_s);  // a period's time
        QCOMPARE(faults.times[0].effective_s, f.at_s);

        // The CSV: the change line just before the first row with the fault's bit set.
        const QString csv = w.run().csv_path();
        const QStringList rows = csv_rows(csv);
        const int active = csv_column(csv, "faults_active");
        const int theta_measured = csv_column(csv, "theta_measured_deg");
        QVERIFY(active > 0);
        QCOMPARE(theta_measured, -1);  // the header was written before: the config had none
        const int first = static_cast<int>(std::lround(k));
        QCOMPARE(rows[first - 1].split(',')[active], QString("0"));
        QCOMPARE(rows[first].split(',')[active], QString("1"));
        QCOMPARE(rows.last().split(',')[active], QString("1"));
        const QString expected =
            QString("# change: t=%1 s: faults[0] sensor.theta offset 1.15 deg injected")
                .arg(QString::number(f.at_s, 'g', 6));
        bool logged = false;
        for (const QString& line : comment_lines(csv)) logged |= line.startsWith(expected);
        QVERIFY2(logged, qPrintable(comment_lines(csv).join("\n")));
        QVERIFY(contains_near(w.plots()->event_marks_s(), f.at_s));
        QVERIFY(w.plots()
                    ->plot(PlotPanel::kTheta)
                    ->series_graph(PlotPanel::kMeasuredThetaSeries)
                    ->visible());
        QVERIFY(w.faults_panel()->events()->item(0)->text().contains("faults[0] sensor.theta"));
        QCOMPARE(w.edited_config().faults.count, std::size_t{0});  // not added to the next run's
    }
};

QTEST_MAIN(TestUiFaults)
#include "tst_ui_faults.moc"
