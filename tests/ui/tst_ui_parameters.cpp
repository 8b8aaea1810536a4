// The parameter table through the real view: edits change the next run, bad cells are refused
// with the allowed range, derived values follow as you type, the controller model can differ.
#include <QCheckBox>
#include <QLabel>
#include <QTableWidget>

#include "ui_test_support.h"

using hil::ui::MainWindow;
using hil::ui::ParameterTableModel;
using namespace ui_test;

class TestUiParameters : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

  private slots:
    void initTestCase() { isolate_settings(dir_); }

    void editing_a_parameter_changes_the_next_run() {
        MainWindow w(false);
        w.show();
        free_running(w, 1.0);
        QVERIFY(run_to_end(w));
        const hil::RunMetrics before = w.run().summary()->metrics();

        QTableView* view = w.parameters()->view();
        QVERIFY(type_into_cell(view, row_of(w, "m"), ParameterTableModel::kPlant, "12"));
        QCOMPARE(w.parameters()->model()->plant().m, 12.0);
        QCOMPARE(
            view->model()->index(row_of(w, "m"), ParameterTableModel::kPlant).data().toString(),
            QString("12"));

        QVERIFY(run_to_end(w));
        const hil::RunMetrics after = w.run().summary()->metrics();
        QVERIFY(after.rms_error_deg != before.rms_error_deg);
        // And it is exactly the run of a config with m = 12.
        hil::RunConfig expected = preset("paper_backstepping_2");
        expected.plant.m = 12.0;
        expected.duration_s = 1.0;
        const hil::app::RunSummary batch = hil::app::run_batch(expected, "");
        QCOMPARE(after.rms_error_deg, batch.metrics().rms_error_deg);
        QCOMPARE(after.ss_max_error_deg, batch.metrics().ss_max_error_deg);
    }

    void out_of_range_cell_is_refused_with_the_range() {
        MainWindow w(false);
        w.show();
        QTableView* view = w.parameters()->view();
        const int row = row_of(w, "D");
        QVERIFY(type_into_cell(view, row, ParameterTableModel::kPlant, "5"));
        QCOMPARE(w.parameters()->model()->plant().D, 0.02);
        QCOMPARE(view->model()->index(row, ParameterTableModel::kPlant).data().toString(),
                 QString("0.02"));
        QLabel* message = w.parameters()->message();
        QVERIFY(message->isVisible());
        QVERIFY2(message->text().contains("[0.005, 0.2]"), qPrintable(message->text()));
        QVERIFY(message->text().contains("stays 0.02"));
        // Not a number, and not finite: refused the same way.
        QVERIFY(type_into_cell(view, row, ParameterTableModel::kPlant, "abc"));
        QVERIFY2(message->text().contains("not a number"), qPrintable(message->text()));
        QVERIFY(type_into_cell(view, row, ParameterTableModel::kPlant, "nan"));
        QCOMPARE(w.parameters()->model()->plant().D, 0.02);
        // In range but inconsistent with the others (a rod wider than the piston): refused too.
        QVERIFY(type_into_cell(view, row_of(w, "d"), ParameterTableModel::kPlant, "0.03"));
        QCOMPARE(w.parameters()->model()->plant().d, 0.01);
        QVERIFY2(message->text().contains("d "), qPrintable(message->text()));
        // A good edit clears the message.
        QVERIFY(type_into_cell(view, row, ParameterTableModel::kPlant, "0.021"));
        QCOMPARE(w.parameters()->model()->plant().D, 0.021);
        QVERIFY(!message->isVisible());
    }

    void derived_values_follow_as_you_type_and_are_read_only() {
        MainWindow w(false);
        w.show();
        QTableView* view = w.parameters()->view();
        const QModelIndex a1 = view->model()->index(row_of(w, "A_1"), ParameterTableModel::kPlant);
        QCOMPARE(a1.data().toString(), QString("0.000314159"));
        QVERIFY(!(a1.flags() & Qt::ItemIsEditable));
        QLineEdit* editor = type_into_cell(view, row_of(w, "D"), ParameterTableModel::kPlant,
                                           "0.04", Qt::Key_unknown);
        QVERIFY(editor);
        QCOMPARE(a1.data().toString(), QString("0.00125664"));  // π·0.04²/4, before any commit
        QCOMPARE(w.parameters()->model()->plant().D, 0.02);
        QTest::keyClick(editor, Qt::Key_Escape);
        QCoreApplication::processEvents();
        QCOMPARE(a1.data().toString(), QString("0.000314159"));
        QCOMPARE(w.parameters()->model()->plant().D, 0.02);
    }

    // An FMU plant: the dock shows the FMU's parameters (Table 3 stays as the controller's
    // model); a value out of the FMU's range is refused in words, a good one runs exactly.
    void an_fmu_plant_shows_its_own_parameters() {
        const QString mapping =
            QString(R"({"path":"%1/mass_spring.fmu","inputs":{"u_A":"valve_mA"},)"
                    R"("outputs":{"theta_rad":"angle_deg","theta_dot_rad_s":"rate"},)"
                    R"("parameters":{"J":0.8}})")
                .arg(HIL_TEST_FMU_DIR);
        QStringList errors;
        const auto config =
            hil::app::load_config(hil::app::preset_path("open_loop_sine"),
                                  {"plant.model=fmu", "plant.fmu=" + QString(mapping),
                                   "simulation.duration_s=1", "simulation.t_ss_s=0.5"},
                                  &errors);
        QVERIFY2(config, qPrintable(errors.join('\n')));
        MainWindow w(false);
        w.load(*config, "spring.json");
        w.show();
        QTableWidget* table = w.parameters()->fmu_table();
        QVERIFY(table->isVisible());
        QCOMPARE(table->rowCount(), 5);
        QCOMPARE(table->item(0, 0)->text(), QString("J"));
        QCOMPARE(table->item(0, 1)->text(), QString("0.8"));
        QCOMPARE(table->item(0, 2)->text(), QString("kg.m2"));
        QVERIFY(type_into_cell(table, 0, 1, "-2"));
        QLabel* message = w.parameters()->message();
        QVERIFY(message->isVisible());
        QVERIFY2(message->text().contains("J = \"-2\" refused") &&
                     message->text().contains("[1e-06, inf]"),
                 qPrintable(message->text()));
        QCOMPARE(table->item(0, 1)->text(), QString("0.8"));
        QVERIFY(type_into_cell(table, 0, 1, "1.25"));
        QVERIFY(!message->isVisible());
        const hil::RunConfig edited = w.edited_config();
        QVERIFY(edited.plant_fmu);
        bool found = false;
        for (const auto& [name, value] : edited.plant_fmu->parameters)
            if (name == "J") found = value == 1.25;
        QVERIFY(found);
        free_running(w, 1.0);
        QVERIFY(run_to_end(w));
        const auto expected = hil::app::load_config(
            hil::app::preset_path("open_loop_sine"),
            {"plant.model=fmu", "plant.fmu=" + QString(mapping).replace("0.8", "1.25"),
             "simulation.duration_s=1", "simulation.t_ss_s=0.5"},
            &errors);
        QVERIFY(expected);
        const hil::app::RunSummary batch = hil::app::run_batch(*expected, "");
        QCOMPARE(w.run().summary()->metrics().rms_error_deg, batch.metrics().rms_error_deg);
    }

    void controller_model_can_differ_from_the_plant() {
        MainWindow w(false);
        w.show();
        QTableView* view = w.parameters()->view();
        const int row = row_of(w, "m");
        const QModelIndex model_cell = view->model()->index(row, ParameterTableModel::kModel);
        QVERIFY(!(model_cell.flags() & Qt::ItemIsEditable));  // "same as plant"
        w.parameters()->same_as_plant()->click();
        QVERIFY(model_cell.flags() & Qt::ItemIsEditable);
        QVERIFY(type_into_cell(view, row, ParameterTableModel::kModel, "8"));
        QCOMPARE(w.edited_config().controller_model_overrides.size(), std::size_t{1});
        QCOMPARE(w.edited_config().controller_model_overrides[0].first, std::string("m"));
        QCOMPARE(w.edited_config().controller_model_overrides[0].second, 8.0);
        QCOMPARE(w.edited_config().plant.m, 6.4);
        // The plant column still edits the plant, and the model follows it where not overridden.
        QVERIFY(type_into_cell(view, row_of(w, "F_N"), ParameterTableModel::kPlant, "12"));
        QCOMPARE(
            view->model()->index(row_of(w, "F_N"), ParameterTableModel::kModel).data().toString(),
            QString("12"));

        free_running(w, 1.0);
        QVERIFY(run_to_end(w));
        hil::RunConfig expected = w.edited_config();
        const hil::app::RunSummary batch = hil::app::run_batch(expected, "");
        QCOMPARE(w.run().summary()->metrics().rms_error_deg, batch.metrics().rms_error_deg);
        expected.controller_model_overrides.clear();
        QVERIFY(hil::app::run_batch(expected, "").metrics().rms_error_deg !=
                batch.metrics().rms_error_deg);

        // Back to "same as plant": the override is gone.
        w.parameters()->same_as_plant()->click();
        QVERIFY(w.edited_config().controller_model_overrides.empty());
        QCOMPARE(model_cell.data().toString(), QString("6.4"));
    }
};

QTEST_MAIN(TestUiParameters)
#include "tst_ui_parameters.moc"
