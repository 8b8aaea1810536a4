// controller.type "replay" and `hilbench identify` through the real binary: a recorded run played
// back through the same plant, the recordings a replay or a fit refuses, and a fit of the
// excitation preset's recording (16-bit card, 1 mV of noise) whose intervals hold the truth.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <map>

#include "cli_runner.h"
#include "test_files.h"

namespace {

const QStringList kTruth{
    "--set", "plant.parameters.beta_e=5e8", "--set", "plant.parameters.F_N=15",
    "--set", "plant.parameters.c_li=2e-13", "--set", "plant.parameters.k_v=0.03"};

QString replay_config(const QString& dir, const QString& recording, double duration) {
    const QJsonObject config{
        {"controller",
         QJsonObject{{"type", "replay"},
                     {"replay", QJsonObject{{"path", recording}, {"column", "u_A"}}}}},
        {"simulation", QJsonObject{{"duration_s", duration}, {"t_ss_s", 0}}}};
    return write_file(dir + "/replay.json", QJsonDocument(config).toJson());
}

// A recording's text with t_s, u_A and theta_deg, rows given as "t,u,theta".
QString recording(const QString& path, const QStringList& rows) {
    return write_file(path, ("t_s,u_A,theta_deg\n" + rows.join('\n') + "\n").toUtf8());
}

}  // namespace

class TestCliIdentify : public QObject {
    Q_OBJECT

  private slots:
    void replay_reproduces_the_recording() {
        QTemporaryDir dir;
        const QString first = dir.filePath("pid.csv"), again = dir.filePath("again.csv");
        const CliResult run = run_hilbench({"--batch", ":/presets/paper_pid.json", "--csv", first});
        QCOMPARE(run.exit_code, 0);
        const CliResult replay =
            run_hilbench({"--batch", replay_config(dir.path(), first, 5.0), "--csv", again});
        QVERIFY2(replay.exit_code == 0, qPrintable(replay.err));
        const Csv a = read_csv(first), b = read_csv(again);
        QCOMPARE(b.rows.size(), a.rows.size());
        const qsizetype theta = a.header.indexOf("theta_deg"), u = a.header.indexOf("u_A");
        double worst = 0.0;
        for (qsizetype k = 0; k < a.rows.size(); ++k) {
            QCOMPARE(b.rows[k][u], a.rows[k][u]);  // the same command, to the last digit
            worst = std::max(worst,
                             std::abs(b.rows[k][theta].toDouble() - a.rows[k][theta].toDouble()));
        }
        QVERIFY2(worst <= 1e-9, qPrintable(QString::number(worst)));
    }

    void replay_refuses_what_it_cannot_play() {
        QTemporaryDir dir;
        struct Case {
            QStringList rows;
            const char* said;
        } cases[] = {
            {{"0,0,0", "0.001,0,0", "0.002,0,0"}, "shorter than the run"},
            {{"0,0,0", "0.001,0,0", "0.001,0,0", "0.002,0,0"},
             ":4: t_s = 0.001 s does not increase"},
            {{"0,0,0", "0.001,0,0", "0.003,0,0", "0.004,0,0"},
             ":4: t_s is not uniform: a step of 0.002 s after steps of 0.001 s"},
            {{"0,0,0", "0.001,nan,0", "0.002,0,0"}, ":3: u_A \"nan\" is not a finite number"},
            {{"0,0,0", "0.001,0.5,0", "0.002,0,0"}, ":3: u_A = 0.5 A is beyond the plant's rated"},
        };
        for (const Case& c : cases) {
            const QString rec = recording(dir.filePath("rec.csv"), c.rows);
            const CliResult r = run_hilbench({"--batch", replay_config(dir.path(), rec, 1.0)});
            QCOMPARE(r.exit_code, 2);
            QVERIFY2(r.err.contains(c.said), qPrintable(r.err));
            QVERIFY2(r.err.contains("controller.replay"), qPrintable(r.err));
        }
    }

