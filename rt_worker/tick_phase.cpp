#include "rt_worker/tick_phase.h"

namespace hil::rt {

std::int64_t phase_in_period(std::int64_t t_ns, std::int64_t origin_ns,
                             std::int64_t period_ns) noexcept {
    const std::int64_t r = (t_ns - origin_ns) % period_ns;
    return r < 0 ? r + period_ns : r;
}

void ArrivalPhase::add(std::int64_t arrival_ns) noexcept {
    if (count_++ == 0) {
        first_ns_ = arrival_ns;
        earliest_offset_ns_ = 0;
        return;
    }
    std::int64_t offset = phase_in_period(arrival_ns, first_ns_, period_ns_);
    if (offset > period_ns_ / 2) offset -= period_ns_;
    if (offset < earliest_offset_ns_) earliest_offset_ns_ = offset;
}

std::int64_t start_time_for_phase(std::int64_t now_ns, std::int64_t origin_ns,
                                  std::int64_t phase_ns, std::int64_t period_ns,
                                  std::int64_t startup_ns, std::int64_t margin_ns) noexcept {
    // The first deadline D must satisfy D ≡ origin + phase (mod period) and
    // D − period − startup ≥ now + margin.
    const std::int64_t earliest_deadline = now_ns + margin_ns + startup_ns + period_ns;
    const std::int64_t wanted = origin_ns + phase_ns;
    const std::int64_t ahead = phase_in_period(wanted, earliest_deadline, period_ns);
    return earliest_deadline + ahead - period_ns - startup_ns;
}

}  // namespace hil::rt
