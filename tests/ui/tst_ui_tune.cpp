// Run ▸ Tune…: the dialog tunes the window's config off the GUI thread (the window keeps
// handling events meanwhile), Cancel stops it, Apply puts the gains into the controller panel,
// and a run of the applied gains gives the metric the dialog reported.
#include <QComboBox>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>

#include "ui/controller_panel.h"
#include "ui/exact_spin_box.h"
#include "ui/tune_dialog.h"
#include "ui_test_support.h"

using hil::ControllerKind;
using hil::ui::MainWindow;
using hil::ui::TuneDialog;
using namespace ui_test;

class TestUiTune : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

  private slots:
    void initTestCase() { isolate_settings(dir_); }

    void tune_in_the_background_then_apply_the_gains() {
        MainWindow w(false);
        w.show();
        QString error;
        QVERIFY2(w.open_config(":/presets/paper_backstepping_1.json", &error), qPrintable(error));
        QAction* action = w.findChild<QAction*>("action_tune");
        QVERIFY(action);
        action->trigger();
        auto* dialog = w.findChild<TuneDialog*>();
        QVERIFY(dialog);
        dialog->objective()->setCurrentText("ss_max");
        dialog->max_evals()->setValue(25);
        QTest::mouseClick(dialog->start_button(), Qt::LeftButton);
        QVERIFY(dialog->running());
        QVERIFY(dialog->cancel_button()->isEnabled());
        // The GUI thread is free: a timer fires while the tuner works.
        int ticks = 0;
        QTimer timer;
        connect(&timer, &QTimer::timeout, [&] { ++ticks; });
        timer.start(20);
        QVERIFY(QTest::qWaitFor([&] { return dialog->result().has_value(); }, 60000));
        QVERIFY2(ticks > 3, qPrintable(QString::number(ticks)));
        const hil::app::TuneResult r = *dialog->result();  // Apply closes (deletes) the dialog
        QVERIFY(r.final.feasible);
        QVERIFY2(r.final.score < r.start.score,
                 qPrintable(QString("%1 -> %2").arg(r.start.score).arg(r.final.score)));
        QVERIFY(dialog->apply_button()->isEnabled());
        QVERIFY(dialog->progress_label()->text().contains("ss_max_error_deg"));
        // The valve's side of the gains, for the start and the best.
        const QString said = dialog->progress_label()->text();
        QVERIFY2(said.contains("valve: start clipped") && said.contains("peak |u|"),
                 qPrintable(said));
        QVERIFY(r.final.metrics.peak_abs_u_a > 0.0);

        const std::vector<double> gains = r.final_gains;
        QTest::mouseClick(dialog->apply_button(), Qt::LeftButton);
        const char* keys[] = {"k_1", "k_2", "k_3", "k_4", "k_5"};
        for (int j = 0; j < 5; ++j)
            QCOMPARE(w.controller()->gain(ControllerKind::Backstepping, keys[j])->si(), gains[j]);
        QStringList errors;
        const auto config = w.checked_config(&errors);
        QVERIFY(config);
        QCOMPARE(hil::app::run_batch(*config, {}).metrics().ss_max_error_deg,
                 r.final.metrics.ss_max_error_deg);
    }

    void cancel_stops_at_the_next_iteration() {
        MainWindow w(false);
        w.show();
        TuneDialog* dialog = w.tune_dialog();
        QVERIFY(dialog);
        dialog->max_evals()->setValue(100000);
        QTest::mouseClick(dialog->start_button(), Qt::LeftButton);
        QTest::qWait(300);
        QTest::mouseClick(dialog->cancel_button(), Qt::LeftButton);
        QVERIFY(QTest::qWaitFor([&] { return dialog->result().has_value(); }, 30000));
        QCOMPARE(dialog->result()->stopped, QString("cancelled"));
        QVERIFY(dialog->result()->evals < 100000);
        // The bar shows the evaluations done, not 100 % (it did before).
        auto* bar = dialog->findChild<QProgressBar*>();
        QVERIFY(bar);
        QCOMPARE(bar->value(), dialog->result()->evals);
        QVERIFY(bar->value() < bar->maximum());
        QVERIFY(dialog->start_button()->isEnabled());
    }

    void closing_a_running_dialog_waits_for_its_thread() {
        MainWindow w(false);
        w.show();
        TuneDialog* dialog = w.tune_dialog();
        dialog->max_evals()->setValue(100000);
        QTest::mouseClick(dialog->start_button(), Qt::LeftButton);
        QTest::qWait(100);
        delete dialog;  // cancels and joins; nothing posted afterwards reaches it
        QTest::qWait(100);
        QVERIFY(!w.findChild<TuneDialog*>());
    }
};

QTEST_MAIN(TestUiTune)
#include "tst_ui_tune.moc"
