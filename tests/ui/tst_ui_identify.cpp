// Run ▸ Identify from recording…: the dialog fits a recording off the GUI thread (the window
// keeps handling events), shows the estimates and θ measured against simulated, Apply puts the
// fitted values into the Parameters dock exactly; Cancel stops a fit; a bad recording is
// refused in words.
#include <qcustomplot.h>

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QStatusBar>
#include <QTableWidget>

#include "core/enum_names.h"
#include "ui/controller_panel.h"
#include "ui/identify_dialog.h"
#include "ui_test_support.h"

using hil::ui::IdentifyDialog;
using hil::ui::MainWindow;
using namespace ui_test;

namespace {

// A 3 s recording of the excitation preset through the 16-bit sim card, made with β_e 5e8
// and k_v 0.03 (the window starts from Table 3's 7e8 and 0.0333).
QString rig_recording(const QString& path) {
    QStringList errors;
    const auto config = hil::app::load_config(
        ":/presets/identify_excitation.json",
        {"plant.parameters.beta_e=5e8", "plant.parameters.k_v=0.03", "daq.backend=sim",
         "daq.ai_noise_V=0.001", "daq.csv_values=measured", "simulation.duration_s=3"},
        &errors);
    if (!config) return {};
    const auto summary = hil::app::run_batch(*config, path.toStdString());
    return summary.csv_rows == 3000 ? path : QString();
}

IdentifyDialog* open_dialog(MainWindow& w) {
    QString error;
    if (!w.open_config(":/presets/identify_excitation.json", &error)) return nullptr;
    QAction* action = w.findChild<QAction*>("action_identify");
    if (!action) return nullptr;
    action->trigger();
    return w.findChild<IdentifyDialog*>();
}

}  // namespace

