#include "rt_worker/rt_thread.h"

#include <dlfcn.h>
#include <limits.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

#include "rt_worker/memory_lock.h"
#include "rt_worker/monotonic_clock.h"
#include "rt_worker/rt_privileges.h"
#include "rt_worker/sanitizer_build.h"

namespace hil::rt {
namespace {

// Touch the stack the loop will use so that no page fault happens inside a period.
[[gnu::noinline]] void prefault_stack() {
    volatile unsigned char buffer[PeriodicThread::kPrefaultStackBytes];
    for (std::size_t i = 0; i < sizeof buffer; i += 4096) buffer[i] = 0;
}

// glibc carves static TLS and the guard page out of the requested stack size (about 800 KiB of TLS
// under ThreadSanitizer), so ask for that on top of the stack the loop needs, as Rust's std does.
std::size_t stack_bytes_with_tls(const pthread_attr_t* attr) {
    using MinStack = std::size_t (*)(const pthread_attr_t*);
    static const auto min_stack =
        reinterpret_cast<MinStack>(dlsym(RTLD_DEFAULT, "__pthread_get_minstack"));
    return PeriodicThread::kStackBytes + (min_stack ? min_stack(attr) : PTHREAD_STACK_MIN);
}

std::string joined(const std::vector<std::string>& errors) {
    std::string out;
    for (const auto& e : errors) out += (out.empty() ? "" : "; ") + e;
    return out;
}

}  // namespace

PeriodicThread::PeriodicThread(std::size_t histogram_cap_us)
    : histogram_cap_us_(histogram_cap_us), stats_(config_.period_ns, histogram_cap_us) {}

PeriodicThread::~PeriodicThread() {
    stop();
    try {
        join();
    } catch (...) {  // the step's exception has nobody left to receive it
    }
}

void PeriodicThread::start(const RtConfig& config, Step step) {
    if (joinable_)
        throw std::logic_error("PeriodicThread::start: the previous run is not joined yet");
    if (const auto errors = config.validate(); !errors.empty()) {
        throw std::invalid_argument("RtConfig: " + joined(errors));
    }
    if (!step) throw std::invalid_argument("PeriodicThread::start: empty step");

    config_ = config;
    step_ = std::move(step);
    status_ = RtStatus{};
    step_error_ = nullptr;
    stop_requested_.store(false);
    live_periods_.store(0);
    live_missed_.store(0);
    live_latency_.reset();
    first_deadline_ns_.store(0);

    if (!config_.paced) {
        // Free-running is a batch convenience, not real time: an ordinary thread, so that a
        // loop waiting on its recorder never starves it, and no locked memory.
        stats_ = TimingStats(config_.period_ns, histogram_cap_us_);
        running_.store(true);
        int error_number = 0;
        if (!create_thread(false, error_number)) {
            running_.store(false);
            throw std::system_error(error_number, std::generic_category(),
                                    "pthread_create (SCHED_OTHER)");
        }
        status_.reason = "free-running (not paced): an ordinary SCHED_OTHER thread by choice";
        joinable_ = true;
        pthread_setname_np(thread_, "hil-loop");
        return;
    }

    std::string refusal;
    if (config_.lock_memory && kSanitizerBuild) {
        refusal =
            "mlockall not attempted: in a sanitizer build it is a no-op (the sanitizer's shadow "
            "memory cannot be locked); use lock_memory = false there";
    } else if (config_.lock_memory) {
        if (const int error_number = lock_loop_memory(); error_number == 0) {
            status_.memory_locked = true;
        } else {
            refusal = explain_mlockall_refusal(error_number);
        }
    }
    // Allocated after mlockall so that MCL_FUTURE locks it; zero-filled, so already touched.
    stats_ = TimingStats(config_.period_ns, histogram_cap_us_);

    // Always ask for SCHED_FIFO so that a refusal of it is reported too, in the same message.
    int error_number = 0;
    demote_to_other_ = !refusal.empty();  // the loop drops SCHED_FIFO itself if it was granted
    running_.store(true);
    bool fifo = create_thread(true, error_number);
    if (!fifo) {
        if (error_number != EPERM) {
            running_.store(false);
            throw std::system_error(
                error_number, std::generic_category(),
                "pthread_create (SCHED_FIFO, cpu " + std::to_string(config_.cpu) + ")");
        }
        refusal += (refusal.empty() ? "" : "; ") +
                   explain_sched_fifo_refusal(error_number, config_.priority);
        if (!create_thread(false, error_number)) {
            running_.store(false);
            throw std::system_error(error_number, std::generic_category(),
                                    "pthread_create (SCHED_OTHER)");
        }
    } else if (!refusal.empty()) {
        refusal += "; SCHED_FIFO was granted but is not used without locked memory";
    }
    if (!refusal.empty()) {
        if (status_.memory_locked) {
            munlockall();  // no use to an ordinary thread, and MCL_FUTURE under a finite
            status_.memory_locked = false;  // RLIMIT_MEMLOCK can make later allocations fail
            refusal += "; memory unlocked again (munlockall)";
        }
        status_.reason = refusal + "; running as an ordinary SCHED_OTHER thread";
    }
    status_.realtime = fifo && refusal.empty();
    status_.fifo_priority = status_.realtime ? config_.priority : 0;
    joinable_ = true;
    pthread_setname_np(thread_, "hil-rt");
}

bool PeriodicThread::create_thread(bool fifo, int& error_number) {
    pthread_attr_t attr;
    pthread_attr_init(&attr);
    pthread_attr_setstacksize(&attr, stack_bytes_with_tls(&attr));
    pthread_attr_setinheritsched(&attr, PTHREAD_EXPLICIT_SCHED);
    pthread_attr_setschedpolicy(&attr, fifo ? SCHED_FIFO : SCHED_OTHER);
    sched_param param{};
    param.sched_priority = fifo ? config_.priority : 0;
    pthread_attr_setschedparam(&attr, &param);
    if (config_.cpu >= 0) {
        cpu_set_t cpus;
        CPU_ZERO(&cpus);
        CPU_SET(config_.cpu, &cpus);
        pthread_attr_setaffinity_np(&attr, sizeof cpus, &cpus);
    }
    error_number = pthread_create(&thread_, &attr, &PeriodicThread::thread_main, this);
    pthread_attr_destroy(&attr);
    return error_number == 0;
}

void PeriodicThread::stop() noexcept { stop_requested_.store(true, std::memory_order_release); }

void PeriodicThread::join() {
    if (!joinable_) return;
    pthread_join(thread_, nullptr);
    joinable_ = false;
    if (step_error_) std::rethrow_exception(std::exchange(step_error_, nullptr));
}

const TimingStats& PeriodicThread::stats() const {
    if (running()) throw std::logic_error("PeriodicThread::stats: the loop is still running");
    return stats_;
}

void* PeriodicThread::thread_main(void* self) {
    static_cast<PeriodicThread*>(self)->run_loop();
    return nullptr;
}

void PeriodicThread::run_loop() noexcept {
    prefault_stack();
    if (demote_to_other_) {
        sched_param param{};
        pthread_setschedparam(pthread_self(), SCHED_OTHER, &param);
    }
    const std::int64_t period_ns = config_.period_ns;
    const bool paced = config_.paced;
    std::int64_t deadline_ns = monotonic_now_ns() + (paced ? period_ns : 0);
    first_deadline_ns_.store(deadline_ns, std::memory_order_release);
    std::int64_t previous_start_ns = -1;
    std::uint64_t period_index = 0;
    try {
        while (!stop_requested_.load(std::memory_order_acquire)) {
            if (paced) {
                const timespec wake = to_timespec(deadline_ns);
                while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &wake, nullptr) == EINTR) {
                }
            }
            const bool counted = !uncounted_ || !uncounted_->load(std::memory_order_relaxed);
            const std::int64_t start_ns = monotonic_now_ns();
            const bool more = step_(period_index);
            const std::int64_t end_ns = monotonic_now_ns();
            if (counted) {
                stats_.record_period(start_ns - deadline_ns, end_ns - start_ns,
                                     previous_start_ns < 0 ? -1 : start_ns - previous_start_ns);
                live_latency_.record(start_ns - deadline_ns);
                live_periods_.store(stats_.periods_run(), std::memory_order_relaxed);
            }
            previous_start_ns = counted ? start_ns : -1;  // no period measured across a pause
            if (!more) break;
            ++period_index;
            if (!paced) {
                deadline_ns = end_ns;
                continue;
            }
            deadline_ns += period_ns;
            if (deadline_ns <= end_ns) {  // passed deadlines: count and skip them, never replay
                const auto missed =
                    static_cast<std::uint64_t>((end_ns - deadline_ns) / period_ns) + 1;
                deadline_ns += static_cast<std::int64_t>(missed) * period_ns;
                period_index += missed;
                if (counted) {
                    stats_.add_missed(missed);
                    live_missed_.store(stats_.missed_periods(), std::memory_order_relaxed);
                }
            }
        }
    } catch (...) {
        step_error_ = std::current_exception();
    }
    running_.store(false, std::memory_order_release);
}

}  // namespace hil::rt
