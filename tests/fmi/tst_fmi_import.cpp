// plant.model "fmu" through the real binary: the exported joint imported back equals the native
// plant at every row; a foreign FMU (tests/fmi/fixtures: a damped mass-spring joint in C, its
// angle in degrees) against its closed-form solution; a step that fails mid-run; every bad FMU
// and bad mapping refused with exit 2 and a message.
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "cli_runner.h"
#include "test_files.h"

namespace {

const QString kTable6 = ":/presets/paper_backstepping_2.json";
QString fixture(const QString& name) { return QString(HIL_TEST_FMU_DIR) + "/" + name; }

QString joint_mapping(const QString& fmu) {
    return QString(
               R"({"path":"%1","inputs":{"u_A":"u_A","tau_ext_Nm":"tau_ext_Nm","p_s_Pa":"p_s_Pa"},)"
               R"("outputs":{"theta_rad":"theta_rad","theta_dot_rad_s":"theta_dot_rad_s",)"
               R"("p1_Pa":"p1_Pa","p2_Pa":"p2_Pa","p_L_Pa":"p_L_Pa","x_v_m":"x_v_m",)"
               R"("x_v_dot_m_s":"x_v_dot_m_s"}})")
        .arg(fmu);
}

// The fixture's variables mapped: u_A to valve_mA (mA: ×1000), its angle in degrees to θ.
QString spring_mapping(const QString& fmu, const QString& parameters = "{}") {
    return QString(R"({"path":"%1","inputs":{"u_A":"valve_mA","tau_ext_Nm":"torque"},)"
                   R"("outputs":{"theta_rad":"angle_deg","theta_dot_rad_s":"rate"},)"
                   R"("parameters":%2})")
        .arg(fmu, parameters);
}

// A run of the fixture from `base` (default: the open loop at u = 0, θ_d = 0).
QStringList spring_run(const QString& mapping, const QStringList& extra = {},
                       const QString& base = ":/presets/open_loop_sine.json") {
    QStringList args{"--batch", base,
                     "--set",   "plant.model=fmu",
                     "--set",   "plant.fmu=" + mapping,
                     "--set",   "simulation.duration_s=2"};
    if (base.contains("open_loop"))
        args << "--set"
             << "controller.stimulus.amplitude_A=0";
    return args + extra;
}

// θ(t) of the fixture from rest at θ0 with no torque (its header's closed form).
double spring_theta(double J, double k, double c, double theta0, double t) {
    const double a = c / (2 * J), wd = std::sqrt(4 * J * k - c * c) / (2 * J);
    return std::exp(-a * t) * theta0 * (std::cos(wd * t) + a / wd * std::sin(wd * t));
}

}  // namespace

class TestFmiImport : public QObject {
    Q_OBJECT

  private slots:
    // The exported FMU imported back as the plant: under Table 6, θ equals the native plant's
    // at every row (the same code, the same sub-steps).
    void the_exported_joint_round_trips() {
        QTemporaryDir dir;
        const QString fmu = dir.filePath("joint.fmu");
        QCOMPARE(run_hilbench({"export-fmu", "-o", fmu}).exit_code, 0);
        const CliResult native =
            run_hilbench({"--batch", kTable6, "--csv", dir.filePath("native.csv")});
        QVERIFY2(native.exit_code == 0, qPrintable(native.err));
        const CliResult imported =
            run_hilbench({"--batch", kTable6, "--set", "plant.model=fmu", "--set",
                          "plant.fmu=" + joint_mapping(fmu), "--csv", dir.filePath("fmu.csv")});
        QVERIFY2(imported.exit_code == 0, qPrintable(imported.err));
        const Csv a = read_csv(dir.filePath("native.csv")), b = read_csv(dir.filePath("fmu.csv"));
        QCOMPARE(b.rows.size(), 5000);
        QCOMPARE(a.rows.size(), b.rows.size());
        const QList<double> ta = a.column("theta_deg"), tb = b.column("theta_deg");
        double worst = 0.0;
        for (qsizetype i = 0; i < ta.size(); ++i) worst = std::max(worst, std::abs(ta[i] - tb[i]));
        QVERIFY2(worst <= 1e-9, qPrintable(QString("max |dtheta| %1 deg").arg(worst)));
        // The summary says which FMU and what its steps cost in the loop.
        const QJsonObject plant = last_json_line(imported)["plant_fmu"].toObject();
        QVERIFY(plant["fmu"].toString().contains("joint.fmu"));
        const QJsonObject cost = plant["step_us"].toObject();
        QCOMPARE(cost["steps"].toInt(), 5000);
        QVERIFY(cost["min"].toDouble() > 0 && cost["min"].toDouble() <= cost["mean"].toDouble());
        QVERIFY(cost["p99"].toDouble() <= cost["max"].toDouble() + 1e-9);
    }