    void identify_refuses_bad_input() {
        QTemporaryDir dir;
        const QString good = dir.filePath("good.csv");
        QCOMPARE(run_hilbench({"--batch", ":/presets/paper_pid.json", "--set",
                               "simulation.duration_s=2", "--csv", good})
                     .exit_code,
                 0);
        const QString no_theta =
            write_file(dir.filePath("no_theta.csv"), "t_s,u_A\n0,0\n0.001,0\n");
        const QString uneven = recording(dir.filePath("uneven.csv"),
                                         {"0,0,0", "0.001,0,0", "0.0025,0,0", "0.0035,0,0"});
        struct Case {
            QStringList args;
            const char* said;
        } cases[] = {
            {{no_theta}, "no column theta_deg"},
            {{uneven}, ":4: t_s is not uniform: a step of 0.0015 s after steps of 0.001 s"},
            {{good, "--params", "beta_e,zeta"}, "--params zeta: not a plant parameter"},
            {{good, "--params", "i_max"}, "i_max is not estimable"},
            {{good, "--params", "offset.q"}, "--params offset.q: unknown offset"},
            {{good, "--segment", "5"}, "too short for one segment of 5 s"},
            {{good, "--column", "theta_deg"}, "expected NAME=THEIR_COLUMN[:SCALE]"},
            {{good, "--sigma", "theta_deg=-1"}, "expected COLUMN=VALUE with a positive value"},
            {{}, "identify needs RECORDING.csv"},
            {{good, "--plot", dir.filePath("fig.txt")}, "expected a file ending in .png or .pdf"},
            {{good, "--plot", dir.filePath("no/such/fig.png")},
             "expected a file name in a folder that exists"},
#ifndef HILBENCH_HAS_GUI
            {{good, "--plot", dir.filePath("fig.png")}, "built without the GUI"},
#endif
        };
        for (const Case& c : cases) {
            const CliResult r = run_hilbench(QStringList{"identify"} + c.args);
            QCOMPARE(r.exit_code, 2);
            QVERIFY2(r.err.contains(c.said), qPrintable(c.args.join(' ') + ": " + r.err));
        }
    }

    // A recording of the excitation preset made with kTruth through the 16-bit sim card
    // (1 mV of noise), CSV as the rig records it; `extra` adds to the run.
    static QString rig_recording(const QString& path, double seconds, int seed,
                                 const QStringList& extra = {}) {
        const CliResult r = run_hilbench(
            QStringList{"--batch", "identify_excitation", "--csv", path} + kTruth +
            QStringList{"--set", "daq.backend=sim", "--set", "daq.ai_noise_V=0.001", "--set",
                        "daq.csv_values=measured", "--set", QString("daq.seed=%1").arg(seed),
                        "--set", QString("simulation.duration_s=%1").arg(seconds)} +
            extra);
        return r.exit_code == 0 ? path : QString();
    }

    static QJsonObject report_of(const QString& path) {
        return QJsonDocument::fromJson(file_bytes(path)).object();
    }

