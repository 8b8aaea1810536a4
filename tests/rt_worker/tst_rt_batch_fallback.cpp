// The engine's fallback really runs: `hilbench --batch --realtime` started without the rights
// SCHED_FIFO and mlockall need (RLIMIT_RTPRIO 0, RLIMIT_MEMLOCK 0 and, as root, the user nobody
// through setpriv, which drops every capability) still completes its run, and its summary and CSV
// say "not real-time" with the reason.
#include <unistd.h>

#include <QTemporaryDir>
#include <QtTest>

#include "cli_runner.h"

class TestBatchFallback : public QObject {
    Q_OBJECT

  private slots:
    void initTestCase() {
        if (QStandardPaths::findExecutable("prlimit").isEmpty() ||
            (geteuid() == 0 && QStandardPaths::findExecutable("setpriv").isEmpty())) {
            QSKIP("prlimit or setpriv (util-linux) is missing");
        }
    }

    void pacedBatchWithoutRtRightsSaysNotRealTimeAndCompletes() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        // nobody must be able to write the CSV there
        QVERIFY(
            QFile::setPermissions(dir.path(), QFileDevice::ReadOwner | QFileDevice::WriteOwner |
                                                  QFileDevice::ExeOwner | QFileDevice::ReadOther |
                                                  QFileDevice::WriteOther | QFileDevice::ExeOther));
        const QString csv_path = dir.filePath("fallback.csv");
        QStringList args{"--rtprio=0:0", "--memlock=0:0", "--"};
        if (geteuid() == 0) {
            args << QStandardPaths::findExecutable("setpriv") << "--reuid=65534"
                 << "--regid=65534"
                 << "--clear-groups"
                 << "--";
        }
        args << HILBENCH_BINARY << "--batch"
             << "--realtime"
             << "--set"
             << "simulation.duration_s=0.3"
             << "--set"
             << "simulation.t_ss_s=0.1"
             << "--csv" << csv_path;
        const CliResult r = run_program(QStandardPaths::findExecutable("prlimit"), args);
        qInfo().noquote() << r.out << r.err;
        QCOMPARE(r.exit_code, 0);

        const QJsonObject summary = last_json_line(r.out);
        QCOMPARE(summary["status"].toString(), QString("ok"));
        QCOMPARE(summary["mode"].toString(), QString("paced"));
        QVERIFY(summary.contains("realtime"));
        QCOMPARE(summary["realtime"].toBool(), false);
        const QString status = summary["realtime_status"].toString();
        QVERIFY2(status.startsWith("not real-time"), qPrintable(status));
        QVERIFY2(status.contains("SCHED_FIFO priority 80 refused: Operation not permitted (EPERM)"),
                 qPrintable(status));
        QVERIFY2(status.contains("RLIMIT_RTPRIO"), qPrintable(status));
        QVERIFY2(status.contains("running as an ordinary SCHED_OTHER thread"), qPrintable(status));
#if !defined(__SANITIZE_THREAD__) && !defined(__SANITIZE_ADDRESS__)
        QVERIFY2(status.contains("mlockall(MCL_CURRENT|MCL_FUTURE|MCL_ONFAULT) refused"),
                 qPrintable(status));
        QVERIFY2(status.contains("RLIMIT_MEMLOCK"), qPrintable(status));
#endif
        // It still ran, paced, to the end: every period, every row.
        QCOMPARE(summary["periods"].toInteger(), qint64{300});
        QCOMPARE(summary["periods_run"].toInteger(), qint64{300});
        QCOMPARE(summary["csv_rows"].toInteger(), qint64{300});
        QCOMPARE(summary["csv_continuous"].toBool(), true);
        QVERIFY(summary["wall_time_s"].toDouble() >= 0.29);  // paced, not free-running

        QFile csv(csv_path);
        QVERIFY(csv.open(QIODevice::ReadOnly | QIODevice::Text));
        const QString first_line = QString::fromUtf8(csv.readLine()).trimmed();
        QVERIFY2(first_line.startsWith("# not real-time"), qPrintable(first_line));
    }
};

QTEST_GUILESS_MAIN(TestBatchFallback)
#include "tst_rt_batch_fallback.moc"
