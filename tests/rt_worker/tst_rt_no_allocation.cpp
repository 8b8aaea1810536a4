// Proves the running loop allocates nothing: this binary replaces the global operator new/delete
// (and, outside sanitizer builds, malloc and friends) with versions that count calls made on the
// RT thread while a measurement window is open. The RT thread marks itself with a thread_local
// flag from inside its step, so everything it does afterwards — the loop, the ring push, the
// mailbox poll, the statistics — is counted.
#include <QtTest>
#include <atomic>
#include <cstdlib>
#include <new>
#include <thread>

#include "rt_test_config.h"
#include "rt_worker/mailbox.h"
#include "rt_worker/rt_thread.h"
#include "rt_worker/sample_ring.h"

#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
#define HIL_COUNT_MALLOC 0  // the sanitizers own malloc
#else
#define HIL_COUNT_MALLOC 1
#endif

namespace {

std::atomic<bool> g_window{false};
std::atomic<std::uint64_t> g_rt_allocations{0};
thread_local bool t_is_rt_thread = false;

inline void note_allocation() noexcept {
    if (t_is_rt_thread && g_window.load(std::memory_order_relaxed)) {
        g_rt_allocations.fetch_add(1, std::memory_order_relaxed);
    }
}

}  // namespace

#if HIL_COUNT_MALLOC
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t n) {
    note_allocation();
    return __libc_malloc(n);
}
void* calloc(std::size_t count, std::size_t n) {
    note_allocation();
    return __libc_calloc(count, n);
}
void* realloc(void* p, std::size_t n) {
    note_allocation();
    return __libc_realloc(p, n);
}
void* memalign(std::size_t alignment, std::size_t n) {
    note_allocation();
    return __libc_memalign(alignment, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) { return memalign(alignment, n); }
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
    void* p = memalign(alignment, n);
    if (!p) return ENOMEM;
    *out = p;
    return 0;
}
void free(void* p) {
    if (p) note_allocation();
    __libc_free(p);
}
}
#endif

