// `hilbench --batch` through the real command line: summary, CSV, non-finite runs.
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include "cli_runner.h"

class TestCliBatch : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

    static QJsonObject summary(const CliResult& r) { return last_json_line(r); }
    static QStringList read_lines(const QString& path) {
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly)) return {};
        return QString::fromUtf8(file.readAll()).split('\n', Qt::SkipEmptyParts);
    }

  private slots:
    void default_run_is_table6_and_prints_the_summary() {
        const CliResult r = run_hilbench({"--batch"});
        QCOMPARE(r.exit_code, 0);
        QCOMPARE(r.out.trimmed().count('\n'), 0);  // exactly one line
        const QJsonObject s = summary(r);
        for (const char* key :
             {"rms_error_deg", "max_error_deg", "ss_max_error_deg", "endstop_hits",
              "clipped_time_s", "sim_time_s", "wall_time_s", "realtime_factor"}) {
            QVERIFY2(s.contains(key), key);
        }
        QCOMPARE(s["controller"].toString(), QString("backstepping"));
        QCOMPARE(s["sim_time_s"].toDouble(), 5.0);
        QVERIFY(s["ss_max_error_deg"].toDouble() <= 0.2);
        QVERIFY(s["realtime_factor"].toDouble() > 1.0);
    }

    void csv_header_and_one_row_per_period() {
        const QString csv = dir_.filePath("run.csv");
        const CliResult r =
            run_hilbench({"--batch", ":/presets/paper_pid.json", "--csv", csv, "--set",
                          "simulation.duration_s=0.25", "--set", "simulation.t_ss_s=0"});
        QCOMPARE(r.exit_code, 0);
        const QStringList lines = read_lines(csv);
        QCOMPARE(lines.size(), 1 + 250);
        QVERIFY(
            lines[0].startsWith("t_s,theta_deg,theta_ref_deg,error_deg,theta_dot_rad_s,p_L_Pa,p1_"
                                "Pa,p2_Pa,x_v_m,x_v_dot_m_s,u_A"));
        const QStringList row = lines[11].split(',');
        QCOMPARE(row.size(), lines[0].split(',').size());
        QCOMPARE(row[0].toDouble(), 0.01);  // row k is t = k·T
        // theta_ref_deg is the paper's 10° sine; error = theta − theta_ref.
        QVERIFY(std::abs(row[2].toDouble() - 10.0 * std::sin(2 * M_PI * 0.01)) < 1e-9);
        QVERIFY(std::abs(row[3].toDouble() - (row[1].toDouble() - row[2].toDouble())) < 1e-9);
        QVERIFY(!row[6].isEmpty() && !row[7].isEmpty());  // two-chamber: p1, p2 present
    }

    void csv_numbers_round_trip_in_full_precision() {
        const QString csv = dir_.filePath("precise.csv");
        QCOMPARE(run_hilbench({"--batch", "--csv", csv, "--set", "simulation.duration_s=0.05",
                               "--set", "simulation.t_ss_s=0"})
                     .exit_code,
                 0);
        const QStringList row = read_lines(csv)[20].split(',');
        // Shortest round-trip text: reading it back and printing again gives the same text.
        for (int i = 1; i <= 10; ++i) {
            bool ok = false;
            const double value = row[i].toDouble(&ok);
            QVERIFY2(ok, qPrintable(row[i]));
            QCOMPARE(QString::number(value, 'g', 17).toDouble(), value);
            QVERIFY(!row[i].contains(' '));
        }
    }

    void reduced_model_leaves_p1_p2_empty() {
        const QString csv = dir_.filePath("reduced.csv");
        QCOMPARE(run_hilbench({"--batch", "--csv", csv, "--set", "plant.model=reduced", "--set",
                               "simulation.duration_s=0.01", "--set", "simulation.t_ss_s=0"})
                     .exit_code,
                 0);
        const QStringList row = read_lines(csv)[1].split(',');
        QVERIFY(!row[5].isEmpty());
        QVERIFY(row[6].isEmpty());
        QVERIFY(row[7].isEmpty());
    }

    void set_changes_the_run() {
        const double base = summary(run_hilbench({"--batch"}))["ss_max_error_deg"].toDouble();
        const CliResult r = run_hilbench({"--batch", "--set", "controller.gains.k_1=50"});
        QCOMPARE(r.exit_code, 0);
        QVERIFY(std::abs(summary(r)["ss_max_error_deg"].toDouble() - base) > 1e-6);
    }

    void open_loop_preset_runs() {
        const CliResult r = run_hilbench({"--batch", ":/presets/open_loop_sine.json"});
        QCOMPARE(r.exit_code, 0);
        QCOMPARE(summary(r)["controller"].toString(), QString("open_loop"));
        QVERIFY(summary(r)["max_error_deg"].toDouble() >
                0.01);  // θ_d = 0, so this is how far it swung
    }

    // A preset by its name, as `hilbench presets` lists it and docs/identify.md types it
    // (it was read as a file name: "cannot read the config file identify_excitation").
    void preset_by_name_runs() {
        const CliResult r = run_hilbench({"--batch", "open_loop_sine"});
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        QCOMPARE(summary(r)["controller"].toString(), QString("open_loop"));
    }

    void non_finite_state_stops_with_status_3_and_keeps_rows() {
        const QString csv = dir_.filePath("blowup.csv");
        // 10 ms periods with a single RK4 step: the valve (ω_v = 628 rad/s) goes unstable. The
        // time-step check refuses that pair (tst_app_cli_physics); switched off, the run blows up.
        const CliResult r = run_hilbench(
            {"--batch", "--csv", csv, "--set", "simulation.control_period_s=0.01", "--set",
             "simulation.substeps=1", "--set", "simulation.check_time_step=false"});
        QCOMPARE(r.exit_code, 3);
        QVERIFY2(r.err.contains("became non-finite at t = "), qPrintable(r.err));
        QVERIFY(r.err.contains("state "));
        const int periods = summary(r)["periods"].toInt();
        QVERIFY(periods > 0 && periods < 500);
        QCOMPARE(read_lines(csv).size(), 1 + periods);
        QCOMPARE(summary(r)["status"].toString(), QString("non_finite"));
    }

    void paper_command_reproduces_the_headline() {
        const CliResult r = run_hilbench({"paper"});
        QCOMPARE(r.exit_code, 0);
        QVERIFY(r.out.contains("Table 6 steady-state max |e| <= 0.2 deg: yes"));
        QVERIFY(r.out.contains("ordered Table 6 < Table 5 < PID: yes"));
    }
};

QTEST_GUILESS_MAIN(TestCliBatch)
#include "tst_app_cli_batch.moc"
