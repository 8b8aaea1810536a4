#pragma once

#include <pthread.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>

#include "rt_worker/live_latency.h"
#include "rt_worker/rt_config.h"
#include "rt_worker/rt_status.h"
#include "rt_worker/timing_stats.h"

namespace hil::rt {

// One periodic thread, the only place the project sleeps on a real-time deadline.
//
// start() locks memory (lock_loop_memory(), memory_lock.h), allocates the timing statistics and
// creates a thread with PTHREAD_EXPLICIT_SCHED, SCHED_FIFO at config.priority and the optional
// CPU affinity. If either privilege is refused the reason is put, once, into status() and the
// thread runs as an ordinary SCHED_OTHER thread ("not real-time"). The thread pre-faults its stack,
// then calls step(period_index) once per period, waking with clock_nanosleep(CLOCK_MONOTONIC,
// TIMER_ABSTIME) on a fixed grid start + k·period_ns.
//
// period_index is k, the slot on that grid (t = k·period_ns after the start). When a step ends
// after the next deadline has passed, every passed deadline is counted as missed and skipped:
// the next deadline is the first grid point after now, so missed periods are never replayed in a
// burst and period_index jumps by the number skipped. Free-running (paced = false) runs the same
// loop without sleeping; then period_index counts steps and nothing is missed.
//
// The loop itself does not allocate, lock, throw or do I/O; step must not either. step returns
// false to end the run. An exception escaping step ends the run and is rethrown by join().
class PeriodicThread {
  public:
    using Step = std::function<bool(std::uint64_t period_index)>;

    static constexpr std::size_t kStackBytes = 1024 * 1024;  // usable stack, on top of TLS
    static constexpr std::size_t kPrefaultStackBytes = 256 * 1024;

    explicit PeriodicThread(std::size_t histogram_cap_us = TimingStats::kDefaultCapUs);
    ~PeriodicThread();  // stops and joins
    PeriodicThread(const PeriodicThread&) = delete;
    PeriodicThread& operator=(const PeriodicThread&) = delete;

    // Throws std::invalid_argument listing every invalid field, std::logic_error if a run is
    // still joinable, std::system_error if no thread at all could be created.
    void start(const RtConfig& config, Step step);
    void stop() noexcept;  // asks the loop to end after the current period; does not wait
    void join();           // waits for the loop to end; rethrows an exception from step
    // Before start(): while *flag is true (a paused run) the periods are not counted in the
    // timing statistics, the live latency or the missed deadlines. Null: every period counts.
    void set_uncounted_flag(const std::atomic<bool>* flag) noexcept { uncounted_ = flag; }

    bool running() const noexcept { return running_.load(std::memory_order_acquire); }
    const RtStatus& status() const noexcept { return status_; }  // set by start()
    const RtConfig& config() const noexcept { return config_; }

    // Live counters, safe to read from any thread while the loop runs.
    std::uint64_t periods_run() const noexcept {
        return live_periods_.load(std::memory_order_relaxed);
    }
    std::uint64_t missed_periods() const noexcept {
        return live_missed_.load(std::memory_order_relaxed);
    }

    // The wake-up latency so far, readable while the loop runs (a GUI's status panel).
    const LiveLatency& live_latency() const noexcept { return live_latency_; }

    // CLOCK_MONOTONIC time of the deadline of period_index 0: period k is scheduled at
    // first_deadline_ns() + k·period_ns. 0 until the loop has started; set before the first step.
    std::int64_t first_deadline_ns() const noexcept {
        return first_deadline_ns_.load(std::memory_order_acquire);
    }

    // The full statistics. Only after join(): the loop writes them without synchronisation.
    const TimingStats& stats() const;
    TimingSummary summary() const { return stats().summary(); }

  private:
    static void* thread_main(void* self);
    void run_loop() noexcept;
    bool create_thread(bool fifo, int& error_number);

    std::size_t histogram_cap_us_;
    RtConfig config_;
    RtStatus status_;
    Step step_;
    TimingStats stats_;
    pthread_t thread_{};
    bool joinable_ = false;
    bool demote_to_other_ = false;
    const std::atomic<bool>* uncounted_ = nullptr;
    std::atomic<bool> stop_requested_{false};
    std::atomic<bool> running_{false};
    std::atomic<std::uint64_t> live_periods_{0};
    std::atomic<std::uint64_t> live_missed_{0};
    std::atomic<std::int64_t> first_deadline_ns_{0};
    LiveLatency live_latency_;
    std::exception_ptr step_error_;
};

}  // namespace hil::rt
