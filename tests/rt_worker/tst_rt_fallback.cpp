// The fallback path really runs: rt_probe is started without the privileges SCHED_FIFO and
// mlockall need, and must say "not real-time" with the reason, and still run its periods.
#include <unistd.h>

#include <QtTest>

class TestFallback : public QObject {
    Q_OBJECT

    // Runs rt_probe with RLIMIT_RTPRIO (and optionally RLIMIT_MEMLOCK) at 0 and, as root, as the
    // unprivileged user nobody (setpriv drops every capability with the uid change).
    QString runUnprivileged(const QStringList& limits, const QStringList& probe_args) {
        const QString prlimit = QStandardPaths::findExecutable("prlimit");
        const QString setpriv = QStandardPaths::findExecutable("setpriv");
        if (prlimit.isEmpty()) return {};
        QStringList args = limits;
        args << "--";
        if (geteuid() == 0) {
            if (setpriv.isEmpty()) return {};
            args << setpriv << "--reuid=65534"
                 << "--regid=65534"
                 << "--clear-groups"
                 << "--";
        }
        args << RT_PROBE_PATH << probe_args;
        QProcess p;
        p.start(prlimit, args);
        if (!p.waitForFinished(20'000)) return "timeout";
        const QString out = QString::fromLocal8Bit(p.readAllStandardOutput());
        const QString err = QString::fromLocal8Bit(p.readAllStandardError());
        qInfo().noquote() << "rt_probe exit" << p.exitCode() << "\n" << out << err;
        return p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0 ? out : "failed: " + err;
    }

    static int periodsRun(const QString& out) {
        static const QRegularExpression re("periods_run=(\\d+)");
        const auto m = re.match(out);
        return m.hasMatch() ? m.captured(1).toInt() : -1;
    }

  private slots:
    void initTestCase() {
        if (QStandardPaths::findExecutable("prlimit").isEmpty() ||
            (geteuid() == 0 && QStandardPaths::findExecutable("setpriv").isEmpty())) {
            QSKIP("prlimit or setpriv (util-linux) is missing");
        }
    }

    void schedFifoRefusedFallsBackAndSaysWhy() {
        const QString out = runUnprivileged({"--rtprio=0:0"}, {"--no-lock", "--duration-ms", "50"});
        QVERIFY2(!out.isEmpty() && !out.startsWith("failed") && out != "timeout", qPrintable(out));
        QVERIFY(out.contains("rt_probe: not real-time: SCHED_OTHER"));
        QVERIFY(out.contains("SCHED_FIFO priority 80 refused: Operation not permitted (EPERM)"));
        QVERIFY(out.contains("missing: CAP_SYS_NICE, and RLIMIT_RTPRIO is below 80"));
        QVERIFY(out.contains("RLIMIT_RTPRIO soft 0, hard 0"));
        QVERIFY(out.contains("ulimit -r 99"));
        QVERIFY(out.contains("setcap cap_sys_nice"));
        QVERIFY(out.contains("running as an ordinary SCHED_OTHER thread"));
        QCOMPARE(out.count("refused"), 1);  // said once
        QVERIFY(out.contains("policy_in_loop=SCHED_OTHER"));
        const int periods = periodsRun(out);
        QVERIFY2(periods >= 10 && periods <= 50, qPrintable(QString::number(periods)));  // it ran
    }

    void mlockallRefusedIsReportedInTheSameMessage() {
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
        QSKIP("sanitizer build: mlockall is a no-op here, PeriodicThread does not attempt it");
#endif
        const QString out =
            runUnprivileged({"--rtprio=0:0", "--memlock=0:0"}, {"--duration-ms", "50"});
        QVERIFY2(!out.isEmpty() && !out.startsWith("failed") && out != "timeout", qPrintable(out));
        QVERIFY(
            out.contains("rt_probe: not real-time: SCHED_OTHER, memory not locked: "
                         "mlockall(MCL_CURRENT|MCL_FUTURE|MCL_ONFAULT) refused"));
        QVERIFY(out.contains("CAP_IPC_LOCK missing, RLIMIT_MEMLOCK soft 0 KiB, hard 0 KiB"));
        QVERIFY(out.contains("ulimit -l unlimited"));
        QVERIFY(out.contains("SCHED_FIFO priority 80 refused"));  // both problems, one message
        QCOMPARE(out.count("rt_probe:"), 1);
        QVERIFY(out.contains("policy_in_loop=SCHED_OTHER"));
        QVERIFY(out.contains("\"realtime\":false,\"memory_locked\":false"));
        QVERIFY(periodsRun(out) >= 10);
    }
};

QTEST_GUILESS_MAIN(TestFallback)
#include "tst_rt_fallback.moc"