    // From Table 3's values (β_e 7e8, F_N 10, c_li from 1e-13, k_v 0.0333) on a 6 s recording:
    // the fit finds the truth within its standard errors, and θ's residual is white. One seed
    // here; the 20-seed coverage is in docs/identify.md. (Before the Gauss-Newton finish and
    // the rail rule, the fit from here stopped tens of standard errors away, or at a rail
    // that was a 16-bit code repeated by chance.)
    void identify_from_table3_finds_the_truth_within_its_intervals() {
        QTemporaryDir dir;
        const QString rec = rig_recording(dir.filePath("rig.csv"), 6, 3);
        QVERIFY(!rec.isEmpty());
        const QString report = dir.filePath("report.json"), fitted = dir.filePath("fitted.json");
        // The validation recording: another reference (a 6° chirp from 0.5 to 1 Hz), another
        // noise seed.
        const QString other = rig_recording(dir.filePath("other.csv"), 3, 9,
                                            {"--set", "reference.amplitude_deg=6", "--set",
                                             "reference.f0_hz=0.5", "--set", "reference.f1_hz=1"});
        QVERIFY(!other.isEmpty());
        const QString figure = dir.filePath("fit.png");
        QStringList args{"identify", rec,     "--config", "identify_excitation", "--report",
                         report,     "--out", fitted,     "--validate",          other};
#ifdef HILBENCH_HAS_GUI
        args << "--plot" << figure;
#else
        Q_UNUSED(figure);
#endif
        const CliResult r = run_hilbench(args, 300000);
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        QVERIFY(r.err.contains("iteration"));  // progress on stderr
        const QJsonObject out = report_of(report);
        QCOMPARE(out["status"].toString(), QString("converged"));
        const std::map<QString, std::pair<double, double>> truth_and_start{{"beta_e", {5e8, 7e8}},
                                                                           {"F_N", {15, 10}},
                                                                           {"mu_c", {1.0, 1.0}},
                                                                           {"c_li", {2e-13, 1e-13}},
                                                                           {"k_v", {0.03, 0.0333}}};
        for (const QJsonValue& v : out["estimates"].toArray()) {
            const QJsonObject e = v.toObject();
            const double lo = e["ci95"].toArray()[0].toDouble(),
                         hi = e["ci95"].toArray()[1].toDouble();
            const auto [t, start] = truth_and_start.at(e["name"].toString());
            const double value = e["estimate"].toDouble(), error = e["std_error"].toDouble();
            QCOMPARE(e["start"].toDouble(), start);
            // Honest intervals: the truth within 3.5 standard errors (a 1-in-2000 miss for each
            // parameter when they are), and within 1 %.
            QVERIFY2(std::abs(value - t) <= 3.5 * error && std::abs(value - t) <= 1e-2 * t,
                     qPrintable(e["name"].toString() +
                                QString(" %1 ± %2").arg(value, 0, 'g', 10).arg(error)));
            QVERIFY(lo < value && value < hi);
        }
        const QJsonObject theta = out["fit"].toArray()[0].toObject();
        QCOMPARE(theta["column"].toString(), QString("theta_deg"));
        QVERIFY(theta["nrmse_fit_percent"].toDouble() > 95.0);
        QVERIFY(theta["autocorrelation_outside_fraction"].toDouble() <= 0.5);
        // On the other recording, with the fitted parameters: θ fits by ≥ 95 % both by multiple
        // shooting and in a free run from its first segment's states.
        QCOMPARE(out["validation_recording"].toString(), other);
        for (const char* how : {"multiple_shooting", "free_run"}) {
            const QJsonObject v = out["validation"].toObject()[how].toArray()[0].toObject();
            QCOMPARE(v["column"].toString(), QString("theta_deg"));
            QVERIFY2(v["nrmse_fit_percent"].toDouble() >= 95.0,
                     qPrintable(QString("%1 %2").arg(how).arg(v["nrmse_fit_percent"].toDouble())));
        }
        const QJsonObject config = QJsonDocument::fromJson(file_bytes(fitted)).object();
        QVERIFY(config["description"].toString().contains("rig.csv"));
        QVERIFY(config["plant"].toObject()["parameters"].toObject().contains("beta_e"));
#ifdef HILBENCH_HAS_GUI
        // The figure: a PNG of a title line and one 260 px row for each of the five channels.
        const QByteArray png = file_bytes(figure);
        QVERIFY(png.startsWith("\x89PNG\r\n\x1a\n"));
        const auto be32 = [&png](int at) {
            return (quint32(quint8(png[at])) << 24) | (quint32(quint8(png[at + 1])) << 16) |
                   (quint32(quint8(png[at + 2])) << 8) | quint32(quint8(png[at + 3]));
        };
        QCOMPARE(be32(16), quint32(1500));
        QCOMPARE(be32(20), quint32(40 + 5 * 260));
        QVERIFY(png.size() > 100000);  // drawn, not blank
#endif

        // β_e with both dead volumes: only β_e/V reaches the data, so the three are flagged and
        // the report says so.
        const QString together = dir.filePath("together.json");
        const CliResult t =
            run_hilbench(QStringList{"identify", rec, "--config", "identify_excitation", "--params",
                                     "beta_e,V_h1,V_h2", "--report", together} +
                             kTruth,
                         300000);
        QVERIFY2(t.exit_code == 0, qPrintable(t.err));
        const QJsonObject joint = report_of(together);
        QVERIFY2(joint["message"].toString().contains("cannot be told apart"),
                 qPrintable(joint["message"].toString()));
        QStringList pairs;
        for (const QJsonValue& v : joint["correlation"].toObject()["not_identifiable"].toArray())
            pairs << v.toObject()["a"].toString() + "/" + v.toObject()["b"].toString();
        QCOMPARE(pairs, QStringList({"beta_e/V_h1", "beta_e/V_h2", "V_h1/V_h2"}));
    }

    // A θ sensor 0.01 rad off and every sensor two periods late: the scan picks two periods
    // (by the channels' residual RMS: χ² per residual is near 1 at every delay, each fit weighing
    // by its own residuals, and picked 0) and the offset's interval holds 0.01 rad.
    void identify_finds_a_sensor_offset_and_delay() {
        QTemporaryDir dir;
        const QString rec = rig_recording(
            dir.filePath("late.csv"), 3, 5,
            {"--set", "daq.ai_delay_periods=2", "--set",
             R"(faults=[{"at_s":0,"target":"sensor.theta","kind":"offset","value":0.01}])"});
        QVERIFY(!rec.isEmpty());
        const QString report = dir.filePath("report.json");
        const CliResult r =
            run_hilbench(QStringList{"identify", rec, "--config", "identify_excitation", "--params",
                                     "beta_e,offset.theta,delay:3", "--max-iterations", "40",
                                     "--report", report} +
                             kTruth,
                         300000);
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        const QJsonObject out = report_of(report);
        QCOMPARE(out["delay_periods"].toInt(), 2);
        QCOMPARE(out["delay_scan"].toArray().size(), 4);
        const QJsonObject offset = out["estimates"].toArray()[1].toObject();
        QCOMPARE(offset["name"].toString(), QString("offset.theta"));
        const double truth_deg = 0.01 * 180.0 / M_PI;
        QVERIFY2(offset["ci95"].toArray()[0].toDouble() <= truth_deg &&
                     truth_deg <= offset["ci95"].toArray()[1].toDouble(),
                 qPrintable(QString::number(offset["estimate"].toDouble(), 'g', 8)));
    }
};

QTEST_GUILESS_MAIN(TestCliIdentify)
#include "tst_app_cli_identify.moc"
