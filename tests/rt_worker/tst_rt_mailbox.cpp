#include <QtTest>
#include <array>
#include <atomic>
#include <thread>

#include "rt_worker/mailbox.h"

using hil::rt::Mailbox;

namespace {

// Every field equals the same counter: a torn read shows up as unequal fields.
struct Pattern {
    std::array<std::uint64_t, 16> field{};
    double as_double = 0.0;
};

Pattern pattern(std::uint64_t n) {
    Pattern p;
    p.field.fill(n);
    p.as_double = static_cast<double>(n);
    return p;
}

bool is_whole(const Pattern& p) {
    for (auto f : p.field) {
        if (f != p.field[0]) return false;
    }
    return p.as_double == static_cast<double>(p.field[0]);
}

}  // namespace

class TestMailbox : public QObject {
    Q_OBJECT

  private slots:
    void pollSeesOnlyFreshValues() {
        Mailbox<Pattern> box;
        Pattern out = pattern(77);
        QVERIFY(!box.poll(out));
        QCOMPARE(out.field[0], std::uint64_t{77});  // untouched when nothing is new
        box.post(pattern(1));
        QVERIFY(box.poll(out));
        QCOMPARE(out.field[0], std::uint64_t{1});
        QVERIFY(!box.poll(out));
        box.post(pattern(2));
        box.post(pattern(3));
        box.post(pattern(4));
        QVERIFY(box.poll(out));
        QCOMPARE(out.field[0], std::uint64_t{4});  // the newest wins
        QVERIFY(is_whole(out));
        QVERIFY(!box.poll(out));
    }

    void initialValueIsNotFresh() {
        Mailbox<Pattern> box(pattern(9));
        Pattern out;
        QVERIFY(!box.poll(out));
        box.post(pattern(10));
        QVERIFY(box.poll(out));
        QCOMPARE(out.field[5], std::uint64_t{10});
    }

    // One writer posts at least 200k patterns as fast as it can (and keeps going until the reader
    // has caught 1000 of them, so the two really overlap); the reader polls concurrently and every
    // value it gets must be whole and newer than the previous one. Run under TSan too.
    void neverTearsUnderConcurrentPosts() {
        constexpr std::uint64_t kPosts = 200'000;
        constexpr std::uint64_t kOverlap = 1'000;
        Mailbox<Pattern> box;
        std::atomic<bool> writer_done{false};
        std::atomic<std::uint64_t> seen_live{0};
        std::uint64_t torn = 0, went_back = 0, seen = 0, last = 0;
        std::thread reader([&] {
            Pattern out;
            for (;;) {
                const bool done = writer_done.load(std::memory_order_acquire);
                if (box.poll(out)) {
                    ++seen;
                    seen_live.store(seen, std::memory_order_relaxed);
                    if (!is_whole(out)) ++torn;
                    if (out.field[0] <= last) ++went_back;
                    last = out.field[0];
                } else if (done) {
                    break;
                }
            }
        });
        std::uint64_t posted = 0;
        while (posted < kPosts || seen_live.load(std::memory_order_relaxed) < kOverlap) {
            box.post(pattern(++posted));
        }
        writer_done.store(true, std::memory_order_release);
        reader.join();

        QCOMPARE(torn, std::uint64_t{0});
        QCOMPARE(went_back, std::uint64_t{0});
        QCOMPARE(last, posted);  // the final post is always delivered
        QVERIFY(seen >= kOverlap);
        qInfo("reader saw %llu of %llu posts", static_cast<unsigned long long>(seen),
              static_cast<unsigned long long>(posted));
    }
};

QTEST_GUILESS_MAIN(TestMailbox)
#include "tst_rt_mailbox.moc"