namespace {
void* counted_new(std::size_t n) {
    note_allocation();
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void* counted_new_aligned(std::size_t n, std::align_val_t a) {
    note_allocation();
    void* p = nullptr;
    if (posix_memalign(&p, static_cast<std::size_t>(a), n ? n : 1) == 0) return p;
    throw std::bad_alloc();
}
void counted_delete(void* p) noexcept {
    if (p) note_allocation();
    std::free(p);
}
}  // namespace

void* operator new(std::size_t n) { return counted_new(n); }
void* operator new[](std::size_t n) { return counted_new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
    try {
        return counted_new(n);
    } catch (...) {
        return nullptr;
    }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
    try {
        return counted_new(n);
    } catch (...) {
        return nullptr;
    }
}
void* operator new(std::size_t n, std::align_val_t a) { return counted_new_aligned(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return counted_new_aligned(n, a); }
void operator delete(void* p) noexcept { counted_delete(p); }
void operator delete[](void* p) noexcept { counted_delete(p); }
void operator delete(void* p, std::size_t) noexcept { counted_delete(p); }
void operator delete[](void* p, std::size_t) noexcept { counted_delete(p); }
void operator delete(void* p, std::align_val_t) noexcept { counted_delete(p); }
void operator delete[](void* p, std::align_val_t) noexcept { counted_delete(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { counted_delete(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { counted_delete(p); }

namespace {

struct Gains {
    double k_p = 25, k_i = 265, k_d = 2;
};

void* volatile g_keep = nullptr;  // so that the control allocation cannot be optimised away

struct WindowResult {
    std::uint64_t allocations = 0;
    std::uint64_t steps_in_window = 0;
    std::uint64_t polls_in_window = 0;
};

// Runs the loop with a ring producer and a mailbox reader, opens the window for 300 ms while the
// main thread posts gains and a consumer drains the ring. allocate_at_step >= 0 makes that one
// step allocate: the control that shows the counter can fail.
WindowResult run_window(long allocate_at_step) {
    hil::rt::SampleRing ring(4096);
    hil::rt::Mailbox<Gains> gains;
    std::atomic<std::uint64_t> polls{0};
    std::atomic<bool> consumer_stop{false};
    std::thread consumer([&] {
        hil::Sample s;
        while (!consumer_stop.load()) {
            while (ring.pop(s)) {
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
    });

    hil::rt::PeriodicThread thread;
    Gains current;
    std::atomic<long> window_step{-1};
    thread.start(test_rt_config(), [&](std::uint64_t i) {
        t_is_rt_thread = true;
        if (gains.poll(current)) polls.fetch_add(1, std::memory_order_relaxed);
        hil::Sample s;
        s.t_s = static_cast<double>(i) * 1e-3;
        s.u_a = current.k_p * 1e-4;
        ring.push(s);
        if (g_window.load(std::memory_order_relaxed) && allocate_at_step >= 0 &&
            window_step.fetch_add(1) + 1 == allocate_at_step) {
            g_keep = ::operator new(64);
        }
        return true;
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // warm up outside the window

    g_rt_allocations.store(0);
    const std::uint64_t steps_before = thread.periods_run();
    const std::uint64_t polls_before = polls.load();
    g_window.store(true);
    window_step.store(-1);
    for (int k = 0; k < 150; ++k) {
        Gains g;
        g.k_p = 25.0 + k;
        gains.post(g);
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    g_window.store(false);
    WindowResult r;
    r.allocations = g_rt_allocations.load();
    r.steps_in_window = thread.periods_run() - steps_before;
    r.polls_in_window = polls.load() - polls_before;

    thread.stop();
    thread.join();
    consumer_stop.store(true);
    consumer.join();
    ::operator delete(g_keep);
    g_keep = nullptr;
    return r;
}

}  // namespace

class TestNoAllocation : public QObject {
    Q_OBJECT

  private slots:
    void counterSeesAnAllocationOnTheRtThread() {
        const auto r = run_window(10);
        QVERIFY(r.steps_in_window > 10);
        QVERIFY2(r.allocations >= 1, "the control allocation was not counted: the test is blind");
    }

    void counterIgnoresOtherThreads() {
        t_is_rt_thread = false;
        g_rt_allocations.store(0);
        g_window.store(true);
        void* volatile p = ::operator new(128);
        g_window.store(false);
        ::operator delete(p);
        QCOMPARE(g_rt_allocations.load(), std::uint64_t{0});
    }

    void mallocIsCountedToo() {
#if HIL_COUNT_MALLOC
        t_is_rt_thread = true;
        g_rt_allocations.store(0);
        g_window.store(true);
        void* volatile p = std::malloc(40);
        g_window.store(false);
        t_is_rt_thread = false;
        std::free(p);
        QCOMPARE(g_rt_allocations.load(), std::uint64_t{1});
#else
        QSKIP("sanitizer build: malloc belongs to the sanitizer, only operator new is counted");
#endif
    }

    void runningLoopAllocatesNothing() {
        const auto r = run_window(-1);
        qInfo(
            "%llu steps and %llu mailbox polls in the window, %llu allocator calls on the RT "
            "thread "
            "(malloc counted: %s)",
            static_cast<unsigned long long>(r.steps_in_window),
            static_cast<unsigned long long>(r.polls_in_window),
            static_cast<unsigned long long>(r.allocations),
            HIL_COUNT_MALLOC ? "yes" : "no, sanitizer build");
        QVERIFY2(r.steps_in_window >= 100, "the loop must actually run inside the window");
        QVERIFY2(r.polls_in_window >= 10, "the mailbox must deliver gains inside the window");
        QCOMPARE(r.allocations, std::uint64_t{0});
    }
};

QTEST_GUILESS_MAIN(TestNoAllocation)
#include "tst_rt_no_allocation.moc"