    // Through the 16-bit card models, and paced on the RT thread: the imported joint gives the
    // native plant's run (the cards' noise is seeded, so the two match row for row).
    void the_imported_joint_runs_through_cards_and_paced() {
        QTemporaryDir dir;
        const QString fmu = dir.filePath("joint.fmu");
        QCOMPARE(run_hilbench({"export-fmu", "-o", fmu}).exit_code, 0);
        const QString cards = ":/presets/paper_backstepping_2_usb_daq.json";
        const QStringList noisy{"--set", "daq.ai_noise_V=0.001", "--set", "simulation.duration_s=2",
                                "--set", "simulation.t_ss_s=1"};
        const CliResult native = run_hilbench(QStringList{"--batch", cards} + noisy);
        const CliResult imported =
            run_hilbench(QStringList{"--batch", cards, "--set", "plant.model=fmu", "--set",
                                     "plant.fmu=" + joint_mapping(fmu)} +
                         noisy);
        QVERIFY2(native.exit_code == 0 && imported.exit_code == 0, qPrintable(imported.err));
        for (const char* key : {"rms_error_deg", "ss_max_error_deg", "clipped_time_s"})
            QCOMPARE(last_json_line(imported)[key].toDouble(),
                     last_json_line(native)[key].toDouble());
        const CliResult paced =
            run_hilbench({"--batch", kTable6, "--realtime", "--set", "plant.model=fmu", "--set",
                          "plant.fmu=" + joint_mapping(fmu), "--set", "simulation.duration_s=0.5",
                          "--set", "simulation.t_ss_s=0.2"});
        QVERIFY2(paced.exit_code == 0, qPrintable(paced.err));
        const QJsonObject s = last_json_line(paced);
        QCOMPARE(s["mode"].toString(), QString("paced"));
        QCOMPARE(s["plant_fmu"].toObject()["step_us"].toObject()["steps"].toInt(), 500);
    }

    // A foreign FMU: its angle comes in degrees and is converted by its UnitDefinitions; with no
    // torque and u = 0 it swings as the closed form says; its parameters are set from the config.
    void a_foreign_fmu_matches_its_formula() {
        QTemporaryDir dir;
        const CliResult r =
            run_hilbench(spring_run(spring_mapping(fixture("mass_spring.fmu"),
                                                   R"({"J":0.8,"k_spring":30,"c_damping":0.5})"),
                                    {"--csv", dir.filePath("run.csv")}));
        QVERIFY2(r.exit_code == 0, qPrintable(r.err + r.out));
        const Csv csv = read_csv(dir.filePath("run.csv"));
        QCOMPARE(csv.rows.size(), 2000);
        const QList<double> t = csv.column("t_s"), theta = csv.column("theta_deg");
        double worst = 0.0;
        for (qsizetype i = 0; i < t.size(); ++i)
            worst = std::max(
                worst, std::abs(theta[i] - spring_theta(0.8, 30, 0.5, 0.3, t[i]) * 180.0 / M_PI));
        QVERIFY2(worst < 1e-6, qPrintable(QString("max error %1 deg").arg(worst)));
        QVERIFY(std::abs(theta[0] - 0.3 * 180 / M_PI) < 1e-9);  // θ0 = 0.3 rad, in degrees
    }

    // fmi2DoStep fails at t = 1 s: the run ends plant_failed (exit 7) with the FMU's words,
    // and the CSV keeps the rows before it.
    void a_step_that_fails_ends_the_run_with_its_rows_kept() {
        QTemporaryDir dir;
        const CliResult r = run_hilbench(
            spring_run(spring_mapping(fixture("mass_spring.fmu"), R"({"fail_at_s":1})"),
                       {"--csv", dir.filePath("run.csv")}));
        QCOMPARE(r.exit_code, 7);
        const QJsonObject s = last_json_line(r);
        QCOMPARE(s["status"].toString(), QString("plant_failed"));
        QVERIFY2(s["message"].toString().contains("fmi2DoStep returned fmi2Error") &&
                     s["message"].toString().contains("failing on purpose"),
                 qPrintable(s["message"].toString()));
        // t = 0 ... 1 s: the row of the period whose step failed is valid (its start state),
        // as for every failure while advancing.
        QCOMPARE(read_csv(dir.filePath("run.csv")).rows.size(), 1001);
        QCOMPARE(s["csv_rows"].toInt(), 1001);
    }