class TestUiIdentify : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString recording_;

  private slots:
    void initTestCase() {
        isolate_settings(dir_);
        recording_ = rig_recording(dir_.filePath("rig.csv"));
        QVERIFY(!recording_.isEmpty());
    }

    void fit_in_the_background_then_apply() {
        MainWindow w(false);
        w.show();
        IdentifyDialog* dialog = open_dialog(w);
        QVERIFY(dialog);
        QCOMPARE(dialog->params()->text(), QString("beta_e,F_N,mu_c,c_li,k_v"));
        dialog->recording()->setText(recording_);
        dialog->params()->setText("beta_e,k_v");
        dialog->validation()->setText(recording_);
        type_into(dialog->segment(), "0.5");
        QTest::mouseClick(dialog->start_button(), Qt::LeftButton);
        QVERIFY(dialog->running());
        QVERIFY(!dialog->apply_button()->isEnabled());
        // The GUI thread is free: a timer fires while the fit works.
        int ticks = 0;
        QTimer timer;
        connect(&timer, &QTimer::timeout, [&] { ++ticks; });
        timer.start(20);
        QVERIFY(QTest::qWaitFor([&] { return dialog->outcome().has_value(); }, 150000));
        QVERIFY2(ticks > 3, qPrintable(QString::number(ticks)));
        const hil::ident::Result fit = dialog->outcome()->fit;
        QVERIFY2(fit.converged(), qPrintable(dialog->progress_label()->text()));
        QVERIFY(dialog->progress_label()->text().startsWith("converged after"));
        QVERIFY(dialog->progress_label()->text().contains("theta_deg 99."));
        QVERIFY2(dialog->progress_label()->text().contains("on rig.csv: theta_deg 9"),
                 qPrintable(dialog->progress_label()->text()));
        QCOMPARE(fit.segments, std::size_t{6});  // 3 s in segments of 0.5 s
        QVERIFY(dialog->outcome()->report_json.find("\"segment_s\":0.5") != std::string::npos);
        QCOMPARE(dialog->table()->rowCount(), 2);
        QCOMPARE(dialog->table()->item(0, 0)->text(), QString("beta_e"));
        QCOMPARE(dialog->table()->item(0, 1)->text(), QString("7e+08"));
        const double beta_e = fit.estimates[0].value, k_v = fit.estimates[1].value;
        QVERIFY2(std::abs(beta_e - 5e8) < 5e-3 * 5e8, qPrintable(QString::number(beta_e)));
        QVERIFY2(std::abs(k_v - 0.03) < 5e-3 * 0.03, qPrintable(QString::number(k_v)));
        QCOMPARE(dialog->plot()->graphCount(), 2);
        QCOMPARE(dialog->plot()->graph(0)->dataCount(), 3000);
        QVERIFY(dialog->apply_button()->isEnabled());

        QVERIFY(!w.isWindowModified());
        QTest::mouseClick(dialog->apply_button(), Qt::LeftButton);
        const hil::PlantParameters& plant = w.parameters()->model()->plant();
        QCOMPARE(plant.beta_e, beta_e);  // exactly, as the report has it
        QCOMPARE(plant.k_v, k_v);
        QCOMPARE(plant.F_N, 10.0);      // not fitted: as it was
        QVERIFY(w.isWindowModified());  // marked as changed, as a typed edit is
        QStringList errors;
        const auto config = w.checked_config(&errors);
        QVERIFY(config);
        QCOMPARE(config->plant.beta_e, beta_e);
    }

    void cancel_stops_the_fit() {
        MainWindow w(false);
        w.show();
        IdentifyDialog* dialog = open_dialog(w);
        QVERIFY(dialog);
        dialog->recording()->setText(recording_);
        QTest::mouseClick(dialog->start_button(), Qt::LeftButton);
        QTest::qWait(300);
        QVERIFY(dialog->running());
        QTest::mouseClick(dialog->cancel_button(), Qt::LeftButton);
        QVERIFY(QTest::qWaitFor([&] { return !dialog->running(); }, 60000));
        QVERIFY(!dialog->apply_button()->isEnabled());
        QVERIFY2(dialog->progress_label()->text().startsWith("Cancelled"),
                 qPrintable(dialog->progress_label()->text()));
        QVERIFY(dialog->start_button()->isEnabled());  // ready for another go
    }

    // The replay controller's recording is chosen in the Controller dock, checked at once as
    // --batch would check it, and played back: the run's u is the recording's, row for row.
    void the_controller_dock_replays_a_recording() {
        MainWindow w(false);
        w.show();
        hil::ui::ControllerPanel& panel = *w.controller();
        QVERIFY(!panel.recording()->isVisible());
        free_running(w, 2.0);  // within the recording's 3 s
        panel.kind()->setCurrentIndex(panel.kind()->findText("Replay a recording"));
        QVERIFY(panel.recording()->isVisible());
        QLineEdit* file = panel.recording();
        file->setFocus();
        QTest::keyClicks(file, recording_);
        QTest::keyClick(file, Qt::Key_Return);
        QTRY_VERIFY2(w.statusBar()->currentMessage().contains("3000 rows at 0.001 s (3 s)"),
                     qPrintable(w.statusBar()->currentMessage() + " | " + w.banner()->text()));
        QVERIFY(!w.banner()->isVisible());
        QVERIFY(run_to_end(w));
        const QString csv = w.run().csv_path();
        const int u_run = csv_column(csv, "u_A"), u_rec = csv_column(recording_, "u_A");
        const QStringList run_rows = csv_rows(csv), rec_rows = csv_rows(recording_);
        QCOMPARE(run_rows.size(), 2000);
        for (int i = 0; i < run_rows.size(); ++i)
            QCOMPARE(run_rows[i].split(',')[u_run], rec_rows[i].split(',')[u_rec]);

        // Longer than the recording, or a file that is not one: refused in words at once.
        type_into(w.run_panel()->duration(), "5");
        file->setModified(true);
        emit file->editingFinished();
        QTRY_VERIFY(w.banner()->isVisible());
        QVERIFY2(w.banner()->text().contains("covers 3 s") &&
                     w.banner()->text().contains("simulation.duration_s = 5 s"),
                 qPrintable(w.banner()->text()));
        const QString bad = dir_.filePath("no_u.csv");
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("t_s,theta_deg\n0,0\n0.001,0\n");
        f.close();
        file->clear();
        QTest::keyClicks(file, bad);
        QTest::keyClick(file, Qt::Key_Return);
        QTRY_VERIFY2(w.banner()->text().contains("u_A"), qPrintable(w.banner()->text()));
    }

    void a_bad_recording_is_refused_in_words() {
        MainWindow w(false);
        w.show();
        IdentifyDialog* dialog = open_dialog(w);
        QVERIFY(dialog);
        dialog->recording()->setText(
            write_file(dir_.filePath("no_theta.csv"), "t_s,u_A\n0,0\n0.001,0\n"));
        // Enter in the Recording field fits, as typing a path and pressing Enter asks (it
        // opened Browse…'s file dialog: seen driving the window). A file dialog that opens
        // anyway is closed and counted, so the test fails rather than waits on it.
        int file_dialogs = 0;
        QTimer closer;
        connect(&closer, &QTimer::timeout, [&] {
            if (QWidget* modal = QApplication::activeModalWidget()) {
                ++file_dialogs;
                modal->close();
            }
        });
        closer.start(50);
        dialog->recording()->setFocus();
        QTest::keyClick(dialog->recording(), Qt::Key_Return);
        closer.stop();
        QCOMPARE(file_dialogs, 0);
        QVERIFY(QTest::qWaitFor([&] { return !dialog->running(); }, 30000));
        const QString said = dialog->progress_label()->text();
        QVERIFY2(said.startsWith("Refused: ") && said.contains("no column theta_deg"),
                 qPrintable(said));
        QVERIFY(!dialog->apply_button()->isEnabled());
        dialog->params()->setText("beta_e,zeta");
        dialog->recording()->setText(recording_);
        QTest::mouseClick(dialog->start_button(), Qt::LeftButton);
        QVERIFY(QTest::qWaitFor([&] { return !dialog->running(); }, 30000));
        QVERIFY2(dialog->progress_label()->text().contains("zeta: not a plant parameter"),
                 qPrintable(dialog->progress_label()->text()));
    }
};

QTEST_MAIN(TestUiIdentify)
#include "tst_ui_identify.moc"
