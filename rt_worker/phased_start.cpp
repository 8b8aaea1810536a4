#include "rt_worker/phased_start.h"

#include <cerrno>
#include <ctime>
#include <memory>

#include "rt_worker/memory_lock.h"
#include "rt_worker/monotonic_clock.h"
#include "rt_worker/sanitizer_build.h"
#include "rt_worker/tick_phase.h"

namespace hil::rt {

namespace {

// start() until the grid begins, as measured on the development machine: the first start in a
// process (its statistics' memory faulted in, locked) ~1.5 ms, a restart ~0.3 ms.
constexpr std::int64_t kFirstStartupGuessNs = 1'500'000;
constexpr std::int64_t kRestartGuessNs = 300'000;
constexpr std::int64_t kMarginNs = 200'000;

void sleep_until(std::int64_t t_ns) {
    const timespec wake = to_timespec(t_ns);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &wake, nullptr) == EINTR) {
    }
}

std::int64_t distance(std::int64_t a, std::int64_t b, std::int64_t period_ns) {
    const std::int64_t d = phase_in_period(a, b, period_ns);
    return d > period_ns / 2 ? period_ns - d : d;
}

}  // namespace

PhasedStartResult start_in_phase(PeriodicThread& thread, const RtConfig& rt,
                                 const PeriodicThread::Step& step, std::int64_t origin_ns,
                                 std::int64_t phase_ns, std::int64_t tolerance_ns,
                                 int max_attempts) {
    const std::int64_t period_ns = rt.period_ns;
    RtConfig config = rt;
    bool locked_here = false;
    if (rt.lock_memory && !kSanitizerBuild && lock_loop_memory() == 0) {
        locked_here = true;
        config.lock_memory = false;  // done; a second mlockall would only cost time
    }
    // The step of an attempt being undone must not run: each attempt gets its own gate.
    auto abandon = std::make_shared<std::atomic<bool>>(false);
    PhasedStartResult result;
    std::int64_t startup_ns = kFirstStartupGuessNs;
    for (;;) {
        ++result.attempts;
        const std::int64_t at = start_time_for_phase(monotonic_now_ns(), origin_ns, phase_ns,
                                                     period_ns, startup_ns, kMarginNs);
        sleep_until(at);
        const std::int64_t called_ns = monotonic_now_ns();
        thread.start(config,
                     [abandon, step](std::uint64_t k) { return !abandon->load() && step(k); });
        while (thread.first_deadline_ns() == 0 && thread.running()) {
            sleep_until(monotonic_now_ns() + 20'000);
        }
        const std::int64_t first_deadline_ns = thread.first_deadline_ns();
        result.phase_ns = phase_in_period(first_deadline_ns, origin_ns, period_ns);
        const bool close =
            distance(first_deadline_ns, origin_ns + phase_ns, period_ns) <= tolerance_ns;
        if (close || result.attempts >= max_attempts || first_deadline_ns == 0) break;
        abandon->store(true);
        thread.stop();
        thread.join();
        abandon = std::make_shared<std::atomic<bool>>(false);
        // A restart is quicker than the first start (its memory is already there): guess that
        // after the first attempt, then go by the restarts measured.
        startup_ns =
            result.attempts == 1 ? kRestartGuessNs : first_deadline_ns - period_ns - called_ns;
    }
    result.status = thread.status();
    if (locked_here) result.status.memory_locked = true;
    return result;
}

}  // namespace hil::rt
