#pragma once

#include <iosfwd>
#include <string>

namespace hil::rt {

// What the periodic thread actually got. `realtime` is true only when it runs SCHED_FIFO at the
// requested priority with memory locked (or locking not requested). Otherwise it runs as an
// ordinary SCHED_OTHER thread and `reason` says, once, what was refused, the errno, what is
// missing and how to grant it.
struct RtStatus {
    bool realtime = false;
    bool memory_locked = false;
    std::string reason;     // empty when nothing was refused
    int fifo_priority = 0;  // the SCHED_FIFO priority in force, 0 when SCHED_OTHER

    // "real-time: SCHED_FIFO priority 80, memory locked" or
    // "not real-time: SCHED_OTHER, memory not locked: <reason>".
    std::string text() const;
};

std::ostream& operator<<(std::ostream& os, const RtStatus& status);

}  // namespace hil::rt
