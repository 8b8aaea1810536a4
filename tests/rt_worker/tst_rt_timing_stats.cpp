#include <QtTest>

#include "daq/latency_histogram.h"
#include "rt_worker/timing_stats.h"

using hil::rt::LatencyHistogram;
using hil::rt::TimingStats;

class TestTimingStats : public QObject {
    Q_OBJECT

  private slots:
    // 1000 samples at 0.5, 1.5, ..., 999.5 µs: one per 1 µs bucket.
    void percentilesOfAUniformRamp() {
        LatencyHistogram h(10'000);
        for (int i = 0; i < 1000; ++i) h.record(i * 1000 + 500);
        const auto s = h.summary();
        QCOMPARE(s.count, std::uint64_t{1000});
        QCOMPARE(s.min_ns, std::int64_t{500});
        QCOMPARE(s.max_ns, std::int64_t{999'500});
        QCOMPARE(s.mean_ns, 500'000.0);
        // nearest rank 990 lies in bucket [989, 990) µs: its upper edge is the bound
        QCOMPARE(s.p99_ns, std::int64_t{990'000});
        QCOMPARE(s.p999_ns, std::int64_t{999'000});  // rank 999, bucket [998, 999) µs
        QCOMPARE(h.percentile_ns(0.5), std::int64_t{500'000});
        QCOMPARE(h.percentile_ns(1.0), std::int64_t{999'500});  // clamped to the exact max
        QCOMPARE(s.overflow_count, std::uint64_t{0});
        QCOMPARE(s.cap_ns, std::int64_t{10'000'000});
    }

    // A tail: 990 samples at 10 µs, 9 at 50 µs, 1 at 400 µs.
    void percentilesSeeTheTail() {
        LatencyHistogram h(1000);
        for (int i = 0; i < 990; ++i) h.record(10'200);
        for (int i = 0; i < 9; ++i) h.record(50'700);
        h.record(400'100);
        const auto s = h.summary();
        QCOMPARE(s.p99_ns, std::int64_t{11'000});   // rank 990 is the last 10 µs sample
        QCOMPARE(s.p999_ns, std::int64_t{51'000});  // rank 999 is the last 50 µs sample
        QCOMPARE(s.max_ns, std::int64_t{400'100});
        QCOMPARE(h.bucket(10), std::uint64_t{990});
        QCOMPARE(h.bucket(50), std::uint64_t{9});
        QCOMPARE(h.bucket(400), std::uint64_t{1});
        QCOMPARE(s.mean_ns, (990.0 * 10'200 + 9.0 * 50'700 + 400'100) / 1000.0);
    }

    void overflowsAreCountedAndBoundedByMax() {
        LatencyHistogram h(100);  // 0..100 µs
        for (int i = 0; i < 98; ++i) h.record(5'000);
        h.record(250'000);
        h.record(-3);  // a negative reading counts as 0
        const auto s = h.summary();
        QCOMPARE(s.overflow_count, std::uint64_t{1});
        QCOMPARE(s.min_ns, std::int64_t{0});
        QCOMPARE(s.p99_ns, std::int64_t{6'000});     // rank 99: still in the 5 µs bucket
        QCOMPARE(s.p999_ns, std::int64_t{250'000});  // rank 100 is the overflow: the max
        QCOMPARE(h.bucket(0), std::uint64_t{1});
    }

    void emptyAndResetAreZero() {
        LatencyHistogram h(10);
        QCOMPARE(h.summary().p99_ns, std::int64_t{0});
        h.record(3'000);
        QCOMPARE(h.count(), std::uint64_t{1});
        h.reset();
        QCOMPARE(h.count(), std::uint64_t{0});
        QCOMPARE(h.bucket(3), std::uint64_t{0});
        QCOMPARE(h.summary().max_ns, std::int64_t{0});
    }

    void timingStatsKeepsThreeChannelsAndMisses() {
        TimingStats stats(1'000'000, 10'000);
        stats.record_period(2'000, 100'000, -1);  // first period: no measured period
        stats.record_period(4'000, 120'000, 1'002'000);
        stats.record_period(6'000, 140'000, 998'000);
        stats.add_missed(2);
        const auto s = stats.summary();
        QCOMPARE(s.periods_run, std::uint64_t{3});
        QCOMPARE(s.missed_periods, std::uint64_t{2});
        QCOMPARE(s.latency.count, std::uint64_t{3});
        QCOMPARE(s.latency.mean_ns, 4'000.0);
        QCOMPARE(s.compute.max_ns, std::int64_t{140'000});
        QCOMPARE(s.measured_period.count, std::uint64_t{2});
        QCOMPARE(s.measured_period.mean_ns, 1'000'000.0);
        QCOMPARE(s.measured_period.min_ns, std::int64_t{998'000});
    }

    // The longest allowed period (10 ms) and one skipped period still land in buckets.
    void measuredPeriodHistogramCoversLongPeriods() {
        TimingStats stats(10'000'000, 10'000);
        stats.record_period(0, 0, 10'004'000);
        stats.record_period(0, 0, 20'001'000);
        const auto s = stats.summary();
        QCOMPARE(s.measured_period.overflow_count, std::uint64_t{0});
        QCOMPARE(stats.measured_period().bucket(10'004), std::uint64_t{1});
        QCOMPARE(s.latency.cap_ns, std::int64_t{10'000'000});
    }

    void jsonFieldsNameEveryQuantity() {
        TimingStats stats(1'000'000);
        stats.record_period(1'500, 2'500, -1);
        stats.record_period(2'500, 3'500, 1'000'000);
        stats.add_missed(1);
        const auto json =
            QString::fromStdString("{" + hil::rt::to_json_fields(stats.summary()) + "}");
        QJsonParseError error{};
        const auto doc = QJsonDocument::fromJson(json.toUtf8(), &error);
        QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(json));
        const auto o = doc.object();
        QCOMPARE(o["period_ns"].toInteger(), 1'000'000);
        QCOMPARE(o["periods_run"].toInteger(), 2);
        QCOMPARE(o["missed_periods"].toInteger(), 1);
        QCOMPARE(o["latency_ns"].toObject()["max"].toInteger(), 2'500);
        QCOMPARE(o["latency_ns"].toObject()["mean"].toDouble(), 2'000.0);
        QCOMPARE(o["compute_ns"].toObject()["min"].toInteger(), 2'500);
        QCOMPARE(o["measured_period_ns"].toObject()["count"].toInteger(), 1);
        QVERIFY(o["latency_ns"].toObject().contains("p99_9"));
        QVERIFY(QString::fromStdString(hil::rt::to_text(stats.summary())).contains("1 missed"));
    }
};

QTEST_GUILESS_MAIN(TestTimingStats)
#include "tst_rt_timing_stats.moc"
