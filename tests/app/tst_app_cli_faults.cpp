// docs/model.md §6 through the real command line: the four presets, the summary's fields,
// the CSV's columns, exit 4 on a safety stop, seeds, bad fault specs refused with exit 2, and
// `hilbench sweep` over fault and disturbance keys.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <numbers>

#include "cli_runner.h"
#include "test_files.h"

class TestCliFaults : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

    static QJsonObject summary(const CliResult& r) { return last_json_line(r); }
    static QByteArray read(const QString& path) { return file_bytes(path); }
    static QStringList lines(const QString& path) {
        return QString::fromUtf8(read(path)).split('\n', Qt::SkipEmptyParts);
    }
    // A row's field by its header name (the columns' positions are not this suite's business).
    static QString field(const QStringList& rows, int row, const QString& name) {
        return rows[row].split(',').value(rows[0].split(',').indexOf(name));
    }
    // A RESULTS.csv row's fields ("..." quoted with "" inside, as the sweep writes them).
    static QStringList csv_fields(const QString& row) {
        QStringList fields{QString()};
        bool quoted = false;
        for (qsizetype i = 0; i < row.size(); ++i) {
            const QChar c = row[i];
            if (quoted && c == '"' && i + 1 < row.size() && row[i + 1] == '"') {
                fields.last() += '"';
                ++i;
            } else if (c == '"') {
                quoted = !quoted;
            } else if (c == ',' && !quoted) {
                fields.append(QString());
            } else {
                fields.last() += c;
            }
        }
        return fields;
    }
    void expect_bad(const QStringList& sets, const QStringList& needles) {
        QStringList args{"--batch", ":/presets/paper_backstepping_2.json"};
        for (const QString& s : sets) args << "--set" << s;
        const CliResult r = run_hilbench(args);
        QVERIFY2(r.exit_code == 2, qPrintable(sets.join(' ') + " → " + r.err));
        for (const QString& needle : needles)
            QVERIFY2(r.err.contains(needle), qPrintable(needle + " not in: " + r.err));
        QVERIFY(r.out.isEmpty());
    }

  private slots:
    void presets_are_listed() {
        const CliResult r = run_hilbench({"presets"});
        QCOMPARE(r.exit_code, 0);
        for (const char* name :
             {"wearer_push", "pressure_sensor_drift", "valve_stuck", "pump_failure"})
            QVERIFY2(r.out.contains(QString(":/presets/%1.json").arg(name)), name);
    }

    void wearer_push_reports_and_writes_the_rig_columns() {
        const QString csv = dir_.filePath("push.csv");
        const CliResult r = run_hilbench({"--batch", ":/presets/wearer_push.json", "--csv", csv});
        QCOMPARE(r.exit_code, 0);
        const QJsonObject s = summary(r);
        QCOMPARE(s["status"].toString(), QString("ok"));
        QVERIFY(s["faults"].toArray().isEmpty());
        QVERIFY(s.contains("safety_events"));
        QVERIFY(!s.contains("measured_rms_error_deg"));  // no sensor fault
        const QStringList rows = lines(csv);
        QVERIFY2(rows[0].endsWith(",command_clipped,endstop_hit,tau_ext_Nm,p_s_plant_Pa,"
                                  "faults_active,safety"),
                 qPrintable(rows[0]));
        QCOMPARE(field(rows, 2500, "tau_ext_Nm"), QString("0"));  // t = 2.499 s
        QCOMPARE(field(rows, 2501, "tau_ext_Nm"), QString("5"));  // t = 2.5 s: the push
        QCOMPARE(field(rows, 2501, "p_s_plant_Pa").toDouble(), 21e6);
    }

    void sensor_drift_reports_measured_errors_beside_the_true_ones() {
        const QString csv = dir_.filePath("drift.csv");
        const CliResult r =
            run_hilbench({"--batch", ":/presets/pressure_sensor_drift.json", "--csv", csv});
        QCOMPARE(r.exit_code, 0);
        const QJsonObject s = summary(r);
        QVERIFY(s.contains("measured_rms_error_deg") && s.contains("measured_ss_max_error_deg"));
        const QJsonObject f = s["faults"].toArray()[0].toObject();
        QCOMPARE(f["target"].toString(), QString("sensor.p1"));
        QCOMPARE(f["effective_s"].toDouble(), 2.0);
        QVERIFY(f["cleared_s"].isNull());
        const QJsonArray events = s["safety_events"].toArray();
        QVERIFY(!events.isEmpty());
        QCOMPARE(events[0].toObject()["reaction"].toString(), QString("report"));
        QVERIFY(lines(csv)[0].endsWith(",safety,theta_measured_deg"));
        QCOMPARE(s["sim_time_s"].toDouble(), 12.0);  // report: the run goes on
    }

    void valve_stuck_stops_with_exit_4_and_keeps_the_csv() {
        const QString csv = dir_.filePath("stuck.csv");
        const CliResult r = run_hilbench({"--batch", ":/presets/valve_stuck.json", "--csv", csv});
        QCOMPARE(r.exit_code, 4);
        const QJsonObject s = summary(r);
        QCOMPARE(s["status"].toString(), QString("safety_stop"));
        const QJsonArray events = s["safety_events"].toArray();
        QVERIFY(!events.isEmpty());
        const double t_stop = events.last().toObject()["t_s"].toDouble();
        QVERIFY(t_stop > 3.0 && t_stop < 5.0);
        QCOMPARE(events.last().toObject()["reaction"].toString(), QString("stop"));
        const QStringList rows = lines(csv);
        QCOMPARE(rows.size() - 1, s["periods"].toInt());
        QCOMPARE(s["csv_rows"].toInt(), rows.size() - 1);
        QCOMPARE(field(rows, rows.size() - 1, "safety"), QString("1"));  // the last row: safety
        QVERIFY(r.err.contains("safety monitor stopped the run"));
    }

    void pump_failure_centres_the_valve() {
        const QString csv = dir_.filePath("pump.csv");
        const CliResult r = run_hilbench({"--batch", ":/presets/pump_failure.json", "--csv", csv});
        QCOMPARE(r.exit_code, 0);
        const QJsonObject s = summary(r);
        const QJsonArray events = s["safety_events"].toArray();
        QVERIFY(!events.isEmpty());
        const double t_event = events[0].toObject()["t_s"].toDouble();
        QVERIFY(t_event > 3.0);
        const QStringList rows = lines(csv);
        const int first = static_cast<int>(std::lround(t_event * 1000)) + 1;
        for (int k = first; k < rows.size(); k += 10)
            QCOMPARE(field(rows, k, "u_A"), QString("0"));  // u = 0 from the event on
        QCOMPARE(field(rows, rows.size() - 1, "p_s_plant_Pa").toDouble(), 0.0);  // p_s,plant = p_t
    }

    void same_seed_same_csv() {
        const QString a = dir_.filePath("a.csv"), b = dir_.filePath("b.csv"),
                      c = dir_.filePath("c.csv");
        const QStringList noise{
            "--set",
            "simulation.duration_s=0.5",
            "--set",
            "simulation.t_ss_s=0",
            "--set",
            R"(faults=[{"at_s":0.1,"target":"sensor.theta","kind":"noise","value":1e-4}])"};
        auto go = [&](const QString& csv, const QString& seed) {
            return run_hilbench(
                QStringList{"--batch", "--csv", csv, "--set", "faults_seed=" + seed} + noise);
        };
        QCOMPARE(go(a, "7").exit_code, 0);
        QCOMPARE(go(b, "7").exit_code, 0);
        QCOMPARE(go(c, "8").exit_code, 0);
        QVERIFY(!read(a).isEmpty());
        QCOMPARE(read(a), read(b));
        QVERIFY(read(a) != read(c));
    }

    void set_reaches_list_items() {
        const CliResult r = run_hilbench({"--batch", ":/presets/valve_stuck.json", "--set",
                                          "faults[0].kind=blockage", "--set", "faults.0.value=0.5",
                                          "--set", "safety.reaction=report"});
        QCOMPARE(r.exit_code, 0);
        QCOMPARE(summary(r)["faults"].toArray()[0].toObject()["kind"].toString(),
                 QString("blockage"));
    }

    void bad_specs_are_refused_naming_the_key() {
        const QString one =
            R"(faults=[{"at_s":1,"target":"sensor.thta","kind":"offset","value":1}])";
        expect_bad({one},
                   {"faults[0].target", "\"sensor.thta\"", "sensor.theta, sensor.theta_dot"});
        expect_bad({R"(faults=[{"at_s":1,"target":"valve","kind":"offset","value":1}])"},
                   {"faults[0].kind", "stuck_spool, blockage"});
        expect_bad({R"(faults=[{"at_s":1,"target":"valve","kind":"blockage","value":1.5}])"},
                   {"faults[0].value", "1.5", "[0, 1]"});
        expect_bad({R"(faults=[{"at_s":2,"until_s":1,"target":"valve","kind":"stuck_spool"}])"},
                   {"faults[0].until_s", "after at_s"});
        expect_bad({R"(faults=[{"at_s":1,"target":"supply","kind":"loss"}])"},
                   {"faults[0].value", "missing"});
        expect_bad({R"(faults=[{"at_s":1,"target":"sensor.p_L","kind":"dropout"}])"},
                   {"faults[0].target", "two_chamber"});
        expect_bad({R"(faults=[{"at_s":-1,"target":"valve","kind":"stuck_spool","colour":1}])"},
                   {"faults[0].at_s", "faults[0].colour: unknown key"});
        expect_bad({"faults=3"}, {"faults: expected an array"});
        expect_bad({"safety.reaction=explode"}, {"safety.reaction", "report, centre_valve, stop"});
        expect_bad({"safety.max_speed_rad_s=-1"}, {"safety.max_speed_rad_s", "[1e-06, 10000]"});
        expect_bad({"disturbance.supply_pressure.type=sine"},
                   {"disturbance.supply_pressure.type", "step, csv"});
        expect_bad({"disturbance.torque.amplitude_Nm=1e6"}, {"disturbance.torque.amplitude_Nm"});
        expect_bad({"faults.0.kind=stuck"}, {"faults[0].target", "missing"});
        expect_bad({"faults_seed=-3"}, {"faults_seed"});
    }

    // A fault's value is refused with its range, unit and meaning, the meaning said once (not
    // after both the value and the range).
    void fault_values_are_refused_with_their_unit_and_range_once() {
        const CliResult blockage =
            run_hilbench({"--batch", "--set",
                          R"(faults=[{"at_s":1,"target":"valve","kind":"blockage","value":2}])"});
        QCOMPARE(blockage.exit_code, 2);
        QVERIFY2(
            blockage.err.contains("faults[0].value: value 2 is outside the allowed range [0, 1] "
                                  "(f: the valve's flow gain becomes k_q × f)"),
            qPrintable(blockage.err));
        QCOMPARE(blockage.err.count("flow gain"), 1);
        const CliResult offset = run_hilbench(
            {"--batch", "--set",
             R"(faults=[{"at_s":1,"target":"sensor.theta","kind":"drift","value":1e12}])"});
        QCOMPARE(offset.exit_code, 2);
        QVERIFY2(offset.err.contains("value 1e+12 rad/s is outside the allowed range"),
                 qPrintable(offset.err));
        const CliResult missing = run_hilbench(
            {"--batch", "--set", R"(faults=[{"at_s":1,"target":"sensor.p1","kind":"noise"}])"});
        QCOMPARE(missing.exit_code, 2);
        QVERIFY2(missing.err.contains("needs a value in [0, ") && missing.err.contains("] Pa (σ"),
                 qPrintable(missing.err));
    }

    // `hilbench sweep` takes the rig's keys like any other: a list item's field and a
    // disturbance's amplitude as grid axes; a row is what --batch says for the same sets.
    void a_sweep_varies_a_fault_value_and_the_push() {
        const QString spec = dir_.filePath("rig_sweep.json");
        QFile file(spec);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(R"({"base": "wearer_push",
            "set": {"simulation.duration_s": 3, "simulation.t_ss_s": 2,
                    "faults": [{"at_s": 0, "target": "sensor.theta", "kind": "offset",
                                "value": 0}]},
            "grid": {"disturbance.torque.amplitude_Nm": [0, 10], "faults[0].value": [0, 0.01]}})");
        file.close();
        const QString out = dir_.filePath("rig_sweep.csv");
        const CliResult r = run_hilbench({"sweep", spec, "--jobs", "2", "--out", out});
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        QStringList rows;
        for (const QString& line : lines(out))
            if (!line.startsWith('#')) rows.append(line);
        QCOMPARE(rows.size(), 5);
        const QStringList header = rows[0].split(',');
        QCOMPARE(header.mid(0, 4), (QStringList{"index", "disturbance.torque.amplitude_Nm",
                                                "faults[0].value", "status"}));
        auto cell = [&](int row, const QString& name) {
            return csv_fields(rows[row + 1]).value(header.indexOf(name));
        };
        for (int i = 0; i < 4; ++i) QCOMPARE(cell(i, "status"), QString("ok"));
        // Point 1: an offset b = 0.01 rad on θ. The true error sits at -b (0.573°), the measured
        // one at the ideal figure of point 0.
        const double b_deg = 0.01 * 180.0 / std::numbers::pi;
        QCOMPARE(cell(1, "faults[0].value"), QString("0.01"));
        QVERIFY(std::abs(cell(1, "ss_max_error_deg").toDouble() - b_deg) < 0.01);
        QVERIFY(std::abs(cell(1, "measured_ss_max_error_deg").toDouble() -
                         cell(0, "ss_max_error_deg").toDouble()) < 1e-3);
        QVERIFY(cell(1, "faults").contains("\"value\":0.01"));
        // Point 2: the 10 N·m push at 2.5 s moves the steady-state error above point 0's.
        QCOMPARE(cell(2, "disturbance.torque.amplitude_Nm"), QString("10"));
        QVERIFY(cell(2, "ss_max_error_deg").toDouble() > cell(0, "ss_max_error_deg").toDouble());
        const CliResult batch = run_hilbench(
            {"--batch", ":/presets/wearer_push.json", "--set", "simulation.duration_s=3", "--set",
             "simulation.t_ss_s=2", "--set",
             R"(faults=[{"at_s":0,"target":"sensor.theta","kind":"offset","value":0}])", "--set",
             "disturbance.torque.amplitude_Nm=10", "--set", "faults[0].value=0.01"});
        QCOMPARE(batch.exit_code, 0);
        const QJsonObject s = summary(batch);
        for (const char* metric : {"rms_error_deg", "ss_max_error_deg", "measured_rms_error_deg",
                                   "measured_ss_max_error_deg"})
            QCOMPARE(cell(3, metric).toDouble(), s[metric].toDouble());
    }

    void a_sweep_refuses_a_bad_fault_value_before_any_run() {
        const QString spec = dir_.filePath("rig_bad.json");
        QFile file(spec);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(R"({"base": "wearer_push",
            "set": {"faults": [{"at_s": 0, "target": "valve", "kind": "blockage", "value": 0}]},
            "grid": {"faults[0].value": [0.5, 1.5]}})");
        file.close();
        const QString out = dir_.filePath("rig_bad.csv");
        const CliResult r = run_hilbench({"sweep", spec, "--out", out});
        QCOMPARE(r.exit_code, 2);
        QVERIFY2(r.err.contains("point 1") && r.err.contains("faults[0].value") &&
                     r.err.contains("1.5") && r.err.contains("[0, 1]"),
                 qPrintable(r.err));
        QVERIFY(!QFile::exists(out));
    }
};

QTEST_GUILESS_MAIN(TestCliFaults)
#include "tst_app_cli_faults.moc"
