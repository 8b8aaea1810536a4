// `hilbench plot` through the real binary on results of real sweeps: a heat map for a 2-D
// grid, lines per group, means with min..max over Monte Carlo samples, a histogram, PNG and
// PDF files of the asked size, and unknown columns refused naming the ones there.
#include <QFile>
#include <QImage>
#include <QJsonObject>
#include <QSet>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>

#include "cli_runner.h"
#include "test_files.h"

class TstAppPlot : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString grid_, mc_;  // a 3 × 2 grid; a 1-D grid × 3 Monte Carlo samples
    QString path(const QString& name) const { return dir_.filePath(name); }

    static int colours(const QImage& image) {
        QSet<QRgb> seen;
        for (int y = 0; y < image.height(); y += 3)
            for (int x = 0; x < image.width(); x += 3) seen.insert(image.pixel(x, y));
        return int(seen.size());
    }

  private slots:
    void initTestCase() {
        write_file(path("grid.json"), R"({"base": "paper_backstepping_1",
            "set": {"simulation.duration_s": 0.3, "simulation.t_ss_s": 0.1},
            "grid": {"controller.gains.k_3": [100, 200, 400], "plant.parameters.m": [1.2, 1.8]}})");
        write_file(path("mc.json"), R"({"base": "paper_backstepping_1",
            "set": {"simulation.duration_s": 0.3, "simulation.t_ss_s": 0.1},
            "grid": {"controller.gains.k_3": [100, 400]},
            "monte_carlo": {"samples": 3, "seed": 5, "vary": {"plant.parameters.m":
                {"uniform": {"min": 1.2, "max": 1.8}}}}})");
        grid_ = path("grid.csv");
        mc_ = path("mc.csv");
        QCOMPARE(run_hilbench({"sweep", path("grid.json"), "--out", grid_}).exit_code, 0);
        QCOMPARE(run_hilbench({"sweep", path("mc.json"), "--out", mc_}).exit_code, 0);
        QVERIFY(
            read_csv(grid_).comments.contains("# grid: controller.gains.k_3,plant.parameters.m"));
        QVERIFY(read_csv(mc_).comments.contains("# grid: controller.gains.k_3"));
    }

    void a_2d_grid_is_a_heat_map_of_the_metric() {
        const CliResult r = run_hilbench({"plot", grid_, "--x", "controller.gains.k_3", "--y",
                                          "rms_error_deg", "-o", path("heat.png")});
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        const QJsonObject s = last_json_line(r.out);
        QCOMPARE(s["kind"].toString(), QString("heat_map"));
        QCOMPARE(s["rows"].toInt(), 6);
        const QList<double> rms = read_csv(grid_).column("rms_error_deg");
        QCOMPARE(s["min"].toDouble(), *std::min_element(rms.begin(), rms.end()));
        QCOMPARE(s["max"].toDouble(), *std::max_element(rms.begin(), rms.end()));
        const QImage image(path("heat.png"));
        QCOMPARE(image.size(), QSize(900, 600));
        QVERIFY2(colours(image) > 50, qPrintable(QString::number(colours(image))));

        QCOMPARE(run_hilbench({"plot", grid_, "--x", "plant.parameters.m", "--log", "--size",
                               "640x480", "-o", path("heat_small.png")})
                     .exit_code,
                 0);
        QCOMPARE(QImage(path("heat_small.png")).size(), QSize(640, 480));
    }

    void a_group_key_gives_one_line_per_value() {
        const CliResult r = run_hilbench({"plot", grid_, "--x", "controller.gains.k_3", "--group",
                                          "plant.parameters.m", "-o", path("lines.png")});
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        const QJsonObject s = last_json_line(r.out);
        QCOMPARE(s["kind"].toString(), QString("lines"));
        QCOMPARE(s["series"].toInt(), 2);
        QCOMPARE(QImage(path("lines.png")).size(), QSize(900, 600));
    }

    void monte_carlo_samples_are_averaged_and_histogrammed() {
        const CliResult r = run_hilbench({"plot", mc_, "--x", "controller.gains.k_3", "--y",
                                          "max_error_deg", "-o", path("mean.png")});
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        const QJsonObject s = last_json_line(r.out);
        QCOMPARE(s["kind"].toString(), QString("lines"));
        QCOMPARE(s["series"].toInt(), 1);
        // The line goes through the mean of the three samples at each k_3.
        const Csv csv = read_csv(mc_);
        const QList<double> k3 = csv.column("controller.gains.k_3");
        const QList<double> e = csv.column("max_error_deg");
        QList<double> means;
        for (double at : {100.0, 400.0}) {
            double sum = 0;
            for (qsizetype i = 0; i < e.size(); ++i) sum += k3[i] == at ? e[i] : 0.0;
            means.append(sum / 3);
        }
        QVERIFY(qAbs(s["min"].toDouble() - *std::min_element(means.begin(), means.end())) < 1e-12);
        QVERIFY(qAbs(s["max"].toDouble() - *std::max_element(means.begin(), means.end())) < 1e-12);

        const CliResult h = run_hilbench(
            {"plot", mc_, "--x", "rms_error_deg", "--bins", "4", "-o", path("hist.pdf")});
        QVERIFY2(h.exit_code == 0, qPrintable(h.err));
        QCOMPARE(last_json_line(h.out)["kind"].toString(), QString("histogram"));
        QCOMPARE(last_json_line(h.out)["rows"].toInt(), 6);
        QFile pdf(path("hist.pdf"));
        QVERIFY(pdf.open(QIODevice::ReadOnly));
        QVERIFY(pdf.read(5) == "%PDF-");
        QVERIFY(pdf.size() > 1000);

        const CliResult p =
            run_hilbench({"plot", mc_, "--x", "plant.parameters.m", "-o", path("points.png")});
        QCOMPARE(p.exit_code, 0);
        QCOMPARE(last_json_line(p.out)["kind"].toString(), QString("points"));
    }

    // A run's CSV: its columns against time, one line each; the extremes are the CSV's own.
    void a_run_csv_is_drawn_against_time() {
        const QString run = path("adaptive.csv");
        QCOMPARE(run_hilbench({"--batch", ":/presets/paper_backstepping_2.json", "--set",
                               "controller.type=adaptive_backstepping", "--csv", run})
                     .exit_code,
                 0);
        const CliResult r = run_hilbench({"plot", run, "--x", "t_s", "--y", "m_hat_kg,tau_d_hat_Nm",
                                          "-o", path("estimates.png")});
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        const QJsonObject s = last_json_line(r.out);
        QCOMPARE(s["kind"].toString(), QString("series"));
        QCOMPARE(s["rows"].toInt(), 5000);
        QCOMPARE(s["series"].toInt(), 2);
        QList<double> both =
            read_csv(run).column("m_hat_kg") + read_csv(run).column("tau_d_hat_Nm");
        QCOMPARE(s["max"].toDouble(), *std::max_element(both.begin(), both.end()));
        QCOMPARE(s["min"].toDouble(), *std::min_element(both.begin(), both.end()));
        QVERIFY(colours(QImage(path("estimates.png"))) > 3);
        const CliResult bad =
            run_hilbench({"plot", run, "--x", "t_s", "--y", "m_hat", "-o", path("no.png")});
        QCOMPARE(bad.exit_code, 2);
        QVERIFY2(bad.err.contains("m_hat: not a column") && bad.err.contains("m_hat_kg"),
                 qPrintable(bad.err));
        QVERIFY(!QFile::exists(path("no.png")));
    }

    void unknown_columns_and_bad_options_exit_2_naming_what_is_there() {
        const struct {
            QStringList args;
            QStringList said;
        } cases[] = {
            {{"plot", grid_, "--x", "k_3", "-o", path("x.png")},
             {"--x k_3", "controller.gains.k_3", "plant.parameters.m", "rms_error_deg"}},
            {{"plot", grid_, "--x", "controller.gains.k_3", "--y", "rms", "-o", path("x.png")},
             {"--y rms", "rms_error_deg", "ss_max_error_deg"}},
            {{"plot", grid_, "--x", "controller.gains.k_3", "--group", "daq.seed", "-o",
              path("x.png")},
             {"--group daq.seed", "controller.gains.k_3, plant.parameters.m"}},
            {{"plot", mc_, "--x", "rms_error_deg", "--group", "controller.gains.k_3", "-o",
              path("x.png")},
             {"--group", "histogram"}},
            {{"plot", grid_, "--x", "controller.gains.k_3", "-o", path("x.jpg")},
             {"x.jpg", ".png or .pdf"}},
            {{"plot", grid_, "--x", "controller.gains.k_3", "--size", "10x10", "-o", path("x.png")},
             {"--size 10x10", "[200, 8000]"}},
            {{"plot", path("none.csv"), "--x", "a", "-o", path("x.png")}, {"none.csv"}},
            {{"plot", grid_, "-o", path("x.png")}, {"--x KEY"}},
            {{"plot", grid_, "--x", "controller.gains.k_3", "--wide", "-o", path("x.png")},
             {"--wide", "--group"}},
        };
        for (const auto& c : cases) {
            const CliResult r = run_hilbench(c.args);
            QVERIFY2(r.exit_code == 2, qPrintable(c.args.join(' ') + " -> " + r.err));
            for (const QString& word : c.said)
                QVERIFY2(r.err.contains(word), qPrintable(word + " not in: " + r.err));
        }
        QVERIFY(!QFile::exists(path("x.png")));
    }
};

QTEST_GUILESS_MAIN(TstAppPlot)
#include "tst_app_plot.moc"
