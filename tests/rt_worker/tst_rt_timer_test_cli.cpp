// `hilbench timer-test` through the real binary: the paper's Tables 1–2 row it prints (average
// generated period within 5% of 2T for the square, 56T for the sine, with and without the model
// load), its latency statistics and status, and exit 2 with a message for bad options.
#include <QRegularExpression>
#include <QtTest>

#include "cli_runner.h"
#include "rt_worker/sanitizer_build.h"

namespace {

using hil::rt::kSanitizerBuild;

struct TableRow {
    bool found = false;
    QString thread, waveform;
    double timer_ms = 0, generated_ms = 0, average_ms = 0, max_ms = 0, min_ms = 0;
};

// The row under the "Thread type  Waveform  Timer (ms) ..." header.
TableRow table_row(const QString& out) {
    static const QRegularExpression re(
        "^((?:RT|ordinary) thread \\([^)]*\\))\\s+(\\S.*?)\\s+(\\d+\\.\\d+)\\s+(\\d+\\.\\d+)\\s+"
        "(\\d+\\.\\d+)\\s+(\\d+\\.\\d+)\\s+(\\d+\\.\\d+)\\s*$",
        QRegularExpression::MultilineOption);
    const auto m = re.match(out);
    TableRow row;
    if (!m.hasMatch()) return row;
    row.found = true;
    row.thread = m.captured(1);
    row.waveform = m.captured(2);
    row.timer_ms = m.captured(3).toDouble();
    row.generated_ms = m.captured(4).toDouble();
    row.average_ms = m.captured(5).toDouble();
    row.max_ms = m.captured(6).toDouble();
    row.min_ms = m.captured(7).toDouble();
    return row;
}

}  // namespace

class TestTimerTestCli : public QObject {
    Q_OBJECT

  private slots:
    void generatedPeriodMatchesThePaper_data() {
        QTest::addColumn<QString>("wave");
        QTest::addColumn<QString>("load");
        QTest::addColumn<QString>("duration");
        QTest::addColumn<double>("generated_ms");
        QTest::addColumn<QString>("label");
        QTest::newRow("square") << "square"
                                << "none"
                                << "1" << 2.0 << "Square wave";
        QTest::newRow("square, model load") << "square"
                                            << "model"
                                            << "1" << 2.0 << "Square wave (calculated load)";
        QTest::newRow("sine") << "sine"
                              << "none"
                              << "2" << 56.0 << "Sine wave";
        QTest::newRow("sine, model load") << "sine"
                                          << "model"
                                          << "2" << 56.0 << "Sine wave (calculated load)";
    }

    void generatedPeriodMatchesThePaper() {
        QFETCH(QString, wave);
        QFETCH(QString, load);
        QFETCH(QString, duration);
        QFETCH(double, generated_ms);
        QFETCH(QString, label);
        QStringList args{"timer-test", "--period", "1ms",        "--wave", wave,
                         "--load",     load,       "--duration", duration, "--json"};
        if (kSanitizerBuild) args << "--no-lock";  // mlockall is a no-op there: SCHED_FIFO alone
        const CliResult r = run_hilbench(args);
        qInfo().noquote() << r.out << r.err;
        QCOMPARE(r.exit_code, 0);
        const TableRow row = table_row(r.out);
        QVERIFY2(row.found, "no table row in the output");
        QCOMPARE(row.waveform, label);
        QCOMPARE(row.timer_ms, 1.0);
        QCOMPARE(row.generated_ms, generated_ms);
        const QJsonObject json = last_json_line(r.out);
        const QString detail = QString("average %1 ms vs %2 ms, %3 missed periods, %4")
                                   .arg(row.average_ms)
                                   .arg(generated_ms)
                                   .arg(json["missed_periods"].toInteger())
                                   .arg(json["realtime_status"].toString());
        // Each missed (skipped) slot lengthens the cycle it falls in by exactly one period, so
        // on a loaded machine the bound is 5% plus the missed periods spread over the cycles.
        const double missed = static_cast<double>(json["missed_periods"].toInteger());
        const double cycles = std::max(1.0, json["cycles"].toDouble());
        const double timer_ms = 1.0;
        const double bound_ms = 0.05 * generated_ms + missed * timer_ms / cycles;
        QVERIFY2(std::abs(row.average_ms - generated_ms) <= bound_ms,
                 qPrintable(detail + QString(", bound %1 ms").arg(bound_ms)));
        QVERIFY(row.min_ms <= row.average_ms && row.average_ms <= row.max_ms);
        QVERIFY(r.out.contains(QRegularExpression("^latency +min .* p99 .* max",
                                                  QRegularExpression::MultilineOption)));
        QVERIFY(r.out.contains(
            QRegularExpression("^compute per period: ", QRegularExpression::MultilineOption)));
        QVERIFY(r.out.contains(QRegularExpression("^status: (real-time|not real-time)",
                                                  QRegularExpression::MultilineOption)));
        QCOMPARE(json["command"].toString(), QString("timer-test"));
        QCOMPARE(json["load_model"].toBool(), load == "model");
        QVERIFY(json["realtime_status"].toString().contains("real-time"));
        if (load == "model") {
            QVERIFY(r.out.contains("load: two_chamber + backstepping"));
            QCOMPARE(json["model_restarts"].toInteger(), qint64{0});
            QCOMPARE(json["ring_continuous"].toBool(), true);
            QCOMPARE(json["ring_overruns"].toInteger(), qint64{0});
            QCOMPARE(json["ring_rows"].toInteger(), json["periods_run"].toInteger());
        }
    }

    void badOptionsExitWithTwoAndSayWhy_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        QTest::newRow("period too short")
            << QStringList{"--period", "50us"} << "--period 50us: out of range [100us, 10ms]";
        QTest::newRow("period too long")
            << QStringList{"--period", "20ms"} << "--period 20ms: out of range [100us, 10ms]";
        QTest::newRow("period without unit")
            << QStringList{"--period", "1"} << "--period 1: not a period with a unit";
        QTest::newRow("period not a number")
            << QStringList{"--period", "fast"} << "--period fast: not a period with a unit";
        QTest::newRow("period negative")
            << QStringList{"--period", "-1ms"} << "--period -1ms: not a period with a unit";
        QTest::newRow("wave") << QStringList{"--wave", "triangle"}
                              << "--wave triangle: allowed: square, sine";
        QTest::newRow("load") << QStringList{"--load", "heavy"}
                              << "--load heavy: allowed: none, model";
        QTest::newRow("duration") << QStringList{"--wave", "sine", "--duration", "0.05"}
                                  << "--duration 0.05: out of range";
        QTest::newRow("priority") << QStringList{"--priority", "100"}
                                  << "--priority 100: a SCHED_FIFO priority in [1, 99]";
        QTest::newRow("unknown option") << QStringList{"--fast"} << "unknown option --fast";
        QTest::newRow("stray argument") << QStringList{"square"} << "unexpected argument square";
        QTest::newRow("missing value") << QStringList{"--period"} << "--period needs a value";
    }

    void badOptionsExitWithTwoAndSayWhy() {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const CliResult r = run_hilbench(QStringList{"timer-test"} + args);
        QCOMPARE(r.exit_code, 2);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
        QVERIFY2(r.out.isEmpty(), qPrintable(r.out));  // nothing ran
    }
};

QTEST_GUILESS_MAIN(TestTimerTestCli)
#include "tst_rt_timer_test_cli.moc"