    void bad_fmus_are_refused_in_words_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("says");
        QTest::newRow("not a zip") << "bad_not_a_zip.fmu"
                                   << "not a zip archive";
        QTest::newRow("no description") << "bad_no_model_description.fmu"
                                        << "no modelDescription.xml";
        QTest::newRow("malformed") << "bad_malformed_xml.fmu"
                                   << "not well-formed XML";
        QTest::newRow("fmi 1.0") << "bad_fmi1.fmu"
                                 << "FMI 1.0; HIL Bench imports FMI 2.0 only";
        QTest::newRow("fmi 3.0") << "bad_fmi3.fmu"
                                 << "FMI 3.0; HIL Bench imports FMI 2.0 only";
        QTest::newRow("model exchange") << "bad_no_cosimulation.fmu"
                                        << "no CoSimulation element";
        QTest::newRow("no linux64") << "bad_no_linux64.fmu"
                                    << "its binaries: win64";
        QTest::newRow("no fmi2DoStep") << "bad_no_do_step.fmu"
                                       << "lacks fmi2DoStep";
        QTest::newRow("instantiate NULL") << "bad_instantiate_null.fmu"
                                          << "fmi2Instantiate returned NULL";
        QTest::newRow("no such file") << "nothing_here.fmu"
                                      << "no such file";
    }
    void bad_fmus_are_refused_in_words() {
        QFETCH(QString, file);
        QFETCH(QString, says);
        const CliResult r = run_hilbench(spring_run(spring_mapping(fixture(file))));
        QCOMPARE(r.exit_code, 2);
        QVERIFY2(r.err.contains("plant.fmu") && r.err.contains(says), qPrintable(r.err));
        QVERIFY2(!r.err.contains("Segmentation") && r.out.isEmpty(), qPrintable(r.err));
    }

    void bad_mappings_are_refused_in_words_data() {
        QTest::addColumn<QString>("mapping");
        QTest::addColumn<QString>("base");
        QTest::addColumn<QString>("says");
        const QString fmu = fixture("mass_spring.fmu");
        QTest::newRow("no such output")
            << QString(
                   R"({"path":"%1","inputs":{"u_A":"valve_mA"},"outputs":{"theta_rad":"angle"}})")
                   .arg(fmu)
            << ":/presets/open_loop_sine.json"
            << "plant.fmu.outputs.theta_rad: the FMU has no variable \"angle\" (its outputs: "
               "angle_deg, rate, time_out)";
        QTest::newRow("an input as output")
            << QString(
                   R"({"path":"%1","inputs":{"u_A":"valve_mA"},"outputs":{"theta_rad":"torque"}})")
                   .arg(fmu)
            << ":/presets/open_loop_sine.json"
            << "has causality input, not output";
        QTest::newRow("u_A missing")
            << QString(R"({"path":"%1","inputs":{},"outputs":{"theta_rad":"angle_deg"}})").arg(fmu)
            << ":/presets/open_loop_sine.json"
            << "plant.fmu.inputs.u_A: required";
        QTest::newRow("no joint signal")
            << QString(
                   R"({"path":"%1","inputs":{"u_A":"valve_mA","flow":"torque"},"outputs":{"theta_rad":"angle_deg"}})")
                   .arg(fmu)
            << ":/presets/open_loop_sine.json"
            << "plant.fmu.inputs.flow: not a joint signal";
        QTest::newRow("a wrong unit")
            << QString(
                   R"({"path":"%1","inputs":{"u_A":"valve_mA"},"outputs":{"theta_rad":"time_out"}})")
                   .arg(fmu)
            << ":/presets/open_loop_sine.json"
            << "is not a unit of rad";
        QTest::newRow("backstepping needs x_v")
            << spring_mapping(fmu) << kTable6 << "the Backstepping controller reads";
        QTest::newRow("unknown parameter")
            << spring_mapping(fmu, R"({"mass":1})") << ":/presets/open_loop_sine.json"
            << "plant.fmu.parameters.mass: the FMU has no parameter \"mass\"";
        QTest::newRow("parameter below min")
            << spring_mapping(fmu, R"({"J":0})") << ":/presets/open_loop_sine.json"
            << "outside the FMU's range";
    }
    void bad_mappings_are_refused_in_words() {
        QFETCH(QString, mapping);
        QFETCH(QString, base);
        QFETCH(QString, says);
        const CliResult r = run_hilbench(spring_run(mapping, {}, base));
        QCOMPARE(r.exit_code, 2);
        QVERIFY2(r.err.contains(says), qPrintable(r.err));
    }

    // What acts inside the native model cannot reach a foreign FMU: refused per key, while a
    // sensor fault on the joint's θ applies (its offset is in the CSV's measured θ).
    void rig_parts_an_fmu_cannot_take_are_refused() {
        QTemporaryDir dir;
        const QString fmu = dir.filePath("joint.fmu");
        QCOMPARE(run_hilbench({"export-fmu", "-o", fmu}).exit_code, 0);
        const QStringList imported{"--set", "plant.model=fmu", "--set",
                                   "plant.fmu=" + joint_mapping(fmu)};
        CliResult r = run_hilbench(QStringList{"--batch", ":/presets/valve_stuck.json"} + imported);
        QCOMPARE(r.exit_code, 2);
        QVERIFY2(
            r.err.contains("faults[0].kind: a stuck_spool fault acts on the native model's valve"),
            qPrintable(r.err));
        r = run_hilbench(
            spring_run(spring_mapping(fixture("mass_spring.fmu")),
                       {"--set", R"(disturbance.payload={"type":"step","amplitude_kg":1})"}));
        QCOMPARE(r.exit_code, 2);
        QVERIFY2(r.err.contains("disturbance.payload"), qPrintable(r.err));
        r = run_hilbench(QStringList{"--batch", ":/presets/pressure_sensor_drift.json", "--csv",
                                     dir.filePath("drift.csv")} +
                         imported);
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        QVERIFY(!last_json_line(r)["faults"].toArray().isEmpty());
    }

    // PID reads θ only: it runs on an FMU that gives θ alone, and a sweep over one of the
    // FMU's parameters sees each point's value.
    void pid_and_a_sweep_run_on_a_foreign_fmu() {
        const CliResult pid = run_hilbench(
            spring_run(spring_mapping(fixture("mass_spring.fmu")), {}, ":/presets/paper_pid.json"));
        QVERIFY2(pid.exit_code == 0, qPrintable(pid.err));
        QTemporaryDir dir;
        QJsonObject set{
            {"plant.model", "fmu"},
            {"plant.fmu",
             QJsonDocument::fromJson(spring_mapping(fixture("mass_spring.fmu")).toUtf8()).object()},
            {"controller.stimulus.amplitude_A", 0},
            {"simulation.duration_s", 0.5},
            {"simulation.t_ss_s", 0.2}};
        const QJsonObject spec_json{
            {"base", ":/presets/open_loop_sine.json"},
            {"set", set},
            {"grid", QJsonObject{{"plant.fmu.parameters.theta0", QJsonArray{0.1, 0.2}}}}};
        const QString spec =
            write_file(dir.filePath("spec.json"), QJsonDocument(spec_json).toJson());
        const CliResult sweep = run_hilbench({"sweep", spec, "--out", dir.filePath("results.csv")});
        QVERIFY2(sweep.exit_code == 0, qPrintable(sweep.err));
        const Csv results = read_csv(dir.filePath("results.csv"));
        const QList<double> max_error = results.column("max_error_deg");
        QCOMPARE(max_error.size(), 2);
        // The open loop holds u = 0: the error is the swing from θ0 (0.1 and 0.2 rad).
        QVERIFY2(std::abs(max_error[0] - 0.1 * 180 / M_PI) < 1e-6,
                 qPrintable(QString::number(max_error[0])));
        QVERIFY2(std::abs(max_error[1] - 0.2 * 180 / M_PI) < 1e-6,
                 qPrintable(QString::number(max_error[1])));
    }
};

QTEST_GUILESS_MAIN(TestFmiImport)
#include "tst_fmi_import.moc"
