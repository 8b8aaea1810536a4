// The real rig (docs/model.md §6) in the split HIL, through the real binaries over loopback:
// the faults act in the plant node (where the rig is), the safety monitor runs in the
// controller node and its reactions reach the plant over the link. Judged on periods, flags
// and means rather than wall times: these runs share two cores with builds.
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "node_process.h"
#include "test_files.h"

namespace {

constexpr double kDeg = M_PI / 180.0;

// The mean of `column` over the rows with t_s >= from_s.
double mean_from(const Csv& csv, const QString& column, double from_s) {
    const QList<double> t = csv.column("t_s"), v = csv.column(column);
    double sum = 0.0;
    int n = 0;
    for (qsizetype i = 0; i < t.size(); ++i) {
        if (t[i] >= from_s - 1e-9) {
            sum += v[i];
            ++n;
        }
    }
    return n ? sum / n : NAN;
}

}  // namespace

class TestNodeSplitRig : public QObject {
    Q_OBJECT

  private slots:
    // An offset b = 0.1 deg on the θ sensor from 1 s: the controller tracks what it measures,
    // so the joint itself sits at θ_d − b: the true error (the metrics, error_deg) ≈ −b while
    // the measured one stays near 0. The plant node's CSV has --batch's columns for it.
    void a_sensor_offset_acts_in_the_plant_node() {
        QTemporaryDir dir;
        const QString csv_path = dir.filePath("plant.csv");
        const QString fault = QString(R"(faults=[{"at_s":1.0,"target":"sensor.theta",)"
                                      R"("kind":"offset","value":%1}])")
                                  .arg(0.1 * kDeg, 0, 'g', 17);
        const QStringList sets{fault, "simulation.duration_s=3"};
        const SplitRun r = run_split(sets, {"--csv", csv_path});
        QVERIFY2(r.plant.exit_code == 0, qPrintable(r.plant.err));
        QVERIFY2(r.controller.exit_code == 0, qPrintable(r.controller.err));
        QCOMPARE(r.p["periods"].toInteger(), 3000);

        // The plant's summary: the fault as --batch reports it; the safety monitor is not here.
        const QJsonArray faults = r.p["faults"].toArray();
        QCOMPARE(faults.size(), 1);
        QCOMPARE(faults[0].toObject()["target"].toString(), QString("sensor.theta"));
        QCOMPARE(faults[0].toObject()["effective_s"].toDouble(), 1.0);
        QVERIFY(faults[0].toObject()["cleared_s"].isNull());
        QVERIFY(r.p.contains("measured_rms_error_deg"));
        QVERIFY(!r.p.contains("safety_events"));
        QVERIFY(!r.c.contains("faults"));  // the controller node has no rig

        // The same columns as --batch writes for this config, so tools read both.
        const QString batch_csv = dir.filePath("batch.csv");
        const CliResult batch = run_hilbench({"--batch", ":/presets/paper_backstepping_2.json",
                                              "--set", fault, "--set", "simulation.duration_s=0.01",
                                              "--set", "simulation.t_ss_s=0", "--csv", batch_csv});
        QVERIFY2(batch.exit_code == 0, qPrintable(batch.err));
        const Csv csv = read_csv(csv_path);
        QCOMPARE(csv.header, read_csv(batch_csv).header);
        QVERIFY(csv.header.contains("theta_measured_deg"));
        QCOMPARE(csv.rows.size(), 3000);

        // The fault's bit from its period on; the reading b above the joint from then on.
        const QList<double> t = csv.column("t_s"), active = csv.column("faults_active");
        const QList<double> theta = csv.column("theta_deg");
        const QList<double> measured = csv.column("theta_measured_deg");
        for (qsizetype i = 0; i < t.size(); ++i) {
            QCOMPARE(active[i], t[i] < 1.0 - 1e-9 ? 0.0 : 1.0);
            if (t[i] >= 1.0 - 1e-9) {
                QVERIFY2(
                    std::abs(measured[i] - theta[i] - 0.1) < 0.005,
                    qPrintable(QString("t %1: %2 vs %3").arg(t[i]).arg(measured[i]).arg(theta[i])));
            }
        }
        QCOMPARE(csv.column("tau_ext_Nm").value(2000), 0.0);
        QVERIFY(csv.column("p_s_plant_Pa").value(2000) > 1e6);

        // The true error sits at −b, the measured one at 0 (means over the steady state).
        const double true_mean = mean_from(csv, "error_deg", 2.0);
        double measured_mean = 0.0;
        int n = 0;
        const QList<double> ref = csv.column("theta_ref_deg");
        for (qsizetype i = 0; i < t.size(); ++i) {
            if (t[i] >= 2.0 - 1e-9) {
                measured_mean += measured[i] - ref[i];
                ++n;
            }
        }
        measured_mean /= n;
        qInfo(
            "split, theta offset 0.1 deg from 1 s: true error mean %.4f deg (ss max %.4f), "
            "measured mean %.4f deg (ss max %.4f)",
            true_mean, r.p["ss_max_error_deg"].toDouble(), measured_mean,
            r.p["measured_ss_max_error_deg"].toDouble());
        QVERIFY2(std::abs(true_mean + 0.1) < 0.04, qPrintable(QString::number(true_mean)));
        QVERIFY2(std::abs(measured_mean) < 0.04, qPrintable(QString::number(measured_mean)));
        // Over the steady state, as the means: the rms of the whole run also holds the start's
        // transient, which the link's timing (under ASan, once) made the larger part of both.
        QVERIFY2(r.p["ss_max_error_deg"].toDouble() > r.p["measured_ss_max_error_deg"].toDouble(),
                 qPrintable(QString("true ss max %1, measured %2")
                                .arg(r.p["ss_max_error_deg"].toDouble())
                                .arg(r.p["measured_ss_max_error_deg"].toDouble())));
    }

