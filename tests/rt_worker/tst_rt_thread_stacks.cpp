// The default stack of the threads the process did not size itself: 1 MiB from
// limit_default_thread_stack on, so that a locked process does not hold 8 MiB per thread.
#include <sys/mman.h>

#include <QtTest>
#include <atomic>
#include <fstream>
#include <string>
#include <thread>

#include "rt_test_config.h"
#include "rt_worker/rt_thread.h"
#include "rt_worker/thread_stacks.h"

using namespace hil::rt;

namespace {

// VmLck of this process, KiB (-1 if /proc does not say).
long locked_kib() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
        if (line.rfind("VmLck:", 0) == 0) return std::stol(line.substr(6));
    }
    return -1;
}

// VmLck's growth while one new thread is alive, KiB.
long locked_by_a_new_thread_kib() {
    std::atomic<bool> started{false}, done{false};
    const long before = locked_kib();
    std::thread t([&] {
        started = true;
        while (!done) std::this_thread::yield();
    });
    while (!started) std::this_thread::yield();
    const long during = locked_kib();
    done = true;
    t.join();
    return during - before;
}

}  // namespace

class TestThreadStacks : public QObject {
    Q_OBJECT
  private slots:
    void a_thread_created_after_the_limit_has_that_stack() {
        if (!kLockMemoryInTests) QSKIP("sanitizer build: the default stack is left as it is");
        QCOMPARE(QString::fromStdString(limit_default_thread_stack()), QString());
        std::size_t seen = 0;
        std::thread([&] { seen = current_thread_stack_bytes(); }).join();
        QCOMPARE(seen, kDefaultThreadStackBytes);
    }

    void the_rt_thread_still_sizes_its_own_stack() {
        limit_default_thread_stack(64 * 1024);
        std::atomic<std::size_t> seen{0};
        PeriodicThread thread;
        thread.start(test_rt_config(1'000'000), [&](std::uint64_t) {
            seen = current_thread_stack_bytes();
            return false;
        });
        thread.join();
        limit_default_thread_stack();
        QVERIFY2(seen >= PeriodicThread::kStackBytes, qPrintable(QString::number(seen)));
    }

    // The reason for the limit: under mlockall(MCL_FUTURE) a thread's whole stack is locked.
    void a_locked_process_holds_one_mib_per_thread_not_eight() {
        if (!kLockMemoryInTests) QSKIP("sanitizer build: mlockall is a no-op there");
        if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) QSKIP("mlockall refused here");
        QVERIFY(limit_default_thread_stack(8 << 20).empty());
        const long eight = locked_by_a_new_thread_kib();
        QVERIFY(limit_default_thread_stack().empty());
        const long one = locked_by_a_new_thread_kib();
        munlockall();
        QVERIFY2(eight >= 8 * 1024, qPrintable(QString::number(eight)));
        QVERIFY2(one <= 1024 + 256, qPrintable(QString::number(one)));
    }
};

QTEST_GUILESS_MAIN(TestThreadStacks)
#include "tst_rt_thread_stacks.moc"
