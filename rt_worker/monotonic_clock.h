#pragma once

#include <cstdint>
#include <ctime>

namespace hil::rt {

inline constexpr std::int64_t kNsPerSecond = 1'000'000'000;

// CLOCK_MONOTONIC in nanoseconds. No allocation, no locks: safe inside the RT loop.
inline std::int64_t monotonic_now_ns() noexcept {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<std::int64_t>(ts.tv_sec) * kNsPerSecond + ts.tv_nsec;
}

// The same clock in seconds, for durations outside the loop (benchmarks, progress, ETA).
inline double monotonic_seconds() noexcept {
    return static_cast<double>(monotonic_now_ns()) * 1e-9;
}

inline timespec to_timespec(std::int64_t t_ns) noexcept {
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(t_ns / kNsPerSecond);
    ts.tv_nsec = static_cast<long>(t_ns % kNsPerSecond);
    return ts;
}

}  // namespace hil::rt
