// controller.type "adaptive_backstepping" through the real binary: its gains and bounds as
// --set takes them, the refusals in words, the summary's adaptation block, the payload
// disturbance, and `study adaptation`'s table.
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "app/config_json.h"
#include "cli_runner.h"
#include "test_files.h"

namespace {

const QString kTable6 = ":/presets/paper_backstepping_2.json";

QStringList adaptive(QStringList sets) {
    QStringList args{"--batch", kTable6, "--set", "controller.type=adaptive_backstepping"};
    for (const QString& s : sets) args << "--set" << s;
    return args;
}

}  // namespace

class TestCliAdaptive : public QObject {
    Q_OBJECT

  private slots:
    // Every estimate's final value, range seen and time at a bound; a bound reached is counted.
    void summary_reports_each_estimate() {
        const CliResult r = run_hilbench(adaptive(
            {R"(controller.adaptation={"tau_d":{"min":-0.5,"max":0.5}})", "plant.parameters.m=9"}));
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        const QJsonObject a = last_json_line(r)["adaptation"].toObject();
        for (const char* name : {"m_hat_kg", "fn_mu_v_hat_Nm", "fn_mu_c_hat_Nm_s", "tau_d_hat_Nm",
                                 "beta_e_hat_Pa", "delta_hat_Pa_s"}) {
            const QJsonObject e = a[name].toObject();
            QVERIFY2(e.contains("final") && e.contains("min_seen") && e.contains("max_seen") &&
                         e.contains("at_bound_s"),
                     name);
            QVERIFY(e["min_seen"].toDouble() <= e["final"].toDouble());
            QVERIFY(e["final"].toDouble() <= e["max_seen"].toDouble());
        }
        // The plant is 2.6 kg heavier than the model: τ̂_d wants about -3 N·m and stops at -0.5.
        const QJsonObject tau = a["tau_d_hat_Nm"].toObject();
        QCOMPARE(tau["min_seen"].toDouble(), -0.5);
        QVERIFY2(tau["at_bound_s"].toDouble() > 1.0, qPrintable(r.out));
        // β_e and Δ do not learn by default (Γ = 0): they stay the model's.
        QCOMPARE(a["beta_e_hat_Pa"].toObject()["max_seen"].toDouble(), 7e8);
        // Fixed backstepping's summary has no such block.
        const CliResult fixed = run_hilbench({"--batch", kTable6});
        QVERIFY(!last_json_line(fixed).contains("adaptation"));
    }

    void bad_bounds_and_gains_are_refused_in_words() {
        struct Case {
            const char* set;
            const char* says;
        };
        const Case cases[] = {
            {R"(controller.adaptation={"m":{"min":30,"max":20}})", "min 30 is not below max 20"},
            {R"(controller.adaptation={"m":{"min":10,"max":20}})",
             "the controller's model starts m at 6.4 kg, outside its bounds [10, 20]"},
            {R"(controller.adaptation={"beta_e":{"min":1}})", "controller.adaptation.beta_e.min"},
            {R"(controller.adaptation={"mass":{"min":1}})", "m, fn_mu_v, fn_mu_c, tau_d"},
            {"controller.gains.gamma_m=-1", "controller.gains.gamma_m"},
        };
        for (const Case& c : cases) {
            const CliResult r = run_hilbench(adaptive({c.set}));
            QVERIFY2(r.exit_code == 2, c.set);
            QVERIFY2(r.err.contains(c.says), qPrintable(QString(c.set) + ": " + r.err));
        }
    }