    // The monitor in the controller node, centre_valve at the plant's valve: θ within 51° of an
    // end stop (|θ| > 9° on the ±10° sine) fires near 0.18 s; the controller reports the event,
    // its commands say "centre" from then on and the plant puts exactly 0 A at the valve from
    // the first period such a command is applied on (the same period when it came in time), to
    // the end: the trapped oil holds the arm.
    void centre_valve_goes_over_the_link_and_the_plant_holds_u_0() {
        QTemporaryDir dir;
        const QString csv_path = dir.filePath("plant.csv");
        const SplitRun r = run_split({R"(safety={"theta_margin_deg":51,"reaction":"centre_valve"})",
                                      "simulation.duration_s=3", "simulation.t_ss_s=1"},
                                     {"--csv", csv_path});
        QVERIFY2(r.plant.exit_code == 0, qPrintable(r.plant.err));
        QVERIFY2(r.controller.exit_code == 0, qPrintable(r.controller.err));
        const QJsonArray events = r.c["safety_events"].toArray();
        QVERIFY2(!events.isEmpty(), qPrintable(r.controller.out));
        const QJsonObject first = events[0].toObject();
        QCOMPARE(first["rule"].toString(), QString("theta_margin"));
        QCOMPARE(first["reaction"].toString(), QString("centre_valve"));
        const double event_s = first["t_s"].toDouble();
        QVERIFY2(event_s > 0.1 && event_s < 0.3, qPrintable(QString::number(event_s)));
        QVERIFY(!r.p.contains("safety_events"));  // the plant has no monitor of its own ...
        const QJsonObject told = r.p["controller_safety"].toObject();  // ... it is told
        const double centred_s = told["valve_centred_t_s"].toDouble();
        const qint64 late_periods = std::llround((centred_s - event_s) / 1e-3);
        qInfo(
            "centre_valve: event at %.3f s, the plant's valve at 0 A from %.3f s (%lld periods "
            "later)",
            event_s, centred_s, late_periods);
        QVERIFY2(late_periods >= 0 && late_periods <= 50,
                 qPrintable(QString::number(late_periods)));
        QVERIFY(told["stop_t_s"].isNull());

        const Csv csv = read_csv(csv_path);
        QCOMPARE(csv.rows.size(), 3000);
        const QList<double> t = csv.column("t_s"), u = csv.column("u_A");
        const QList<double> safety = csv.column("safety"), theta = csv.column("theta_deg");
        const qsizetype at = std::llround(centred_s / 1e-3);
        QCOMPARE(t[at], centred_s);
        QVERIFY(u[at - 1] != 0.0);  // the controller's own command up to then
        for (qsizetype i = at; i < t.size(); ++i) QCOMPARE(u[i], 0.0);  // exactly, not via 0 V
        QCOMPARE(safety[at], 1.0);  // the rule still violated: the command said so
        double lo = 1e9, hi = -1e9;
        for (qsizetype i = t.size() - 1000; i < t.size(); ++i) {
            lo = std::min(lo, theta[i]);
            hi = std::max(hi, theta[i]);
        }
        // It stands still near where it was centred (the oil settles it by a fraction of a
        // degree), not falling and not swinging with the reference.
        qInfo("the arm: %.4f deg when centred, [%.4f, %.4f] deg over the last second", theta[at],
              lo, hi);
        QVERIFY2(hi - lo < 0.05 && std::abs(0.5 * (lo + hi) - theta[at]) < 1.5,
                 qPrintable(QString("%1 %2 after %3").arg(lo).arg(hi).arg(theta[at])));
    }

