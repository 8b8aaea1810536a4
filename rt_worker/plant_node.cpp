#include "rt_worker/plant_node.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <span>
#include <utility>

#include "core/format.h"
#include "daq/link_key.h"
#include "daq/sensor_frame.h"
#include "rt_worker/monotonic_clock.h"

namespace hil::rt {

namespace {

double seconds(std::int64_t period, double period_s) {
    return period < 0 ? -1.0 : static_cast<double>(period) * period_s;
}

daq::UdpLinkConfig command_link(const PlantNodeSetup& s, const daq::ChannelMap& channels,
                                std::size_t command_values) {
    daq::UdpLinkConfig c = node_link(s.link, channels.ai_count(), command_values);
    c.session = s.session != 0 ? s.session : daq::random_session_id();
    c.receive_ranges = {volt_range(channels.ao()), kFlagRange};  // u in volts, the flags
    return c;
}

}  // namespace

PlantNode::PlantNode(PlantNodeSetup setup)
    : plant_(setup.simulation.plant_kind, setup.simulation.plant_parameters,
             setup.simulation.integrator, std::move(setup.simulation.rig),
             setup.simulation.period_s, setup.simulation.external_plant.get()),
      reference_(reference_of(setup.simulation)),
      cards_(setup.cards, setup.card_options),
      link_(command_link(setup, cards_.channels(), kCommandValues)),
      watchdog_(setup.watchdog_periods, setup.hold_periods,
                std::exp(-setup.simulation.period_s / setup.decay_time_s)),
      metrics_(setup.simulation.period_s, setup.t_ss_s),
      ring_(setup.ring_capacity),
      period_s_(setup.simulation.period_s),
      periods_(setup.periods),
      record_(setup.record),
      command_wait_ns_(static_cast<std::int64_t>(setup.command_wait_fraction * period_s_ * 1e9)),
      round_trip_(kRoundTripCapUs) {
    report_.watchdog_periods = watchdog_.timeout_periods();
    report_.hold_periods = watchdog_.hold_periods();
    report_.session = link_.session();
}

void PlantNode::start(const RtConfig& rt, const std::atomic<bool>* stop) {
    stop_ = stop;
    start_ns_ = monotonic_now_ns();
    const std::int64_t period_ns = rt.period_ns;
    thread_.start(rt, [this, period_ns](std::uint64_t k) {
        // The scheduled tick (not the wake-up): lateness eats into the wait, not the next period.
        return run_period_at(thread_.first_deadline_ns() +
                             static_cast<std::int64_t>(k) * period_ns);
    });
}

bool PlantNode::receive_command(std::uint64_t period) noexcept {
    link_.set_sequence_limit(period);  // an answer to a frame not sent yet is not our controller's
    if (link_.poll() == 0) return false;
    held_volts_ = link_.newest()[0];
    held_flags_ = static_cast<unsigned>(link_.newest()[1]);  // within kFlagRange: checked
    newest_command_ = link_.newest_sequence();
    return true;
}

bool PlantNode::wait_for_command(std::uint64_t period, std::int64_t tick_ns) noexcept {
    const std::int64_t deadline_ns = tick_ns + command_wait_ns_;
    bool arrived = false;
    for (std::int64_t now_ns = monotonic_now_ns(); now_ns < deadline_ns;
         now_ns = monotonic_now_ns()) {
        if (!link_.wait_readable(std::chrono::nanoseconds(deadline_ns - now_ns))) continue;
        if (receive_command(period)) {
            arrived = true;
            if (newest_command_ == period) {
                round_trip_.record(monotonic_now_ns() - tick_ns);
                break;
            }
        }
    }
    return arrived;
}

daq::SensorFrame PlantNode::digitize(const Measurement& truth, double t_s) noexcept {
    const daq::SensorFrame frame = cards_.digitize_sensors(plant_.sense(truth, t_s));
    // θ as the controller will see it (the one-process loop's theta_measured_deg).
    measured_theta_rad_ = daq::decode_sensor_frame(cards_.channels(), frame.values()).theta_rad;
    return frame;
}

bool PlantNode::run_period() noexcept { return run_period_at(monotonic_now_ns()); }

bool PlantNode::run_period_at(std::int64_t tick_ns) noexcept {
    if (stop_ && stop_->load(std::memory_order_relaxed)) {
        report_.end = NodeEnd::stopped;
        return false;
    }
    const std::uint64_t k = period_;
    const double t = static_cast<double>(k) * period_s_;

    // Sense: the rig's period begins (faults, τ_ext, p_s,plant: docs/model.md §6), the true
    // outputs go through the sensor faults and the AI converters, out to the controller node.
    if (started_ ? k > 0 : !held_frame_ready_) plant_.begin_period(t);  // t = 0 only once
    const Measurement truth = plant_.measure();
    if (!started_) {
        if (!start_when_answered(truth, t, tick_ns)) return true;  // still holding
    } else {
        exchange(k, truth, t, tick_ns);
    }
    bool clipped = false;
    const double u_a = valve_current(t, clipped);
    return finish_period(k, t, truth, u_a, clipped);
}

bool PlantNode::start_when_answered(const Measurement& truth, double t,
                                    std::int64_t tick_ns) noexcept {
    // Until the controller's first answer the plant holds its initial state: the frame of t = 0,
    // sent again each period (made once, so faults, noise and delays start with the run).
    if (!held_frame_ready_) held_frame_ = digitize(truth, t);
    held_frame_ready_ = true;
    link_.send(0, held_frame_.values());
    // An answer found at once answers an earlier resend: its round trip is timed from the
    // last resend's tick (an upper bound), so every on-time command has one.
    const bool answered_before = receive_command(0);
    if (!answered_before && !wait_for_command(0, tick_ns)) {
        ++report_.held_periods;
        held_tick_ns_ = tick_ns;
        return false;
    }
    if (answered_before)
        round_trip_.record(monotonic_now_ns() - (held_tick_ns_ != 0 ? held_tick_ns_ : tick_ns));
    started_ = true;  // this period is period 0, with the answer to the frame of t = 0
    report_.started_after_s = static_cast<double>(monotonic_now_ns() - start_ns_) * 1e-9;
    watchdog_.update(0, true);
    ++report_.command_age_periods[0];
    return true;
}

void PlantNode::exchange(std::uint64_t k, const Measurement& truth, double t,
                         std::int64_t tick_ns) noexcept {
    const daq::SensorFrame frame = digitize(truth, t);
    link_.send(k, frame.values());
    // Command in: the answer to this very frame, as in the one-process loop. While commands
    // flow, wait for it (up to command_wait after the tick); late or lost, the newest one
    // received so far is held (decaying after a short silence).
    bool arrived = receive_command(k);
    if (arrived && newest_command_ == k) {  // already there (this thread was preempted)
        round_trip_.record(monotonic_now_ns() - tick_ns);
    }
    if (watchdog_.state() == CommandWatchdog::State::live && newest_command_ != k) {
        arrived = wait_for_command(k, tick_ns) || arrived;
    }
    const std::uint64_t age = k - newest_command_;
    ++report_.command_age_periods[age < 3 ? age : 3];
    gain_ = watchdog_.update(k, arrived);
}

double PlantNode::valve_current(double t, bool& clipped) noexcept {
    const double valve_volts = cards_.convert_command(held_volts_);  // every period: keeps delays
    const daq::AnalogChannel& ao = cards_.channels().ao();
    if ((held_flags_ & kFlagCentre) && !centred_) {
        centred_ = true;
        report_.valve_centred_t_s = t;
    }
    const bool live = gain_ > 0.0 && !centred_;
    clipped = live && (valve_volts <= ao.config().v_min || valve_volts >= ao.config().v_max);
    return live ? gain_ * daq::command_from_volts(cards_.channels(), valve_volts) : 0.0;
}

bool PlantNode::finish_period(std::uint64_t k, double t, const Measurement& truth, double u_a,
                              bool clipped) noexcept {
    // The row for t_k: the true state, θ_d(t_k), the u the valve gets over [t_k, t_k + T).
    const WaveSample wave = reference_->at(t);
    ControlOutput applied;
    applied.reference = {wave.value, wave.first_derivative, wave.second_derivative};
    applied.u_a = u_a;
    applied.clipped = clipped;
    applied.safety = (held_flags_ & kFlagViolated) != 0;
    if (applied.safety) ++report_.safety_periods;
    // applied.internal stays NaN: the internal signals are the controller node's own.
    fill_sample(sample_, k, t, truth, applied);
    fill_rig_columns(sample_, plant_, measured_theta_rad_);

    const bool stop = (held_flags_ & kFlagStop) != 0;  // this row is the run's last
    const PeriodStatus status =
        stop ? PeriodStatus::SafetyStop : plant_.advance(u_a, period_s_, sample_.endstop_hit);
    metrics_.add(sample_);
    if (record_) ring_.push(sample_);
    period_ = k + 1;
    periods_done_.store(period_, std::memory_order_relaxed);
    if (stop) {
        report_.end = NodeEnd::safety_stop;
        report_.safety_stop_t_s = t;
        return false;
    }
    if (status != PeriodStatus::Ok) {
        report_.end = NodeEnd::failed;
        failed_status_ = status;
        return false;
    }
    if (periods_ != 0 && period_ >= periods_) {
        report_.end = NodeEnd::duration;
        return false;
    }
    return true;
}

PlantNodeReport PlantNode::wait() {
    thread_.join();
    PlantNodeReport r = report_;
    r.wall_time_s = static_cast<double>(monotonic_now_ns() - start_ns_) * 1e-9;
    if (r.end == NodeEnd::failed) {
        r.failure = failure_text(failed_status_, plant_.failed_variable(),
                                 static_cast<double>(period_) * period_s_);
    }
    r.metrics = metrics_.result();
    r.periods = period_;
    r.rt = thread_.status();
    r.timing = thread_.summary();
    r.link = link_.counters();
    r.decayed_periods = watchdog_.decayed_periods();
    r.watchdog_trips = watchdog_.trips();
    r.watchdog_resumes = watchdog_.resumes();
    r.tripped_periods = watchdog_.tripped_periods();
    r.waiting_periods = watchdog_.waiting_periods();
    r.longest_silence_periods = watchdog_.longest_silence_periods();
    r.tripped_at_end = watchdog_.state() == CommandWatchdog::State::tripped;
    r.first_command_t_s = seconds(watchdog_.first_command_period(), period_s_);
    r.first_trip_t_s = seconds(watchdog_.first_trip_period(), period_s_);
    r.last_trip_t_s = seconds(watchdog_.last_trip_period(), period_s_);
    r.last_resume_t_s = seconds(watchdog_.last_resume_period(), period_s_);
    r.round_trip = round_trip_.summary();
    r.ai_clipped = cards_.ai_clipped();
    r.ao_clipped = cards_.ao_clipped();
    r.ring_overruns = ring_.overruns();
    r.faults = plant_.fault_report();
    if (const ExternalPlant* external = plant_.external()) r.plant_step = external->step_cost();
    return r;
}

}  // namespace hil::rt
