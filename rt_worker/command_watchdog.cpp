#include "rt_worker/command_watchdog.h"

#include <algorithm>

namespace hil::rt {

double CommandWatchdog::update(std::uint64_t period, bool command_arrived) noexcept {
    const auto now = static_cast<std::int64_t>(period);
    if (command_arrived) {
        if (state_ == State::waiting) first_command_ = now;
        if (state_ == State::tripped) {
            ++resumes_;
            last_resume_ = now;
        }
        state_ = State::live;
        last_arrival_ = period;
        gain_ = 1.0;
        return gain_;
    }
    switch (state_) {
        case State::waiting:
            ++waiting_periods_;
            return 0.0;
        case State::live: {
            const std::uint64_t silent = period - last_arrival_;
            longest_silence_ = std::max(longest_silence_, silent);
            if (silent < timeout_periods_) {
                if (silent >= hold_periods_) {
                    gain_ *= decay_per_period_;
                    ++decayed_periods_;
                }
                return gain_;
            }
            state_ = State::tripped;
            ++trips_;
            if (first_trip_ == kNever) first_trip_ = now;
            last_trip_ = now;
            ++tripped_periods_;
            return 0.0;
        }
        case State::tripped:
            longest_silence_ = std::max(longest_silence_, period - last_arrival_);
            ++tripped_periods_;
            return 0.0;
    }
    return 0.0;
}

}  // namespace hil::rt
