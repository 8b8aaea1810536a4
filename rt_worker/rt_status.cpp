#include "rt_worker/rt_status.h"

#include <ostream>

namespace hil::rt {

std::string RtStatus::text() const {
    std::string out = realtime ? "real-time: " : "not real-time: ";
    out += realtime ? "SCHED_FIFO priority " + std::to_string(fifo_priority) : "SCHED_OTHER";
    out += memory_locked ? ", memory locked" : ", memory not locked";
    if (!reason.empty()) {
        out += ": ";
        out += reason;
    }
    return out;
}

std::ostream& operator<<(std::ostream& os, const RtStatus& status) { return os << status.text(); }

}  // namespace hil::rt
