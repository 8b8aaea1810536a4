#pragma once

#include <atomic>
#include <cstdint>

namespace hil::daq {

// An event counter written by one thread (the real-time loop) and readable from any other
// (GUI, report) without a lock and without a data race. The writer does a relaxed load and
// store, which compiles to plain moves: no locked instruction on the hot path. Only one thread
// may call add(); reset() from another thread may lose the increments of that instant.
// Copying copies the current value (so structures holding counters stay copyable).
class RelaxedCounter {
  public:
    RelaxedCounter() noexcept = default;
    RelaxedCounter(const RelaxedCounter& other) noexcept : value_(other.value()) {}
    RelaxedCounter& operator=(const RelaxedCounter& other) noexcept {
        value_.store(other.value(), std::memory_order_relaxed);
        return *this;
    }

    void add(std::uint64_t n = 1) noexcept {
        value_.store(value_.load(std::memory_order_relaxed) + n, std::memory_order_relaxed);
    }
    std::uint64_t value() const noexcept { return value_.load(std::memory_order_relaxed); }
    void reset() noexcept { value_.store(0, std::memory_order_relaxed); }

  private:
    static_assert(std::atomic<std::uint64_t>::is_always_lock_free);
    std::atomic<std::uint64_t> value_{0};
};

}  // namespace hil::daq
