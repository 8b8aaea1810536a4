// Measurement filters and the observer through the real command line: bad settings refused
// with status 2 naming the key, and a rig that senses only θ, p1, p2, x_v running on the EKF.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include "cli_runner.h"

namespace {

const QString kUsbDaq = ":/presets/paper_backstepping_2_usb_daq.json";

QJsonObject summary_of(const CliResult& r) {
    return QJsonDocument::fromJson(r.out.trimmed().toUtf8()).object();
}

}  // namespace

class TestCliEstimation : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

    void expect_bad(const QStringList& sets, const QStringList& fragments) {
        const QString csv = dir_.filePath("must_not_exist.csv");
        QStringList args{"--batch", kUsbDaq, "--csv", csv};
        for (const QString& s : sets) args << "--set" << s;
        const CliResult r = run_hilbench(args);
        QCOMPARE(r.exit_code, 2);
        for (const QString& fragment : fragments)
            QVERIFY2(r.err.contains(fragment),
                     qPrintable("missing \"" + fragment + "\" in: " + r.err));
        QVERIFY(!QFile::exists(csv));
    }

  private slots:
    void cutoffAboveNyquistIsRefused() {
        expect_bad({R"(controller.filters={"theta":{"type":"lowpass1","cutoff_hz":600}})"},
                   {"controller.filters.theta.cutoff_hz", "600", "Nyquist", "500"});
        expect_bad({R"(controller.filters={"theta":{"type":"lowpass2"}})"},
                   {"controller.filters.theta.cutoff_hz", "needs its cutoff"});
        expect_bad({R"(controller.filters={"p_L":{"type":"lowpass2","cutoff_hz":50}})"},
                   {"controller.filters.p_L", "unknown key"});
        expect_bad({R"(controller.filters={"theta":{"type":"bessel","cutoff_hz":50}})"},
                   {"controller.filters.theta.type", "lowpass1, lowpass2"});
    }

    void badObserverSettingsAreRefused() {
        expect_bad({R"(observer={"type":"ekf","process_noise":{"p1":-5}})"},
                   {"observer.process_noise.p1", "-5", "outside the allowed range"});
        expect_bad({R"(observer={"type":"ekf","measurement_noise":{"theta":-1e-4}})"},
                   {"observer.measurement_noise.theta", "outside the allowed range"});
        expect_bad(
            {R"(observer={"type":"ekf","sensors":["theta","pressure"]})"},
            {"observer.sensors[1]", "\"pressure\"", "theta, theta_dot, p1, p2, x_v, x_v_dot"});
        expect_bad({R"(observer={"type":"ekf","sensors":["theta","x_v"]})"},
                   {"observer.sensors", "too few sensors", "5 of its 6"});
        expect_bad({R"(observer={"type":"ekf","sensors":["theta","p1","p2","x_v"],)"
                    R"("measurement_noise":{"theta_dot":1e-3}})"},
                   {"observer.measurement_noise.theta_dot", "unknown key"});
        expect_bad({R"(observer={"type":"kalman"})"}, {"observer.type", "none, ekf"});
    }

    // The paper's own card pair carries four sensors: enough with the observer, not without.
    void fourSensorRigRunsOnTheObserver() {
        const QString rig = "daq.profile=usb-5817+usb-5820";
        const CliResult without = run_hilbench({"--batch", kUsbDaq, "--set", rig});
        QCOMPARE(without.exit_code, 2);
        QVERIFY(without.err.contains("daq.profile"));
        const QString csv = dir_.filePath("four.csv");
        const CliResult with = run_hilbench(
            {"--batch", kUsbDaq, "--csv", csv, "--set", rig, "--set", "daq.ai_noise_V=0.001",
             "--set", R"(observer={"type":"ekf","sensors":["theta","p1","p2","x_v"]})"});
        QVERIFY2(with.exit_code == 0, qPrintable(with.err));
        const QJsonObject s = summary_of(with);
        QVERIFY2(s["ss_max_error_deg"].toDouble() < 0.2, qPrintable(with.out));
    }

    // The safety monitor sees what the controller acts on (core/control_stage.cpp): on a rig
    // without a θ̇ sensor that is the observer's θ̂̇, so max_speed still guards the arm (the raw
    // θ̇ there is NaN and would never trip it). The paper's sine has θ̇_d = 1.0966 cos(2πt)
    // rad/s: after the start's transient a 0.9 rad/s limit becomes violated each half period,
    // at t = 0.5 k − acos(0.9/1.0966)/(2π) = 0.5 k − 0.0969 s.
    void safetyMonitorSeesTheObserversSpeed() {
        const CliResult r =
            run_hilbench({"--batch", kUsbDaq, "--set", "daq.profile=usb-5817+usb-5820", "--set",
                          R"(observer={"type":"ekf","sensors":["theta","p1","p2","x_v"]})", "--set",
                          R"(safety={"max_speed_rad_s":0.9,"reaction":"report"})"});
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        const QJsonArray events = summary_of(r)["safety_events"].toArray();
        int late = 0;
        for (const QJsonValue& e : events) {
            QCOMPARE(e["rule"].toString(), QString("max_speed"));
            const double t = e["t_s"].toDouble();
            if (t < 0.3) continue;  // the start, where the arm catches up with the sine
            const double expected = 0.5 * std::round((t + 0.0969) / 0.5) - 0.0969;
            QVERIFY2(std::abs(t - expected) < 0.003, qPrintable(r.out));
            QVERIFY(std::abs(e["value"].toDouble()) < 0.91);
            ++late;
        }
        QCOMPARE(late, 10);
    }
};

QTEST_GUILESS_MAIN(TestCliEstimation)
#include "tst_app_cli_estimation.moc"
