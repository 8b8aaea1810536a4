// The paper's Figure 6 on one machine: hilbench controller-node and hilbench plant-node as two
// processes over UDP loopback, Table 6 gains through the 16-bit cards, 5 s. The paper's
// headline (steady-state error within ±0.2°) must hold through the split, with (next to) no
// datagram lost.
#include <QTemporaryDir>
#include <QtTest>

#include "node_process.h"
#include "retry.h"

namespace {

// A split run, run again (at most three runs, said so) while the scheduler spoiled it rather
// than the code (spoiled_by_the_machine): the last run is the one judged.
SplitRun run_split_until_clean(const QStringList& sets = {}, const QStringList& plant_more = {}) {
    SplitRun r;
    for (int run = 1;; ++run) {
        r = run_split(sets, plant_more);
        const QString why = spoiled_by_the_machine(r);
        if (!retry_spoiled(run,
                           why.isEmpty() ? why : QString("split run %1: %2").arg(run).arg(why)))
            return r;
    }
}

}  // namespace

class TestNodeSplitRun : public QObject {
    Q_OBJECT

  private slots:
    void table6_over_udp_holds_the_papers_error() {
        // The paper's error and the watchdog are timing figures here: a run the scheduler held a
        // node in again and again (not the code's doing) is run again, at most three runs, and
        // said so; the last run must pass.
        const SplitRun r = run_split_until_clean();
        QVERIFY2(r.plant.exit_code == 0, qPrintable(r.plant.err));
        QVERIFY2(r.controller.exit_code == 0, qPrintable(r.controller.err));
        QCOMPARE(r.p["role"].toString(), QString("plant"));
        QCOMPARE(r.c["role"].toString(), QString("controller"));
        QCOMPARE(r.p["ended"].toString(), QString("duration"));
        QCOMPARE(r.c["ended"].toString(), QString("duration"));
        QCOMPARE(r.p["periods"].toInteger(), 5000);
        QCOMPARE(r.c["last_sequence"].toInteger(), 4999);  // it answered the plant's last frame

        const double ss = r.p["ss_max_error_deg"].toDouble();
        qInfo("split: ss max %.4f deg, rms %.4f deg (controller saw ss %.4f); %s", ss,
              r.p["rms_error_deg"].toDouble(), r.c["ss_max_error_deg"].toDouble(),
              qPrintable(disturbances(r)));
        QVERIFY2(ss <= 0.2, qPrintable(QString("ss %1 deg; %2").arg(ss).arg(disturbances(r))));
        QCOMPARE(r.p["watchdog"].toObject()["trips"].toInteger(), 0);

        // The datagrams: every sensor frame reached the controller, every command the plant.
        const QJsonObject sensors = r.c["sensor_link"].toObject();
        const QJsonObject commands = r.p["command_link"].toObject();
        // Every period's frame, and the frame of t = 0 while the plant held its initial state.
        QCOMPARE(r.p["sensor_link"].toObject()["sent"].toInteger(),
                 5000 + r.p["held_periods"].toInteger());
        QCOMPARE(r.p["sensor_link"].toObject()["send_failed"].toInteger(), 0);
        QVERIFY2(sensors["lost"].toInteger() <= 5,
                 qPrintable(QString::number(sensors["lost"].toInteger())));
        QVERIFY2(commands["lost"].toInteger() <= 5,
                 qPrintable(QString::number(commands["lost"].toInteger())));
        QCOMPARE(sensors["malformed"].toInteger(), 0);
        QCOMPARE(commands["malformed"].toInteger(), 0);
        QVERIFY(commands["accepted"].toInteger() >= r.c["answered"].toInteger() - 5);
        // The one-process loop's timing: the valve gets the answer to the very frame the plant
        // sent in that period (waiting for it); older commands only when the machine was late.
        const qint64 on_time = r.p["command_age_periods"].toObject()["0"].toInteger();
        const qint64 flowing = on_time + late_commands(r.p);
        QVERIFY2(on_time >= flowing * 95 / 100, qPrintable(disturbances(r)));
        QCOMPARE(r.p["round_trip_ns"].toObject()["count"].toInteger(), on_time);
    }

    // The plant node runs an FMU plant as it runs the native one: the exported joint, imported
    // back, holds the paper's error over UDP and reports its steps' cost.
    void an_fmu_plant_runs_in_the_plant_node() {
        QTemporaryDir dir;
        const QString fmu = dir.filePath("joint.fmu");
        QCOMPARE(run_hilbench({"export-fmu", "-o", fmu}).exit_code, 0);
        const QString mapping =
            QString(
                R"({"path":"%1","inputs":{"u_A":"u_A","tau_ext_Nm":"tau_ext_Nm","p_s_Pa":"p_s_Pa"},)"
                R"("outputs":{"theta_rad":"theta_rad","theta_dot_rad_s":"theta_dot_rad_s",)"
                R"("p1_Pa":"p1_Pa","p2_Pa":"p2_Pa","p_L_Pa":"p_L_Pa","x_v_m":"x_v_m",)"
                R"("x_v_dot_m_s":"x_v_dot_m_s"}})")
                .arg(fmu);
        const SplitRun r =
            run_split_until_clean({"simulation.duration_s=2", "simulation.t_ss_s=1"},
                                  {"--set", "plant.model=fmu", "--set", "plant.fmu=" + mapping});
        QVERIFY2(r.plant.exit_code == 0, qPrintable(r.plant.err));
        QVERIFY2(r.controller.exit_code == 0, qPrintable(r.controller.err));
        QCOMPARE(r.p["periods"].toInteger(), 2000);
        const QJsonObject plant = r.p["plant_fmu"].toObject();
        QVERIFY2(plant["fmu"].toString().contains("joint.fmu"), qPrintable(r.plant.out));
        QCOMPARE(plant["step_us"].toObject()["steps"].toInteger(), 2000);
        QVERIFY2(r.p["ss_max_error_deg"].toDouble() <= 0.2, qPrintable(disturbances(r)));
    }

    // The filters and the observer live in the controller node (its ControlStage runs them):
    // a rig that senses only θ, p1, p2, x_v, on the paper's single USB-5817 with the USB-5820,
    // sends four values a frame and the controller node runs on the EKF's estimates, θ̇ and ẋ_v
    // included. Without the observer the same card pair is refused (exit 2, daq.profile).
    void four_sensor_rig_runs_on_the_controller_nodes_observer() {
        const QStringList sets{"daq.profile=usb-5817+usb-5820", "daq.ai_noise_V=0.001",
                               R"(observer={"type":"ekf","sensors":["theta","p1","p2","x_v"]})"};
        const SplitRun r = run_split_until_clean(sets);
        QVERIFY2(r.plant.exit_code == 0, qPrintable(r.plant.err));
        QVERIFY2(r.controller.exit_code == 0, qPrintable(r.controller.err));
        QCOMPARE(r.p["periods"].toInteger(), 5000);
        const double ss = r.p["ss_max_error_deg"].toDouble();
        qInfo("split, 4 sensors + EKF, 1 mV: ss max %.4f deg; %s", ss, qPrintable(disturbances(r)));
        QVERIFY2(ss <= 0.2, qPrintable(QString("ss %1 deg; %2").arg(ss).arg(disturbances(r))));

        const NodePorts ports;
        const CliResult refused =
            run_hilbench(node_args("controller-node", ports, {"--set", sets[0]}));
        QCOMPARE(refused.exit_code, 2);
        QVERIFY2(refused.err.contains("daq.profile"), qPrintable(refused.err));
    }
};

QTEST_GUILESS_MAIN(TestNodeSplitRun)
#include "tst_node_split_run.moc"
