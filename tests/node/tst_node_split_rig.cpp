// The real rig (MODEL.md section 6) in the split HIL, through the real binaries over loopback:
// the faults act in the plant node (where the rig is), the safety monitor runs in the
// controller node and its reactions reach the plant over the link. Judged on periods, flags
// and means rather than wall times: these runs share two cores with builds.
#include <QtTest>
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
        QVERIFY(r.p["rms_error_deg"].toDouble() > r.p["measured_rms_error_deg"].toDouble());
    }
};

QTEST_GUILESS_MAIN(TestNodeSplitRig)
#include "tst_node_split_rig.moc"
