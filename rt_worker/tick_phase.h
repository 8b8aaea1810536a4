#pragma once

#include <cstdint>

namespace hil::rt {

// Arithmetic on the phase of periodic events (CLOCK_MONOTONIC ns) within one period, for a node
// that puts its own periodic ticks between its peer's. All values are plain integers; nothing
// here allocates or blocks.

// (t − origin) mod period, in [0, period).
std::int64_t phase_in_period(std::int64_t t_ns, std::int64_t origin_ns,
                             std::int64_t period_ns) noexcept;

// The earliest of several arrivals of a periodic stream, as a phase: the arrival that was
// delayed least tells best where the sender's ticks are. Arrivals are compared modulo the
// period, relative to the first one (a later arrival more than half a period "ahead" counts as
// earlier).
class ArrivalPhase {
  public:
    explicit ArrivalPhase(std::int64_t period_ns) noexcept : period_ns_(period_ns) {}

    void add(std::int64_t arrival_ns) noexcept;
    int count() const noexcept { return count_; }
    // A time at which an arrival fell with the least delay (defined once count() > 0); every
    // earliest_ns() + k·period is such a time.
    std::int64_t earliest_ns() const noexcept { return first_ns_ + earliest_offset_ns_; }

  private:
    std::int64_t period_ns_;
    std::int64_t first_ns_ = 0;
    std::int64_t earliest_offset_ns_ = 0;  // in (−period/2, period/2]
    int count_ = 0;
};

// When to call PeriodicThread::start so that its grid (first deadline = start + startup + one
// period) falls `phase_ns` after `origin_ns` modulo the period, at the earliest moment after
// `now_ns` + `margin_ns`. `startup_ns` is how long start() takes until the grid begins.
std::int64_t start_time_for_phase(std::int64_t now_ns, std::int64_t origin_ns,
                                  std::int64_t phase_ns, std::int64_t period_ns,
                                  std::int64_t startup_ns, std::int64_t margin_ns) noexcept;

}  // namespace hil::rt
