// The real binary: `--screenshot` renders the window after a run and exits 0; without a display
// the window says so instead of crashing; the CLI commands still run without one.
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>
#include <cstdlib>
#include <tuple>

#include "cli_runner.h"

class TestUiScreenshot : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

    static int run(const QStringList& args, const QProcessEnvironment& env,
                   QString* err = nullptr) {
        const CliResult r = run_hilbench(args, env);
        if (err) *err = r.err;
        return r.exit_code;
    }

    // Pixels of `with` in the colour an overlay curve is drawn in (LivePlot::set_overlay: a
    // series' pen colour, darker, at alpha 170 over the plot's white background, for any of the
    // plot panel's series colours, ui/plot_panel.cpp) where `without` (the same window without the
    // overlay) has another colour.
    static int overlay_pixels(const QImage& with, const QImage& without) {
        const QColor series[] = {{31, 102, 196}, {200, 40, 40},  {30, 30, 30},
                                 {30, 140, 70},  {130, 60, 170}, {225, 120, 20}};
        QList<QColor> faded;
        // An overlay line: the series' colour darker(160) at alpha 170 (ui/live_plot_compare.cpp)
        const auto blend = [](int c) { return (c * 170 + 255 * 85 + 127) / 255; };
        for (const QColor& c : series) {
            const QColor d = c.darker(160);
            faded.append(QColor(blend(d.red()), blend(d.green()), blend(d.blue())));
        }
        int n = 0;
        for (int y = 0; y < with.height(); ++y) {
            for (int x = 0; x < with.width(); ++x) {
                if (with.pixel(x, y) == without.pixel(x, y)) continue;
                const QColor p(with.pixel(x, y));
                for (const QColor& f : faded) {
                    if (std::abs(p.red() - f.red()) <= 1 && std::abs(p.green() - f.green()) <= 1 &&
                        std::abs(p.blue() - f.blue()) <= 1) {
                        ++n;
                        break;
                    }
                }
            }
        }
        return n;
    }

  private slots:
    void screenshot_renders_the_window_after_the_run() {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("QT_QPA_PLATFORM", "offscreen");
        env.insert("XDG_CONFIG_HOME", dir_.filePath("config"));
        const QString png = dir_.filePath("shot.png");
        QString err;
        QCOMPARE(
            run({"--screenshot", png, "--config", ":/presets/paper_pid.json", "--run-for", "0.5"},
                env, &err),
            0);
        const QImage image(png);
        QVERIFY2(!image.isNull(), qPrintable(err));
        QCOMPARE(image.size(), QSize(1600, 1000));
        // Not a blank window: many colours (plots, text).
        QSet<QRgb> colours;
        for (int y = 0; y < image.height(); y += 7)
            for (int x = 0; x < image.width(); x += 7) colours.insert(image.pixel(x, y));
        QVERIFY(colours.size() > 50);
    }

    void a_run_that_did_not_start_is_no_success() {
        // The window cannot run the split HIL (udp): it says why, the PNG shows that, and the
        // exit status is not 0.
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("QT_QPA_PLATFORM", "offscreen");
        env.insert("XDG_CONFIG_HOME", dir_.filePath("config"));
        const QString png = dir_.filePath("not_started.png");
        QString err;
        QCOMPARE(run({"--screenshot", png, "--config", ":/presets/paper_backstepping_2_udp.json"},
                     env, &err),
                 1);
        QVERIFY2(err.contains("the run did not start"), qPrintable(err));
        QVERIFY(!QImage(png).isNull());
    }

    void an_overlay_csv_is_drawn_under_the_run_or_refused_by_name() {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("QT_QPA_PLATFORM", "offscreen");
        env.insert("XDG_CONFIG_HOME", dir_.filePath("config"));
        const QString csv = dir_.filePath("table5.csv");
        QCOMPARE(run({"--batch", ":/presets/paper_backstepping_1.json", "--csv", csv, "--set",
                      "simulation.duration_s=0.5", "--set", "simulation.t_ss_s=0.2"},
                     env),
                 0);
        const QString png = dir_.filePath("overlay.png");
        QString err;
        QCOMPARE(run({"--screenshot", png, "--config", ":/presets/paper_backstepping_2.json",
                      "--overlay", csv, "--run-for", "0.5"},
                     env, &err),
                 0);
        QVERIFY2(!QImage(png).isNull(), qPrintable(err));
        // --view: the same with the plots on [0.3, 0.5] s; a bad range is refused in words.
        QCOMPARE(run({"--screenshot", png, "--config", ":/presets/paper_backstepping_2.json",
                      "--overlay", csv, "--run-for", "0.5", "--view", "0.3:0.5"},
                     env, &err),
                 0);
        // The overlay is drawn: pixels in its faded colours where the same window without it
        // has others (Table 5's run differs from Table 6's, most in the pressures and u).
        const QString plain_png = dir_.filePath("no_overlay.png");
        QCOMPARE(run({"--screenshot", plain_png, "--config", ":/presets/paper_backstepping_2.json",
                      "--run-for", "0.5", "--view", "0.3:0.5"},
                     env, &err),
                 0);
        const QImage with(png), without(plain_png);
        QCOMPARE(with.size(), without.size());
        const int overlaid = overlay_pixels(with, without), none = overlay_pixels(without, with);
        qInfo("pixels in an overlay colour only with the overlay: %d (only without it: %d)",
              overlaid, none);
        // (405 on 2026-12-25, a legend entry per overlaid run: 500+ when each overlaid series
        // had its own.)
        QVERIFY2(overlaid > 300 && overlaid > 2 * none,
                 qPrintable(QString("%1 with the overlay, %2 without").arg(overlaid).arg(none)));
        QCOMPARE(run({"--screenshot", png, "--view", "0.5:0.3"}, env, &err), 2);
        QVERIFY2(err.contains("--view 0.5:0.3") && err.contains("T0 < T1"), qPrintable(err));
        // A file that is not a run's CSV, and one that is not there: exit 2 naming the file.
        const QString bad = dir_.filePath("not_a_run.csv");
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("a,b\n1,2\n");
        f.close();
        QCOMPARE(run({"--screenshot", png, "--overlay", bad}, env, &err), 2);
        QVERIFY2(err.contains("--overlay") && err.contains("not_a_run.csv"), qPrintable(err));
        QCOMPARE(run({"--screenshot", png, "--overlay", dir_.filePath("gone.csv")}, env, &err), 2);
        QVERIFY2(err.contains("gone.csv"), qPrintable(err));
    }

    void bad_screenshot_arguments_are_refused() {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("QT_QPA_PLATFORM", "offscreen");
        QString err;
        QCOMPARE(run({"--screenshot", dir_.filePath("x.png"), "--run-for", "soon"}, env, &err), 2);
        QVERIFY(err.contains("--run-for"));
        QCOMPARE(
            run({"--screenshot", dir_.filePath("x.png"), "--config", dir_.filePath("missing.json")},
                env, &err),
            2);
        QVERIFY(err.contains("missing.json"));
    }

    void without_a_display_the_window_says_so_and_the_cli_still_runs() {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove("QT_QPA_PLATFORM");
        env.remove("DISPLAY");
        env.remove("WAYLAND_DISPLAY");
        QString err;
        QCOMPARE(run({}, env, &err), 2);
        QVERIFY2(err.contains("no display"), qPrintable(err));
        QCOMPARE(
            run({"--batch", "--set", "simulation.duration_s=0.1", "--set", "simulation.t_ss_s=0"},
                env),
            0);
    }
};

QTEST_GUILESS_MAIN(TestUiScreenshot)
#include "tst_ui_screenshot.moc"
