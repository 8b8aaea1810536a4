// RunEngine's live view for a GUI: latency and missed deadlines readable while the loop runs, and
// a paused free-running loop that sleeps instead of spinning a core.
#include <sys/resource.h>

#include <QtTest>

#include "core/run_config.h"
#include "rt_test_config.h"
#include "rt_worker/run_engine.h"

using hil::rt::EngineOptions;
using hil::rt::RunEngine;

namespace {

double cpu_seconds() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

EngineOptions options(bool paced) {
    EngineOptions o;
    o.rt = test_rt_config(1'000'000);
    o.rt.paced = paced;
    o.periods = 0;  // until stopped
    o.live_ring_capacity = 1 << 12;
    return o;
}

}  // namespace

class TestEngineLive : public QObject {
    Q_OBJECT

  private slots:
    void latencyIsReadableWhileRunning() {
        RunEngine engine(hil::make_setup(hil::SimConfig{}), options(true));
        engine.start();
        QVERIFY(QTest::qWaitFor([&] { return engine.live_latency().count() >= 50; }, 5000));
        QVERIFY(engine.running());
        const auto live = engine.live_latency().snapshot();
        QVERIFY(live.count >= 50);
        QVERIFY(live.max_ns >= live.min_ns);
        QVERIFY(engine.missed_periods() <= engine.periods_done());
        engine.request_stop();
        const auto result = engine.wait();
        QCOMPARE(engine.live_latency().snapshot().count, result.timing.latency.count);
        QCOMPARE(engine.live_latency().snapshot().max_ns, result.timing.latency.max_ns);
        QCOMPARE(engine.missed_periods(), result.timing.missed_periods);
    }

    // Without a sleep a paused free-running loop spins at 100 % of a core.
    void pausedFreeRunningLoopSleeps() {
        RunEngine engine(hil::make_setup(hil::SimConfig{}), options(false));
        engine.pause();
        engine.start();
        QTest::qWait(50);
        const double before = cpu_seconds();
        QTest::qWait(400);
        const double used = cpu_seconds() - before;
        QCOMPARE(engine.periods_done(), std::uint64_t{0});  // paused from the start: no step
        QVERIFY2(used < 0.15, qPrintable(QString("%1 s of CPU in 0.4 s while paused").arg(used)));
        engine.resume();
        QVERIFY(QTest::qWaitFor([&] { return engine.periods_done() > 1000; }, 5000));
        engine.request_stop();
        engine.wait();
    }
};

QTEST_GUILESS_MAIN(TestEngineLive)
#include "tst_rt_engine_live.moc"
