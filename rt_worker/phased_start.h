#pragma once

#include <atomic>
#include <cstdint>

#include "rt_worker/rt_config.h"
#include "rt_worker/rt_status.h"
#include "rt_worker/rt_thread.h"

namespace hil::rt {

// How start_in_phase went.
struct PhasedStartResult {
    RtStatus status;            // what the thread got, memory locking included
    std::int64_t phase_ns = 0;  // where its grid fell: (first deadline − origin) mod period
    int attempts = 0;           // thread starts it took (each one after the first: a restart)
};

// Starts `thread` with `step` so that its grid (period k at first_deadline + k·period) falls
// `phase_ns` after `origin_ns` modulo the period, within ±tolerance_ns. PeriodicThread::start
// takes a variable time before its grid begins (thread creation, stack pre-fault and, above
// all, mlockall, which takes milliseconds in a Qt process), so this locks memory itself once,
// first (when rt.lock_memory; outside sanitizer builds), then starts the thread without
// locking again at the moment its measured start-up says, and restarts it (at most
// max_attempts starts in all) while the grid misses the tolerance. A start being undone
// never runs `step`. Blocks the calling thread (sleeps), not for use inside a real-time loop.
// If memory cannot be locked the thread is started with rt.lock_memory as given, so the
// refusal is handled and reported by PeriodicThread (and the phase costs what it costs).
// Throws like PeriodicThread::start.
PhasedStartResult start_in_phase(PeriodicThread& thread, const RtConfig& rt,
                                 const PeriodicThread::Step& step, std::int64_t origin_ns,
                                 std::int64_t phase_ns, std::int64_t tolerance_ns,
                                 int max_attempts = 4);

}  // namespace hil::rt
