#include "rt_worker/command_watchdog.h"

#include <algorithm>

namespace hil::rt {

bool CommandWatchdog::update(std::uint64_t period, bool command_arrived) noexcept {
    const auto now = static_cast<std::int64_t>(period);
    if (command_arrived) {
        if (state_ == State::waiting) first_command_ = now;
        if (state_ == State::tripped) {
            ++resumes_;
            last_resume_ = now;
        }
        state_ = State::live;
        last_arrival_ = period;
        return true;
    }
    switch (state_) {
        case State::waiting:
            ++waiting_periods_;
            return false;
        case State::live: {
            const std::uint64_t silent = period - last_arrival_;
            longest_silence_ = std::max(longest_silence_, silent);
            if (silent < timeout_periods_) return true;
            state_ = State::tripped;
            ++trips_;
            if (first_trip_ == kNever) first_trip_ = now;
            last_trip_ = now;
            ++tripped_periods_;
            return false;
        }
        case State::tripped:
            longest_silence_ = std::max(longest_silence_, period - last_arrival_);
            ++tripped_periods_;
            return false;
    }
    return false;
}

}  // namespace hil::rt