    // stop: the controller node ends with safety_stop (exit 4) and tells the plant, which writes
    // the row of the period its command said so (--batch's last row) and ends the same way.
    void stop_ends_both_nodes_with_exit_4_and_the_csv_kept() {
        QTemporaryDir dir;
        const QString csv_path = dir.filePath("plant.csv");
        const SplitRun r = run_split({R"(safety={"theta_margin_deg":51,"reaction":"stop"})",
                                      "simulation.duration_s=3", "simulation.t_ss_s=1"},
                                     {"--csv", csv_path});
        QVERIFY2(r.plant.exit_code == 4, qPrintable(r.plant.err));
        QVERIFY2(r.controller.exit_code == 4, qPrintable(r.controller.err));
        QCOMPARE(r.p["status"].toString(), QString("safety_stop"));
        QCOMPARE(r.c["status"].toString(), QString("safety_stop"));
        QCOMPARE(r.p["ended"].toString(), QString("safety_stop"));
        QCOMPARE(r.c["ended"].toString(), QString("safety_stop"));
        const QJsonArray events = r.c["safety_events"].toArray();
        QCOMPARE(events.size(), 1);
        const double event_s = events[0].toObject()["t_s"].toDouble();
        QCOMPARE(events[0].toObject()["reaction"].toString(), QString("stop"));
        QVERIFY2(r.controller.err.contains("the safety monitor stopped the run at t = "),
                 qPrintable(r.controller.err));
        QVERIFY2(r.plant.err.contains("safety monitor stopped the run"), qPrintable(r.plant.err));
        const double stop_s = r.p["controller_safety"].toObject()["stop_t_s"].toDouble();
        const qint64 late_periods = std::llround((stop_s - event_s) / 1e-3);
        QVERIFY2(late_periods >= 0 && late_periods <= 50,
                 qPrintable(QString::number(late_periods)));
        const Csv csv = read_csv(csv_path);
        QCOMPARE(qint64(csv.rows.size()), r.p["csv_rows"].toInteger());
        QCOMPARE(qint64(csv.rows.size()), r.p["periods"].toInteger());
        QCOMPARE(csv.column("t_s").last(), stop_s);
        QCOMPARE(csv.column("safety").last(), 1.0);
        qInfo("stop: event at %.3f s, the plant's last row %.3f s (%lld periods later), %lld rows",
              event_s, stop_s, late_periods, qint64(csv.rows.size()));
    }
};

QTEST_GUILESS_MAIN(TestNodeSplitRig)
#include "tst_node_split_rig.moc"
