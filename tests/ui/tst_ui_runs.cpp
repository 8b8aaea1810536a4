// Never lose a run: a refused start keeps the previous run; quitting during a run asks; the run
// history asks before it drops an unexported run; export works mid-run; the Status counts the
// current run; recordings go to a chosen folder and stop cleanly before the disk fills; SIGTERM
// keeps the CSV and says where.
#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QMessageBox>
#include <QProcess>
#include <QSettings>
#include <QSpinBox>
#include <QTimer>

#include "retry.h"
#include "ui/live_plot.h"
#include "ui/plot_panel.h"
#include "ui/run_history.h"
#include "ui/runs_panel.h"
#include "ui/status_panel.h"
#include "ui_test_support.h"

using hil::ui::MainWindow;
using hil::ui::PlotPanel;
using hil::ui::StatusPanel;
using State = hil::ui::RunBridge::State;
using namespace ui_test;

class TestUiRuns : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

    static int points(MainWindow& w) {
        return w.plots()->plot(PlotPanel::kTheta)->series_graph(0)->dataCount();
    }
    static QAction* menu_action(MainWindow& w, const QString& text) {
        for (QAction* a : w.findChildren<QAction*>()) {
            if (a->text() == text) return a;
        }
        return nullptr;
    }
    static bool rows_continuous(const QStringList& rows, double period_s) {
        for (int k = 0; k < rows.size(); ++k) {
            if (std::abs(rows[k].split(',')[0].toDouble() - k * period_s) > 1e-9) return false;
        }
        return true;
    }

  private slots:
    void initTestCase() { isolate_settings(dir_); }

    void recordings_go_to_the_data_folder_not_a_temp_dir() {
        MainWindow w(false);
        QCOMPARE(w.run().folder(),
                 QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
                     .filePath("runs"));
        QVERIFY(w.run().folder().startsWith(dir_.filePath("data")));
        const QString chosen = dir_.filePath("chosen");
        w.set_recordings_folder(chosen);
        free_running(w, 0.2);
        QVERIFY(run_to_end(w));
        QVERIFY2(w.run().csv_path().startsWith(chosen + "/"), qPrintable(w.run().csv_path()));
        QCOMPARE(csv_rows(w.run().csv_path()).size(), 200);
        MainWindow again(false);  // the choice is remembered
        QCOMPARE(again.run().folder(), chosen);
        again.set_recordings_folder(hil::ui::RunBridge::default_folder());
    }

    void refused_start_keeps_the_previous_run() {
        MainWindow w(false);
        w.show();
        free_running(w, 0.5);
        QVERIFY(run_to_end(w));
        const QString csv = w.run().csv_path();
        const int shown = points(w);
        QCOMPARE(shown, 500);
        const QString status_csv = w.status()->field(StatusPanel::kCsv)->text();
        QVERIFY2(status_csv.contains("500 rows"), qPrintable(status_csv));

        w.run_panel()->daq_backend()->setCurrentText("udp");  // the window refuses the split HIL
        QTest::mouseClick(w.run_panel()->start_button(), Qt::LeftButton);
        QVERIFY2(w.banner()->text().contains("Cannot start"), qPrintable(w.banner()->text()));
        QVERIFY2(w.banner()->text().contains("previous run is kept"),
                 qPrintable(w.banner()->text()));
        QCOMPARE(w.run().state(), State::Ended);
        QCOMPARE(w.run().csv_path(), csv);
        QCOMPARE(points(w), shown);  // the plots as they were
        QVERIFY(w.run_panel()->reset_button()->isEnabled());
        QCOMPARE(w.status()->field(StatusPanel::kCsv)->text(), status_csv);
        QString error;
        const QString exported = dir_.filePath("kept.csv");
        QVERIFY2(w.export_csv(exported, &error), qPrintable(error));
        QCOMPARE(csv_rows(exported).size(), 500);
        QCOMPARE(w.history().size(), 1);
    }

    void quitting_during_a_run_asks() {
        MainWindow w(false);
        w.show();
        w.run_panel()->set_mode({true, true});
        QTest::mouseClick(w.run_panel()->start_button(), Qt::LeftButton);
        QVERIFY(QTest::qWaitFor([&] { return w.run().last_time_s() > 0.2; }, 5000));
        QString question;
        answer_next_dialog("Cancel", &question);
        menu_action(w, "&Quit")->trigger();  // Ctrl+Q
        QVERIFY2(question.contains("A run is going"), qPrintable(question));
        QVERIFY(w.isVisible());
        QCOMPARE(w.run().state(), State::Running);  // nothing happened

        answer_next_dialog("Stop and keep");
        w.close();
        QVERIFY(!w.isVisible());
        QCOMPARE(w.run().state(), State::Idle);
        const hil::ui::RunRecord& kept = w.history().runs().back();
        QVERIFY(QFile::exists(kept.csv_path));
        const QStringList rows = csv_rows(kept.csv_path);
        QCOMPARE(static_cast<std::uint64_t>(rows.size()), kept.summary->csv_rows);
        QVERIFY(rows.size() > 200);
        QVERIFY(rows_continuous(rows, 1e-3));
    }

    void export_works_mid_run_and_nothing_to_export_comes_first() {
        MainWindow w(false);
        w.show();
        // No run yet: said at once, no file dialog.
        menu_action(w, "Export run &CSV…")->trigger();
        QVERIFY(!QApplication::activeModalWidget());
        QVERIFY2(w.banner()->text().contains("Nothing to export"), qPrintable(w.banner()->text()));

        w.run_panel()->set_mode({true, true});
        QTest::mouseClick(w.run_panel()->start_button(), Qt::LeftButton);
        QVERIFY(QTest::qWaitFor([&] { return w.run().csv_rows_so_far() > 300; }, 5000));
        const QString early = dir_.filePath("mid_run.csv");
        QString error;
        QVERIFY2(w.export_csv(early, &error), qPrintable(error));
        const QStringList rows = csv_rows(early);
        QVERIFY(rows.size() > 0);
        QVERIFY(rows_continuous(rows, 1e-3));
        for (const QString& row : rows) QCOMPARE(row.split(',').size(), rows[0].split(',').size());
        // Status counts this run while it runs.
        QVERIFY(QTest::qWaitFor(
            [&] { return w.status()->field(StatusPanel::kCsv)->text().contains("rows so far"); },
            3000));
        QVERIFY(w.status()->field(StatusPanel::kCsv)->text().contains("free"));
        w.stop_run();
        QCOMPARE(w.history().runs().back().exported, false);  // a partial copy is not an export
    }

    void status_counts_the_current_run() {
        MainWindow w(false);
        w.show();
        free_running(w, 3.0);
        QVERIFY(run_to_end(w));
        QVERIFY(w.status()->field(StatusPanel::kCsv)->text().startsWith("3000 rows"));
        w.run_panel()->set_mode({true, true});
        QTest::mouseClick(w.run_panel()->start_button(), Qt::LeftButton);
        QVERIFY(QTest::qWaitFor([&] { return w.run().csv_rows_so_far() > 100; }, 5000));
        QVERIFY(QTest::qWaitFor(
            [&] {
                const QString text = w.status()->field(StatusPanel::kCsv)->text();
                const qulonglong n = text.section(' ', 0, 0).toULongLong();
                return text.contains("rows so far") && n > 0 && n < 3000;
            },
            3000));
        w.stop_run();
    }

    void the_history_asks_before_dropping_an_unexported_run() {
        MainWindow w(false);
        w.show();
        w.runs_panel()->keep()->setValue(2);
        QCOMPARE(w.history().capacity(), 2);
        free_running(w, 0.1);
        QVERIFY(run_to_end(w));
        const QString first = w.run().csv_path();
        QVERIFY(run_to_end(w));
        QCOMPARE(w.history().size(), 2);
        // A third start would drop the first, never exported: asked; Cancel keeps everything.
        QString question;
        answer_next_dialog("Cancel", &question);
        QTest::mouseClick(w.run_panel()->start_button(), Qt::LeftButton);
        QVERIFY2(question.contains("never exported"), qPrintable(question));
        QCOMPARE(w.run().state(), State::Ended);
        QCOMPARE(w.history().size(), 2);
        QVERIFY(QFile::exists(first));
        // "Drop it": the third runs, the first and its file are gone.
        answer_next_dialog("Drop it");
        QVERIFY(run_to_end(w));
        QCOMPARE(w.history().size(), 2);
        QVERIFY(!QFile::exists(first));
        QCOMPARE(w.runs_panel()->table()->rowCount(), 2);
        // An exported run goes without a question.
        QString error;
        QVERIFY(w.export_run(0, dir_.filePath("second.csv"), &error));
        QCOMPARE(w.runs_panel()->table()->item(0, 4)->text(), QString("yes"));
        QVERIFY(run_to_end(w));  // no dialog: would hang here otherwise
        QCOMPARE(w.history().size(), 2);
        // Reset while running stops and keeps the run.
        w.run_panel()->set_mode({true, true});
        answer_next_dialog("Drop it");
        QTest::mouseClick(w.run_panel()->start_button(), Qt::LeftButton);
        QVERIFY(QTest::qWaitFor([&] { return w.run().last_time_s() > 0.1; }, 5000));
        const QString running = w.run().csv_path();
        QTest::mouseClick(w.run_panel()->reset_button(), Qt::LeftButton);
        QCOMPARE(w.run().state(), State::Idle);
        QCOMPARE(w.history().runs().back().csv_path, running);
        QVERIFY(csv_rows(running).size() > 100);
        w.runs_panel()->keep()->setValue(hil::ui::RunHistory::kDefaultCapacity);
    }

    // A full history asks once: "don't ask again" then drops the oldest unexported run quietly,
    // except the current overlay, which is named in the question; the Run menu undoes it.
    void a_full_history_asks_once_and_names_the_overlay() {
        QSettings().remove(hil::ui::kAskBeforeDroppingKey);
        MainWindow w(false);
        w.show();
        w.runs_panel()->keep()->setValue(1);
        free_running(w, 0.1);
        QVERIFY(run_to_end(w));
        QString error;
        QVERIFY2(w.overlay_run(0, &error), qPrintable(error));
        // The victim is the overlay: said, and dropping it removes the overlay.
        QString question;
        auto* timer = new QTimer(&w);
        connect(timer, &QTimer::timeout, [timer, &question] {
            auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
            if (!box) return;
            question = box->text();
            QVERIFY(box->checkBox());
            box->checkBox()->setChecked(true);  // don't ask again
            for (QAbstractButton* b : box->buttons())
                if (b->text() == "Drop it") b->click();
            timer->stop();
        });
        timer->start(20);
        QVERIFY(run_to_end(w));
        QVERIFY2(question.contains("It is overlaid"), qPrintable(question));
        QCOMPARE(w.overlay_count(), 0);
        QVERIFY(w.plots()->overlay_labels().isEmpty());
        QCOMPARE(QSettings().value(hil::ui::kAskBeforeDroppingKey).toBool(), false);
        // Asked no more: the next start drops the unexported run without a dialog.
        const QString before = w.run().csv_path();
        QVERIFY(run_to_end(w));  // would hang on a dialog otherwise
        QVERIFY(!QFile::exists(before));
        QAction* ask = w.findChild<QAction*>("action_ask_before_dropping");
        QVERIFY(ask);
        ask->setChecked(true);
        QCOMPARE(QSettings().value(hil::ui::kAskBeforeDroppingKey).toBool(), true);
        w.runs_panel()->keep()->setValue(hil::ui::RunHistory::kDefaultCapacity);
    }

    // The Runs list across restarts: the runs whose CSVs are still on disk come back, with
    // their error figures computed from the rows (not "—").
    void the_runs_list_comes_back_after_a_restart() {
        QString first, second;
        double rms = 0.0;
        {
            MainWindow w(false);
            w.show();
            free_running(w, 0.3);
            QVERIFY(run_to_end(w));
            first = w.run().csv_path();
            rms = w.run().summary()->metrics().rms_error_deg;
            QVERIFY(run_to_end(w));
            second = w.run().csv_path();
            w.save_session_runs();  // what closing the interactive window does
        }
        QFile::remove(second);  // gone from disk: not offered
        MainWindow again(false);
        QCOMPARE(again.restore_session_runs(), 1);
        QCOMPARE(again.history().size(), 1);
        const hil::ui::RunRecord& back = again.history().runs()[0];
        QCOMPARE(back.csv_path, first);
        QVERIFY2(back.label.startsWith("Run 1 (last session) · "), qPrintable(back.label));
        QVERIFY(back.disk_metrics);
        QVERIFY(std::abs(back.disk_metrics->rms_error_deg - rms) < 1e-9);
        const QString cell = again.runs_panel()->table()->item(0, 3)->text();
        QVERIFY2(cell.startsWith(QString::number(rms, 'g', 3)), qPrintable(cell));
        QCOMPARE(again.restore_session_runs(), 0);  // listed once
        QSettings().remove("runs/last_session");
    }

    // Reset while a run goes on asks first (the interactive window); Cancel keeps it running.
    void reset_during_a_run_asks_first() {
        MainWindow w(false);
        w.set_asks_before_discarding(true);
        w.show();
        w.run_panel()->set_mode({true, true});
        QTest::mouseClick(w.run_panel()->start_button(), Qt::LeftButton);
        QVERIFY(QTest::qWaitFor([&] { return w.run().last_time_s() > 0.1; }, 5000));
        QString asked;
        answer_next_dialog("Cancel", &asked);
        QTest::mouseClick(w.run_panel()->reset_button(), Qt::LeftButton);
        QVERIFY2(asked.contains("Stop it and clear the plots?"), qPrintable(asked));
        QVERIFY(w.run().active());
        answer_next_dialog("Stop and reset");
        QTest::mouseClick(w.run_panel()->reset_button(), Qt::LeftButton);
        QCOMPARE(w.run().state(), State::Idle);
        QVERIFY(!w.history().runs().isEmpty());
    }

    void recording_stops_cleanly_before_the_disk_fills() {
        MainWindow w(false);
        w.show();
        w.run_panel()->set_mode({true, true});
        QTest::mouseClick(w.run_panel()->start_button(), Qt::LeftButton);
        QVERIFY(QTest::qWaitFor([&] { return w.run().last_time_s() > 0.2; }, 5000));
        // As if the disk had just filled up to the limit.
        w.run().set_min_free_bytes(w.run().free_bytes() + (1LL << 30));
        QVERIFY(wait_for_state(w, State::Ended, 5000));
        QVERIFY2(w.banner()->text().contains("recording was stopped"),
                 qPrintable(w.banner()->text()));
        const hil::app::RunSummary* s = w.run().summary();
        QVERIFY(s->engine.recorder.continuous);
        QCOMPARE(static_cast<std::uint64_t>(csv_rows(w.run().csv_path()).size()), s->csv_rows);
        // And a start is refused while the disk is that full, saying why.
        QTest::mouseClick(w.run_panel()->start_button(), Qt::LeftButton);
        QVERIFY2(w.banner()->text().contains("MB free"), qPrintable(w.banner()->text()));
        QCOMPARE(w.run().state(), State::Ended);
        w.run().set_min_free_bytes(0);
    }

    void run_menu_follows_the_buttons() {
        MainWindow w(false);
        w.show();
        auto* rp = w.run_panel();
        const auto same = [&] {
            return w.run_action("start")->isEnabled() == rp->start_button()->isEnabled() &&
                   w.run_action("pause")->isEnabled() == rp->pause_button()->isEnabled() &&
                   w.run_action("resume")->isEnabled() == rp->resume_button()->isEnabled() &&
                   w.run_action("stop")->isEnabled() == rp->stop_button()->isEnabled() &&
                   w.run_action("reset")->isEnabled() == rp->reset_button()->isEnabled();
        };
        QVERIFY(same());
        QVERIFY(!w.run_action("pause")->isEnabled());
        rp->set_mode({true, true});
        w.run_action("start")->trigger();
        QCOMPARE(w.run().state(), State::Running);
        QVERIFY(same());
        w.run_action("pause")->trigger();
        QCOMPARE(w.run().state(), State::Paused);
        QVERIFY(same() && w.run_action("resume")->isEnabled());
        w.run_action("resume")->trigger();
        QVERIFY(same());
        w.run_action("stop")->trigger();
        QCOMPARE(w.run().state(), State::Ended);
        QVERIFY(same());
        w.run_action("reset")->trigger();
        QVERIFY(same() && !w.run_action("reset")->isEnabled());
    }

    void paused_time_counts_in_no_timing_figure() {
        // What the code controls is judged on every run: nothing is counted while paused. The
        // ×real time figure is the machine's too: a run in which the loop missed periods (held
        // by the scheduler) and fell under 0.8 is run again, and said so.
        for (int run = 1;; ++run) {
            MainWindow w(false);
            w.show();
            w.run_panel()->set_mode({true, true});
            QTest::mouseClick(w.run_panel()->start_button(), Qt::LeftButton);
            QVERIFY(QTest::qWaitFor([&] { return w.run().last_time_s() > 0.3; }, 5000));
            QTest::mouseClick(w.run_panel()->pause_button(), Qt::LeftButton);
            QTest::qWait(50);
            auto& engine = w.run().session()->engine();
            const std::uint64_t counted = engine.live_latency().snapshot().count;
            QTest::qWait(1000);
            QVERIFY(engine.live_latency().snapshot().count <= counted + 2);  // nothing while paused
            QTest::mouseClick(w.run_panel()->resume_button(), Qt::LeftButton);
            QTest::qWait(300);
            w.stop_run();
            const hil::app::RunSummary* s = w.run().summary();
            QVERIFY(s->engine.timing.latency.count <= s->engine.periods + 2);
            // ×real time over the unpaused wall time: about 1 for a paced run, not ~0.5 (paused
            // time counted: some 0.7 s of periods over 1.7 s).
            const double factor = s->realtime_factor;
            const std::uint64_t missed = s->engine.timing.missed_periods;
            const bool spoiled = factor <= 0.8 && missed > 0;
            if (retry_spoiled(run,
                              spoiled ? QString("run %1: x%2 real time, %3 periods missed (latency "
                                                "max %4 us)")
                                            .arg(run)
                                            .arg(factor)
                                            .arg(missed)
                                            .arg(s->engine.timing.latency.max_ns / 1e3)
                                      : QString()))
                continue;
            QVERIFY2(
                factor > 0.8,
                qPrintable(QString("x%1 real time, %2 periods missed").arg(factor).arg(missed)));
            QVERIFY(factor < 1.2);  // and not more than real time either
            break;
        }
    }

    void sigterm_keeps_the_csv_and_says_where() {
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("QT_QPA_PLATFORM", "offscreen");
        env.insert("XDG_DATA_HOME", dir_.filePath("sigterm_data"));
        env.insert("XDG_CONFIG_HOME", dir_.filePath("sigterm_config"));
        p.setProcessEnvironment(env);
        p.start(HILBENCH_BINARY, {"--start"});
        QVERIFY(p.waitForStarted());
        const QString folder = dir_.filePath("sigterm_data/hilbench/workbench/runs");
        QVERIFY(QTest::qWaitFor(
            [&] {
                const QStringList files = QDir(folder).entryList({"*.csv"});
                return !files.isEmpty() && csv_rows(folder + "/" + files[0]).size() > 200;
            },
            15000));
        p.terminate();  // SIGTERM
        QVERIFY(p.waitForFinished(10000));
        const QString err = QString::fromUtf8(p.readAllStandardError());
        QCOMPARE(p.exitCode(), 0);
        const QString file = folder + "/" + QDir(folder).entryList({"*.csv"})[0];
        QVERIFY2(err.contains("kept at " + file), qPrintable(err));
        const QStringList rows = csv_rows(file);
        QVERIFY(rows.size() > 200);
        QVERIFY(rows_continuous(rows, 1e-3));
        QVERIFY2(err.contains(QString("(%1 rows)").arg(rows.size())), qPrintable(err));
    }
};

QTEST_MAIN(TestUiRuns)
#include "tst_ui_runs.moc"
