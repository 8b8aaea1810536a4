#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hil::rt {

// How the periodic thread is scheduled. validate() names every field that is out of range.
struct RtConfig {
    static constexpr std::int64_t kMinPeriodNs = 100'000;
    static constexpr std::int64_t kMaxPeriodNs = 10'000'000;
    static constexpr int kMinPriority = 1;
    static constexpr int kMaxPriority = 99;

    std::int64_t period_ns = 1'000'000;  // [kMinPeriodNs, kMaxPeriodNs]
    int priority = 80;                   // SCHED_FIFO priority [1, 99]
    int cpu = -1;                        // -1 = no affinity, else a CPU index of this machine
    bool paced = true;        // false = free-running: same loop, no sleeping, SCHED_OTHER
    bool lock_memory = true;  // lock_loop_memory() (memory_lock.h) before starting

    // One message per bad field ("period_ns = 50000 is out of range [100000, 10000000]").
    // Empty when the configuration is valid.
    std::vector<std::string> validate() const;
};

}  // namespace hil::rt
