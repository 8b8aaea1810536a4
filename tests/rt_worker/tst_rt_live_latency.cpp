// LiveLatency: the loop's wake-up latency readable while it runs, agreeing with TimingStats.
#include <QtTest>
#include <atomic>

#include "daq/latency_histogram.h"
#include "rt_test_config.h"
#include "rt_worker/live_latency.h"
#include "rt_worker/rt_thread.h"

using hil::rt::LatencyHistogram;
using hil::rt::LiveLatency;
using hil::rt::PeriodicThread;

class TestLiveLatency : public QObject {
    Q_OBJECT

  private slots:
    // The same values into both: the same count, min, max, mean and percentiles.
    void agreesWithLatencyHistogram() {
        LiveLatency live;
        LatencyHistogram reference(LiveLatency::kBuckets);
        for (int i = 0; i < 990; ++i) {
            live.record(3'000 + 7 * i);
            reference.record(3'000 + 7 * i);
        }
        for (std::int64_t v : {-5, 450'000, 1'999'999, 2'000'000, 7'500'000}) {
            live.record(v);
            reference.record(v);
        }
        const LiveLatency::Snapshot s = live.snapshot();
        const auto r = reference.summary();
        QCOMPARE(s.count, r.count);
        QCOMPARE(s.min_ns, std::int64_t{0});  // the negative value counts as 0
        QCOMPARE(s.min_ns, r.min_ns);
        QCOMPARE(s.max_ns, r.max_ns);
        QCOMPARE(s.mean_ns, r.mean_ns);
        QCOMPARE(s.overflow, r.overflow_count);
        QCOMPARE(s.overflow, std::uint64_t{2});
        for (double q : {0.5, 0.9, 0.99, 0.995, 0.999, 1.0}) {
            QCOMPARE(s.percentile_ns(q), reference.percentile_ns(q));
        }
        QCOMPARE(s.buckets[3], reference.bucket(3));
        live.reset();
        QCOMPARE(live.snapshot().count, std::uint64_t{0});
        QCOMPARE(live.snapshot().percentile_ns(0.99), std::int64_t{0});
    }

    // Read from this thread while a paced loop writes: the count grows during the run, and after
    // join the live figures equal the statistics the thread kept.
    void readableWhileRunningAndExactAfterJoin() {
        PeriodicThread thread;
        std::atomic<int> steps{0};
        thread.start(test_rt_config(1'000'000), [&](std::uint64_t) { return ++steps < 300; });
        std::uint64_t previous = 0;
        bool seen_mid_run = false;
        while (thread.running()) {
            const std::uint64_t n = thread.live_latency().snapshot().count;
            QVERIFY(n >= previous);
            if (n > 0 && n < 300) seen_mid_run = true;
            previous = n;
            QTest::qSleep(5);
        }
        thread.join();
        QVERIFY(seen_mid_run);
        const LiveLatency::Snapshot s = thread.live_latency().snapshot();
        const auto r = thread.stats().latency().summary();
        QCOMPARE(s.count, std::uint64_t{300});
        QCOMPARE(s.count, r.count);
        QCOMPARE(s.min_ns, r.min_ns);
        QCOMPARE(s.max_ns, r.max_ns);
        QCOMPARE(s.mean_ns, r.mean_ns);
        if (r.p99_ns < static_cast<std::int64_t>(LiveLatency::kBuckets) * LiveLatency::kBucketNs)
            QCOMPARE(s.percentile_ns(0.99), r.p99_ns);

        // A new run starts from zero.
        steps = 0;
        thread.start(test_rt_config(1'000'000), [&](std::uint64_t) { return ++steps < 10; });
        thread.join();
        QCOMPARE(thread.live_latency().snapshot().count, std::uint64_t{10});
    }
};

QTEST_GUILESS_MAIN(TestLiveLatency)
#include "tst_rt_live_latency.moc"