    // A config saved with its bounds and Γ (as the window saves it) reads back to the same run.
    void the_bounds_round_trip_through_a_saved_config() {
        QTemporaryDir dir;
        const QStringList sets{"controller.type=adaptive_backstepping",
                               R"(controller.adaptation={"m":{"min":2,"max":40}})",
                               "controller.gains.gamma_m=500"};
        QStringList errors;
        const auto config = hil::app::load_config(kTable6, sets, &errors);
        QVERIFY2(config, qPrintable(errors.join('\n')));
        const QJsonObject saved = hil::app::config_to_json(*config);
        QCOMPARE(saved["controller"]
                     .toObject()["adaptation"]
                     .toObject()["m"]
                     .toObject()["max"]
                     .toDouble(),
                 40.0);
        const QString path = write_file(dir.filePath("a.json"), QJsonDocument(saved).toJson());
        QStringList args{"--batch", kTable6};
        for (const QString& s : sets) args << "--set" << s;
        const CliResult direct = run_hilbench(args);
        const CliResult again = run_hilbench({"--batch", path});
        QVERIFY2(again.exit_code == 0, qPrintable(again.err));
        QCOMPARE(last_json_line(again)["ss_max_error_deg"].toDouble(),
                 last_json_line(direct)["ss_max_error_deg"].toDouble());
    }

    // A 2 kg payload at 2.5 s: the rig columns show it in the CSV run, and fixed backstepping's
    // error grows with it while the adaptive one's comes back.
    void payload_disturbance_changes_the_plant() {
        const QString payload =
            R"(disturbance={"payload":{"type":"step","step_time_s":2.5,"initial_kg":0,"amplitude_kg":2}})";
        const CliResult plain = run_hilbench({"--batch", kTable6});
        const CliResult fixed = run_hilbench({"--batch", kTable6, "--set", payload});
        QVERIFY2(fixed.exit_code == 0, qPrintable(fixed.err));
        QVERIFY(last_json_line(fixed)["ss_max_error_deg"].toDouble() >
                1.5 * last_json_line(plain)["ss_max_error_deg"].toDouble());
        const CliResult bad = run_hilbench(
            {"--batch", kTable6, "--set",
             R"(disturbance={"payload":{"type":"step","step_time_s":2.5,"amplitude_kg":-3}})"});
        QCOMPARE(bad.exit_code, 2);
        QVERIFY2(bad.err.contains("disturbance.payload"), qPrintable(bad.err));
    }

    // `bench` times every row of the controller table beside backstepping (it stopped at the
    // replay row, which had no recording, before it was given one of the run's length).
    void bench_times_every_controller() {
        const CliResult r = run_hilbench({"bench", "--periods", "200"}, 120000);
        QVERIFY2(r.exit_code == 0, qPrintable(r.err + r.out));
        for (const char* plant : {"two_chamber", "reduced"})
            for (const char* row : {"backstepping", "replay", "adaptive_backstepping"})
                QVERIFY2(r.out.contains(QRegularExpression(
                             QString("%1 +%2 +[0-9.]+ +[0-9]+").arg(plant, row))),
                         qPrintable(QString("%1 %2\n%3").arg(plant, row, r.out)));
    }

    // The study prints its table: every case's row with two numbers, the adaptive controller
    // ahead of the fixed one where the model is wrong (the heavy leg).
    void study_prints_the_table() {
        const CliResult r = run_hilbench({"study", "adaptation"}, 300000);
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        for (const char* row : {"Table 3 plant, nominal model", "m 16 kg, F_N 40 N", "wearer_push",
                                "16-bit cards", "wearer_spread", "payload"})
            QVERIFY2(r.out.contains(row), row);
        const QString heavy = r.out.split('\n').filter("m 16 kg, F_N 40 N, nominal model").value(0);
        const QStringList cells = heavy.mid(44).split(' ', Qt::SkipEmptyParts);
        QVERIFY2(cells.size() >= 2, qPrintable(heavy));
        QVERIFY2(cells[1].toDouble() < 0.5 * cells[0].toDouble(), qPrintable(heavy));
        QVERIFY(r.out.contains("\"m_hat_kg\""));
    }
};

QTEST_GUILESS_MAIN(TestCliAdaptive)
#include "tst_app_cli_adaptive.moc"
