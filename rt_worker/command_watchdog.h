#pragma once

#include <cstdint>

namespace hil::rt {

// The plant node's guard against a silent controller. update() is called once per plant period
// and says how much of the newest command received may drive the valve:
//   waiting: no command has arrived since the start; the valve stays at u = 0. Not a trip.
//   live:    commands are flowing; the newest one is held until the next arrives. After
//            hold_periods periods without a new one (a short silence: a late or lost answer is
//            held as it is) the held command decays towards centre by decay_per_period each
//            period, so a stale command cannot keep driving the joint.
//   tripped: commands had been flowing, then none arrived for timeout_periods periods in a row
//            (the trip happens in the period timeout_periods after the last arrival). The valve
//            is held at u = 0 (spool centred: the joint holds) until a command arrives again,
//            which ends the trip (a resume).
// Plain counters, no allocation; one thread updates, read the counters after the run.
class CommandWatchdog {
  public:
    enum class State : std::uint8_t { waiting, live, tripped };
    static constexpr std::int64_t kNever = -1;

    explicit CommandWatchdog(std::uint64_t timeout_periods, std::uint64_t hold_periods = 3,
                             double decay_per_period = 1.0) noexcept
        : timeout_periods_(timeout_periods == 0 ? 1 : timeout_periods),
          hold_periods_(hold_periods == 0 ? 1 : hold_periods),
          decay_per_period_(decay_per_period) {}

    // `period` is the plant's period index (one more per call); `command_arrived` says a new
    // command was accepted in this period. Returns the share of the held command to apply, in
    // [0, 1]: 1 while live and the silence is short, decaying after it, 0 waiting or tripped.
    double update(std::uint64_t period, bool command_arrived) noexcept;

    State state() const noexcept { return state_; }
    std::uint64_t timeout_periods() const noexcept { return timeout_periods_; }
    std::uint64_t hold_periods() const noexcept { return hold_periods_; }
    std::uint64_t trips() const noexcept { return trips_; }
    std::uint64_t resumes() const noexcept { return resumes_; }
    std::uint64_t waiting_periods() const noexcept { return waiting_periods_; }  // before the first
    std::uint64_t tripped_periods() const noexcept { return tripped_periods_; }  // held by trips
    std::uint64_t decayed_periods() const noexcept { return decayed_periods_; }  // gain < 1, live
    std::int64_t first_command_period() const noexcept { return first_command_; }
    std::int64_t first_trip_period() const noexcept { return first_trip_; }
    std::int64_t last_trip_period() const noexcept { return last_trip_; }
    std::int64_t last_resume_period() const noexcept { return last_resume_; }
    // The longest run of periods without a new command once commands had started, ongoing
    // silence included.
    std::uint64_t longest_silence_periods() const noexcept { return longest_silence_; }

  private:
    std::uint64_t timeout_periods_;
    std::uint64_t hold_periods_;
    double decay_per_period_;
    State state_ = State::waiting;
    std::uint64_t last_arrival_ = 0;
    double gain_ = 1.0;
    std::uint64_t trips_ = 0;
    std::uint64_t resumes_ = 0;
    std::uint64_t waiting_periods_ = 0;
    std::uint64_t tripped_periods_ = 0;
    std::uint64_t decayed_periods_ = 0;
    std::uint64_t longest_silence_ = 0;
    std::int64_t first_command_ = kNever;
    std::int64_t first_trip_ = kNever;
    std::int64_t last_trip_ = kNever;
    std::int64_t last_resume_ = kNever;
};

}  // namespace hil::rt
