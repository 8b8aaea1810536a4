#pragma once

#include "rt_worker/rt_config.h"

// The sanitizers intercept mlockall and make it a no-op (their shadow memory cannot be locked), and
// PeriodicThread then reports "not real-time"; so the worker tests do not ask for locked memory in
// a sanitizer build.
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
inline constexpr bool kLockMemoryInTests = false;
#else
inline constexpr bool kLockMemoryInTests = true;
#endif

inline hil::rt::RtConfig test_rt_config(std::int64_t period_ns = 1'000'000) {
    hil::rt::RtConfig c;
    c.period_ns = period_ns;
    c.lock_memory = kLockMemoryInTests;
    return c;
}
