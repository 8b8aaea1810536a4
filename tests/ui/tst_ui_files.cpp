// Files: the run's CSV (every row, via the recorder), plot exports, and configs saved from the
// window that re-open the same and run by `hilbench --batch` to the same summary.
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QImage>
#include <QInputDialog>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QSettings>
#include <QTimer>

#include "cli_runner.h"
#include "test_files.h"
#include "ui/controller_panel.h"
#include "ui/exact_spin_box.h"
#include "ui/plot_panel.h"
#include "ui/wave_editor.h"
#include "ui_test_support.h"

using hil::ui::ControllerPanel;
using hil::ui::MainWindow;
using hil::ui::ParameterTableModel;
using hil::ui::WaveEditor;
using namespace ui_test;

namespace {

QJsonObject json_line(const QString& text) { return last_json_line(text); }

QByteArray read_all(const QString& path) { return file_bytes(path); }

}  // namespace

class TestUiFiles : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

  private slots:
    void initTestCase() { isolate_settings(dir_); }

    void csv_export_writes_every_row_of_the_run() {
        MainWindow w(false);
        w.show();
        QString error;
        QVERIFY(!w.export_csv(dir_.filePath("none.csv"), &error));  // nothing run yet
        QVERIFY(error.contains("start a run"));
        free_running(w, 2.0);
        QVERIFY(run_to_end(w));
        const QString exported = dir_.filePath("window.csv");
        QVERIFY2(w.export_csv(exported, &error), qPrintable(error));
        QCOMPARE(csv_rows(exported).size(), 2000);
        // Byte for byte what --batch writes for the same config.
        QStringList errors;
        const QString batch = dir_.filePath("batch.csv");
        QCOMPARE(hil::app::run_batch(*w.checked_config(&errors), batch.toStdString()).csv_rows,
                 std::uint64_t{2000});
        QCOMPARE(read_all(exported), read_all(batch));
    }

    void csv_export_works_mid_run_and_keeps_every_row_once_stopped() {
        MainWindow w(false);
        w.show();
        w.run_panel()->set_mode({true, true});
        QTest::mouseClick(w.run_panel()->start_button(), Qt::LeftButton);
        QVERIFY(QTest::qWaitFor([&] { return w.run().last_time_s() > 0.3; }, 5000));
        QString error;
        // Mid-run: the rows so far, whole and continuous; the run goes on.
        QVERIFY2(w.export_csv(dir_.filePath("early.csv"), &error), qPrintable(error));
        QVERIFY(!csv_rows(dir_.filePath("early.csv")).isEmpty());
        QCOMPARE(w.run().state(), hil::ui::RunBridge::State::Running);
        w.stop_run();
        const QString exported = dir_.filePath("stopped.csv");
        QVERIFY2(w.export_csv(exported, &error), qPrintable(error));
        const QStringList rows = csv_rows(exported);
        QCOMPARE(static_cast<std::uint64_t>(rows.size()), w.run().summary()->engine.periods);
        QVERIFY(read_all(exported).startsWith("# real-time") ||
                read_all(exported).startsWith("# not real-time"));
        for (int k = 0; k < rows.size(); k += 97)
            QCOMPARE(rows[k].split(',')[0].toDouble(), k * 1e-3);
    }

    void config_saved_from_the_window_reopens_and_batch_gives_the_same_summary() {
        MainWindow w(false);
        w.show();
        type_into(w.controller()->gain(hil::ControllerKind::Backstepping, "k_1"), "150");
        type_into(w.reference()->field(WaveEditor::kAmplitude), "8");
        type_into(w.reference()->field(WaveEditor::kFrequency), "0.7");
        QVERIFY(type_into_cell(w.parameters()->view(), row_of(w, "m"), ParameterTableModel::kPlant,
                               "7"));
        w.parameters()->same_as_plant()->click();
        QVERIFY(type_into_cell(w.parameters()->view(), row_of(w, "F_N"),
                               ParameterTableModel::kModel, "14"));
        free_running(w, 1.5);
        const QString path = dir_.filePath("saved.json");
        QString error;
        QVERIFY2(w.save_config_to(path, &error), qPrintable(error));
        // Remembered as a recent file, and offered in File ▸ Open recent.
        QCOMPARE(QSettings().value("recent_configs").toStringList().value(0),
                 QFileInfo(path).absoluteFilePath());
        bool in_menu = false;
        for (QAction* a : w.findChildren<QAction*>()) in_menu |= a->text().startsWith("saved.json");
        QVERIFY(in_menu);

        QVERIFY(run_to_end(w));
        QStringList errors;
        const hil::RunConfig ran = *w.checked_config(&errors);
        const QJsonObject window =
            QJsonDocument::fromJson(hil::app::summary_json(ran, *w.run().summary()).c_str())
                .object();

        const CliResult cli = run_hilbench({"--batch", path});
        QCOMPARE(cli.exit_code, 0);
        const QJsonObject batch = json_line(cli.out);
        for (const char* key :
             {"status", "controller", "plant_model", "rms_error_deg", "max_error_deg",
              "ss_max_error_deg", "endstop_hits", "clipped_time_s", "periods", "sim_time_s"}) {
            QVERIFY2(window[key] == batch[key], key);
        }
        QCOMPARE(batch["periods"].toInt(), 1500);

        // Re-opened in a new window: the same settings, and the same run.
        MainWindow again(false);
        again.show();
        QVERIFY2(again.open_config(path, &error), qPrintable(error));
        QCOMPARE(hil::app::config_to_json(again.edited_config()),
                 hil::app::config_to_json(w.edited_config()));
        QVERIFY(!again.parameters()->same_as_plant()->isChecked());
        QCOMPARE(again.controller()->gain(hil::ControllerKind::Backstepping, "k_1")->value(),
                 150.0);
        again.run_panel()->set_mode({false, false});
        QVERIFY(run_to_end(again));
        QCOMPARE(again.run().summary()->metrics().rms_error_deg,
                 w.run().summary()->metrics().rms_error_deg);
        QCOMPARE(again.run().summary()->metrics().max_error_deg,
                 w.run().summary()->metrics().max_error_deg);
    }

    void a_csv_trajectory_drives_the_reference() {
        MainWindow w(false);
        w.show();
        const QString trajectory = dir_.filePath("trajectory.csv");
        QFile f(trajectory);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("t_s,theta_deg\n0,0\n0.25,5\n0.5,5\n");
        f.close();
        w.reference()->kind()->setCurrentIndex(static_cast<int>(hil::WaveKind::Table));
        QVERIFY(w.reference()->file()->isVisibleTo(&w));
        w.reference()->file()->setText(dir_.filePath("missing.csv"));
        free_running(w, 1.0);
        QVERIFY(!w.start_run());  // refused in words, naming the file
        QVERIFY2(w.banner()->text().contains("missing.csv"), qPrintable(w.banner()->text()));
        w.reference()->file()->setText(trajectory);
        QVERIFY(run_to_end(w));
        QString error;
        const QString csv = dir_.filePath("trajectory_run.csv");
        QVERIFY(w.export_csv(csv, &error));
        const QStringList rows = csv_rows(csv);
        const int ref = csv_column(csv, "theta_ref_deg");
        QCOMPARE(rows[0].split(',')[ref].toDouble(), 0.0);
        QCOMPARE(rows[800].split(',')[ref].toDouble(), 5.0);  // held after the last sample
    }

    void a_bad_config_is_refused_in_words() {
        MainWindow w(false);
        const QString path = dir_.filePath("bad.json");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"controller": {"type": "pid", "gains": {"k_P": -1}}})");
        f.close();
        QString error;
        QVERIFY(!w.open_config(path, &error));
        QVERIFY2(error.contains("controller.gains.k_P"), qPrintable(error));
        QCOMPARE(w.edited_config().controller, hil::ControllerKind::Backstepping);  // unchanged
    }

    void plots_export_as_png_and_pdf() {
        MainWindow w(false);
        w.show();
        free_running(w, 1.0);
        QVERIFY(run_to_end(w));
        QString error;
        const QString png = dir_.filePath("plots.png");
        QVERIFY2(w.export_plots(png, &error), qPrintable(error));
        const QImage image(png);
        QCOMPARE(image.size(), w.plots()->plot_area()->size());
        // At a size of the user's choosing: laid out again, not the screen's bitmap scaled.
        const QString big = dir_.filePath("plots_1920.png");
        QVERIFY2(w.export_plots(big, &error, QSize(1920, 1080)), qPrintable(error));
        const QImage large(big);
        QCOMPARE(large.size(), QSize(1920, 1080));
        // Ink in the top and the bottom quarter: every plot drew into its share of the size.
        auto inked = [&](int y0, int y1) {
            int dark = 0;
            for (int y = y0; y < y1; y += 3)
                for (int x = 0; x < large.width(); x += 3) dark += qGray(large.pixel(x, y)) < 128;
            return dark;
        };
        QVERIFY(inked(0, 270) > 100);
        QVERIFY(inked(810, 1080) > 100);
        const QString pdf = dir_.filePath("plots.pdf");
        QVERIFY2(w.export_plots(pdf, &error), qPrintable(error));
        const QByteArray bytes = read_all(pdf);
        QVERIFY(bytes.startsWith("%PDF"));
        QVERIFY(bytes.size() > 5000);
    }

    // What the plots show, exported: the zoomed range's rows, or those between the cursors,
    // each the recording's own line (as PlotJuggler users ask for).
    void the_visible_range_exports_to_csv() {
        MainWindow w(false);
        w.show();
        free_running(w, 1.0);
        QVERIFY(run_to_end(w));
        const QStringList all = csv_rows(w.run().csv_path());
        auto rows_between = [&](double t0, double t1) {
            QStringList out;
            for (const QString& row : all) {
                const double t = row.section(',', 0, 0).toDouble();
                if (t >= t0 - 1e-12 && t <= t1 + 1e-12) out << row;
            }
            return out;
        };
        QString error;
        w.plots()->show_time_range(0.2, 0.4);
        const QString zoomed = dir_.filePath("zoomed.csv");
        QVERIFY2(w.export_visible_csv(zoomed, &error), qPrintable(error));
        QCOMPARE(csv_rows(zoomed), rows_between(0.2, 0.4));
        QCOMPARE(csv_rows(zoomed).size(), 201);
        QVERIFY(
            read_all(zoomed).contains("# rows with t_s in [0.2, 0.4] s: the plots' visible range"));
        QCOMPARE(read_csv(zoomed).header, read_csv(w.run().csv_path()).header);
        w.plots()->set_measuring(true);
        w.plots()->set_measure(0.55, 0.5);
        const QString between = dir_.filePath("between.csv");
        QVERIFY2(w.export_visible_csv(between, &error), qPrintable(error));
        QCOMPARE(csv_rows(between), rows_between(0.5, 0.55));
        w.plots()->set_measuring(false);
        w.plots()->show_time_range(5, 6);  // past the run's end: nothing to export
        QVERIFY(!w.export_visible_csv(dir_.filePath("none.csv"), &error));
        QVERIFY2(error.contains("No rows between"), qPrintable(error));
        QVERIFY(!QFile::exists(dir_.filePath("none.csv")));
    }

    // A file dialog opens where the user last took a file of its kind (kept across windows),
    // never in the process's working folder; the first time, the home folder.
    void file_dialogs_open_where_the_user_last_was() {
        const QString configs = dir_.filePath("configs"), exports = dir_.filePath("exports");
        QVERIFY(QDir().mkpath(configs) && QDir().mkpath(exports));
        QString seen;
        // Answers the next file dialog: notes its folder, then picks `choose` (or cancels).
        auto answer = [&seen](const QString& choose) {
            QTimer::singleShot(300, [&seen, choose] {
                auto* d = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
                QVERIFY(d);
                seen = d->directory().absolutePath();
                if (choose.isEmpty()) return d->reject();
                // As a user does: the file's path typed into the name field, then Enter.
                auto* name = d->findChild<QLineEdit*>("fileNameEdit");
                QVERIFY(name);
                name->setText(choose);
                QTest::keyClick(name, Qt::Key_Return);
            });
        };
        auto trigger = [](MainWindow& w, const QString& text) {
            for (QAction* a : w.findChildren<QAction*>())
                if (a->text() == text) return a->trigger();
            QFAIL(qPrintable("no action " + text));
        };
        {
            MainWindow w(false);
            w.show();
            answer(configs + "/a.json");
            trigger(w, "Save config &as…");
            QCOMPARE(seen, QDir::homePath());
            QVERIFY(QFile::exists(configs + "/a.json"));
            answer(exports + "/plots.png");
            QTimer::singleShot(900, [] {  // then the size: as on the screen
                auto* size = qobject_cast<QInputDialog*>(QApplication::activeModalWidget());
                QVERIFY(size);
                size->accept();
            });
            trigger(w, "Export plots as &PNG…");
            QVERIFY(QFile::exists(exports + "/plots.png"));
            QCOMPARE(seen, QDir::homePath());
        }
        MainWindow again(false);  // a new window, as after a restart
        again.show();
        answer({});
        trigger(again, "&Open config…");
        QCOMPARE(seen, configs);
        answer({});
        trigger(again, "Export plots as P&DF…");
        QCOMPARE(seen, exports);
        QVERIFY(seen != QDir::currentPath());
    }
};

QTEST_MAIN(TestUiFiles)
#include "tst_ui_files.moc"
