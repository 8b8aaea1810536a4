#include <QtTest>
#include <atomic>
#include <thread>

#include "rt_worker/sample_ring.h"
#include "rt_worker/sequence_checker.h"

using hil::Sample;
using hil::rt::SampleRing;
using hil::rt::SequenceChecker;

class TestSampleRing : public QObject {
    Q_OBJECT

  private slots:
    void wrapAroundKeepsOrderAndContent_data() {
        QTest::addColumn<int>("capacity");
        QTest::addColumn<int>("chunk");
        QTest::newRow("capacity 1, chunk 1") << 1 << 1;
        QTest::newRow("capacity 2, chunk 1") << 2 << 1;
        QTest::newRow("capacity 3, chunk 2") << 3 << 2;
        QTest::newRow("capacity 7, chunk 5") << 7 << 5;
        QTest::newRow("capacity 64, chunk 63") << 64 << 63;
        QTest::newRow("capacity 1000, chunk 333") << 1000 << 333;
    }
    void wrapAroundKeepsOrderAndContent() {
        QFETCH(int, capacity);
        QFETCH(int, chunk);
        SampleRing ring(static_cast<std::size_t>(capacity));
        QCOMPARE(ring.capacity(), static_cast<std::size_t>(capacity));
        const int total = 7 * capacity + 5;  // the indices wrap several times, at odd offsets
        int pushed = 0;
        int popped = 0;
        while (popped < total) {
            for (int i = 0; i < chunk && pushed < total; ++i, ++pushed) {
                Sample s;
                s.t_s = pushed * 0.001;
                s.theta_rad = -pushed;
                s.sequence = 999'999;  // must be overwritten by the ring
                QVERIFY(ring.push(s));
            }
            Sample out;
            while (ring.pop(out)) {
                QCOMPARE(out.sequence, static_cast<std::uint64_t>(popped));
                QCOMPARE(out.t_s, popped * 0.001);
                QCOMPARE(out.theta_rad, static_cast<double>(-popped));
                ++popped;
            }
            QCOMPARE(popped, pushed);
        }
        QCOMPARE(ring.overruns(), std::uint64_t{0});
        QCOMPARE(ring.produced(), static_cast<std::uint64_t>(total));
    }

    void fullRingCountsOverrunsAndCheckerSeesTheExactGap() {
        SampleRing ring(8);
        int accepted = 0;
        for (int i = 0; i < 20; ++i) accepted += ring.push(Sample{}) ? 1 : 0;
        QCOMPARE(accepted, 8);
        QCOMPARE(ring.overruns(), std::uint64_t{12});
        QCOMPARE(ring.write_available(), std::size_t{0});

        SequenceChecker checker;
        Sample out;
        while (ring.pop(out)) checker.feed(out);
        QVERIFY(checker.continuous());  // 0..7 arrived; the drop is not visible yet
        for (int i = 0; i < 5; ++i) QVERIFY(ring.push(Sample{}));
        QVERIFY(ring.pop(out));
        QCOMPARE(out.sequence, std::uint64_t{20});  // sequences 8..19 were dropped
        checker.feed(out);
        while (ring.pop(out)) checker.feed(out);

        QCOMPARE(checker.received(), std::uint64_t{13});
        QCOMPARE(checker.lost(), std::uint64_t{12});
        QCOMPARE(checker.gaps(), std::uint64_t{1});
        QVERIFY(!checker.continuous());
        QCOMPARE(QString::fromStdString(checker.text()), QString("13 rows, 12 lost in 1 gap"));
        checker.finish(ring.produced());
        QCOMPARE(checker.lost(), std::uint64_t{12});  // nothing lost at the tail
    }

    void checkerCountsTailLossAndDisorder() {
        SequenceChecker checker;
        for (std::uint64_t s : {0, 1, 2, 5, 6, 6, 9}) checker.feed(s);
        QCOMPARE(checker.lost(), std::uint64_t{4});  // 3, 4, 7, 8
        QCOMPARE(checker.gaps(), std::uint64_t{2});
        QCOMPARE(checker.out_of_order(), std::uint64_t{1});
        checker.finish(12);  // 10, 11 never arrived
        QCOMPARE(checker.lost(), std::uint64_t{6});
        QCOMPARE(checker.gaps(), std::uint64_t{3});
        QVERIFY(!checker.continuous());

        SequenceChecker clean;
        for (std::uint64_t s = 0; s < 100; ++s) clean.feed(s);
        clean.finish(100);
        QVERIFY(clean.continuous());
        QCOMPARE(QString::fromStdString(clean.text()), QString("100 rows, continuous"));

        SequenceChecker head_lost;
        head_lost.feed(3);  // 0, 1, 2 were dropped before the first pop
        QCOMPARE(head_lost.lost(), std::uint64_t{3});
    }

    // Producer and consumer on two threads: whatever the interleaving, every stamped sequence is
    // either received in order or counted as an overrun, and the checker's loss equals the ring's.
    void concurrentStreamAccountsForEverySample() {
        constexpr std::uint64_t kTotal = 200'000;
        SampleRing ring(256);
        std::atomic<bool> done{false};
        SequenceChecker checker;
        std::uint64_t bad_payload = 0;
        std::thread consumer([&] {
            Sample out;
            for (;;) {
                const bool finished = done.load(std::memory_order_acquire);
                bool any = false;
                while (ring.pop(out)) {
                    any = true;
                    if (out.t_s != static_cast<double>(out.sequence)) ++bad_payload;
                    checker.feed(out);
                }
                if (finished && !any) break;
            }
        });
        for (std::uint64_t i = 0; i < kTotal; ++i) {
            Sample s;
            s.t_s = static_cast<double>(i);  // the producer's own count, to check the stamp
            ring.push(s);
            if (i % 64 == 0) std::this_thread::yield();
        }
        done.store(true, std::memory_order_release);
        consumer.join();
        checker.finish(ring.produced());

        QCOMPARE(bad_payload, std::uint64_t{0});
        QCOMPARE(checker.out_of_order(), std::uint64_t{0});
        QCOMPARE(checker.received() + checker.lost(), kTotal);
        QCOMPARE(checker.lost(), ring.overruns());
        QVERIFY(checker.received() > 0);
    }

    void zeroCapacityIsRefused() { QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SampleRing(0)); }
};

QTEST_GUILESS_MAIN(TestSampleRing)
#include "tst_rt_sample_ring.moc"
