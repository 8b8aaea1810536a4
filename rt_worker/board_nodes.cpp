#include "rt_worker/board_nodes.h"

#include <chrono>
#include <cmath>
#include <thread>
#include <utility>

#include "core/format.h"
#include "rt_worker/monotonic_clock.h"
#include "rt_worker/phased_start.h"
#include "rt_worker/tick_phase.h"

namespace hil::rt {

namespace {

double seconds_since(std::int64_t start_ns) {
    return static_cast<double>(monotonic_now_ns() - start_ns) * 1e-9;
}

// The parts of a report both nodes fill the same way at the end.
void finish_report(BoardNodeReport& r, daq::ComediIo& io, const PeriodicThread& thread,
                   const MetricsAccumulator& metrics, std::uint64_t periods,
                   std::int64_t start_ns) {
    r.wall_time_s = seconds_since(start_ns);
    r.metrics = metrics.result();
    r.periods = periods;
    r.rt = thread.status();
    r.timing = thread.summary();
    if (r.daq_failed) r.failure = io.failure();
    r.board = io.report();
    r.board.outputs_safe = io.write_safe();  // (again when the node is destroyed)
}

// One exchange; when it fails the outputs go safe and the node ends as daq_failed.
bool exchange_or_fail(daq::ComediIo& io, std::size_t exchange, BoardNodeReport& r) noexcept {
    if (io.run(exchange)) return true;
    io.write_safe();
    r.daq_failed = true;
    r.end = NodeEnd::failed;
    return false;
}

}  // namespace

BoardPlantNode::BoardPlantNode(BoardPlantSetup setup)
    : plant_(setup.simulation.plant_kind, setup.simulation.plant_parameters,
             setup.simulation.integrator, std::move(setup.simulation.rig),
             setup.simulation.period_s, setup.simulation.external_plant.get()),
      reference_(reference_of(setup.simulation)),
      io_(std::move(setup.io)),
      sensor_out_(daq::sensor_wires(*io_, daq::WireDirection::out)),
      u_in_(io_->find(daq::WireSignal{}, daq::WireDirection::in)),
      metrics_(setup.simulation.period_s, setup.t_ss_s),
      ring_(setup.ring_capacity),
      period_s_(setup.simulation.period_s),
      periods_(setup.periods),
      start_threshold_v_(setup.start_threshold_v),
      lock_changes_(setup.lock_changes),
      lock_timeout_s_(setup.lock_timeout_s),
      record_(setup.record) {
    exchange_ = io_->add_exchange(daq::wired(sensor_out_), daq::wired(std::array{u_in_}));
}

bool BoardPlantNode::start(const RtConfig& rt, const std::atomic<bool>* stop) {
    stop_ = stop;
    start_ns_ = monotonic_now_ns();
    plant_.begin_period(0.0);  // the rig's period of t = 0, held until the loop starts
    daq::set_sensor_wires(*io_, sensor_out_, plant_.sense(plant_.measure(), 0.0));
    const auto u_wire = static_cast<std::size_t>(u_in_);
    const daq::ResolvedWire& w = io_->wires()[u_wire];
    ArrivalPhase ticks(rt.period_ns);
    double last_u = io_->get(u_wire);
    const auto timeout_ns = static_cast<std::int64_t>(lock_timeout_s_ * 1e9);
    while (ticks.count() < lock_changes_) {
        if (stop && stop->load(std::memory_order_relaxed)) {
            report_.end = NodeEnd::stopped;
            return false;
        }
        if (!exchange_or_fail(*io_, exchange_, report_)) return false;
        const std::int64_t now = monotonic_now_ns();
        const double u = io_->get(u_wire);
        if (commanded_ns_ < 0 &&
            std::fabs(w.scale.to_volts(u) - w.scale.to_volts(0.0)) >= start_threshold_v_)
            commanded_ns_ = now;
        const bool commanded = commanded_ns_ >= 0;
        if (commanded && u != last_u) ticks.add(now);
        last_u = u;
        if (commanded && now - commanded_ns_ > timeout_ns) break;  // u does not change: unlocked
        std::this_thread::sleep_for(std::chrono::microseconds(50));
    }
    report_.held_periods =
        static_cast<std::uint64_t>((monotonic_now_ns() - start_ns_) / rt.period_ns);
    const PeriodicThread::Step step = [this](std::uint64_t k) { return run_period(k); };
    if (ticks.count() >= lock_changes_) {
        const PhasedStartResult started = start_in_phase(thread_, rt, step, ticks.earliest_ns(),
                                                         rt.period_ns / 2, rt.period_ns / 8);
        status_ = started.status;
        report_.phase_locked = true;
        report_.phase_ns = started.phase_ns;
    } else {
        thread_.start(rt, step);
        status_ = thread_.status();
    }
    report_.started_after_s = seconds_since(start_ns_);
    return true;
}

bool BoardPlantNode::step(bool exchange) noexcept {
    const std::uint64_t k = period_;
    const double t = static_cast<double>(k) * period_s_;
    if (k > 0) plant_.begin_period(t);  // t = 0 began while holding
    const Measurement truth = plant_.measure();
    const Measurement sensed = plant_.sense(truth, t);
    const auto u_wire = static_cast<std::size_t>(u_in_);
    if (exchange) {
        daq::set_sensor_wires(*io_, sensor_out_, sensed);
        if (!exchange_or_fail(*io_, exchange_, report_)) return false;
    }
    const double u_a = io_->get(u_wire);  // a period caught up holds the last u read
    const daq::ResolvedWire& w = io_->wires()[u_wire];
    const WaveSample wave = reference_->at(t);
    ControlOutput applied;
    applied.reference = {wave.value, wave.first_derivative, wave.second_derivative};
    applied.u_a = u_a;
    const double u_volts = w.scale.to_volts(u_a);  // at a rail of the input: clipped
    applied.clipped = u_volts <= w.range_min_v || u_volts >= w.range_max_v;
    fill_sample(sample_, k, t, truth, applied);
    fill_rig_columns(sample_, plant_, sensed.theta_rad);
    const PeriodStatus status = plant_.advance(u_a, period_s_, sample_.endstop_hit);
    metrics_.add(sample_);
    if (record_) ring_.push(sample_);
    period_ = k + 1;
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

bool BoardPlantNode::run_period(std::uint64_t tick) noexcept {
    if (stop_ && stop_->load(std::memory_order_relaxed)) {
        report_.end = NodeEnd::stopped;
        return false;
    }
    if (!aligned_) {  // the controller's first command went out at its period 1
        aligned_ = true;
        const auto period_ns = static_cast<std::int64_t>(std::llround(period_s_ * 1e9));
        if (commanded_ns_ >= 0)
            period_ = 1 + static_cast<std::uint64_t>(std::max<std::int64_t>(
                              0, (monotonic_now_ns() - commanded_ns_ + period_ns / 2) / period_ns));
        report_.first_period = period_;
        tick_base_ = period_ - tick;
    }
    // Ticks the thread missed: the plant is physics and wall time went on, so those periods are
    // run now with the u the wire held, keeping the plant's clock on the controller's.
    while (period_ < tick_base_ + tick) {
        ++report_.caught_up_periods;
        if (!step(false)) return false;
    }
    return step(true);
}

BoardNodeReport BoardPlantNode::wait() {
    thread_.join();  // (nothing to join when start() returned false)
    BoardNodeReport r = report_;
    if (r.end == NodeEnd::failed && !r.daq_failed)
        r.failure = failure_text(failed_status_, plant_.failed_variable(),
                                 static_cast<double>(period_) * period_s_);
    finish_report(r, *io_, thread_, metrics_, period_ - r.first_period, start_ns_);
    r.rt = status_;
    if (r.daq_failed)
        r.failure += " at t = " + shortest(static_cast<double>(period_) * period_s_) + " s";
    r.ring_overruns = ring_.overruns();
    r.faults = plant_.fault_report();
    if (const ExternalPlant* external = plant_.external()) r.plant_step = external->step_cost();
    return r;
}

BoardControllerNode::BoardControllerNode(BoardControllerSetup setup)
    : control_(std::move(setup.simulation.controller), setup.simulation.reference,
               std::move(setup.simulation.reference_table), setup.simulation.plant_parameters.i_max,
               std::move(setup.simulation.sensing), setup.simulation.safety,
               setup.simulation.plant_parameters.theta_min,
               setup.simulation.plant_parameters.theta_max),
      io_(std::move(setup.io)),
      sensor_in_(daq::sensor_wires(*io_, daq::WireDirection::in)),
      u_out_(io_->find(daq::WireSignal{}, daq::WireDirection::out)),
      alpha_(setup.alpha),
      metrics_(setup.simulation.period_s, setup.t_ss_s),
      period_s_(setup.simulation.period_s),
      periods_(setup.periods) {
    exchange_ = io_->add_exchange(daq::wired(std::array{u_out_}), daq::wired(sensor_in_));
}

void BoardControllerNode::start(const RtConfig& rt, const std::atomic<bool>* stop) {
    stop_ = stop;
    start_ns_ = monotonic_now_ns();
    thread_.start(rt, [this](std::uint64_t k) { return run_period(k); });
}

bool BoardControllerNode::run_period(std::uint64_t tick) noexcept {
    if (stop_ && stop_->load(std::memory_order_relaxed)) {
        report_.end = NodeEnd::stopped;
        return false;
    }
    // Out: the command computed last period (the safe value before the first); in: the sensors.
    if (!exchange_or_fail(*io_, exchange_, report_)) return false;
    // The tick's own time, missed ticks included: the reference stays on the wall clock.
    const std::uint64_t k = tick;
    const double t = static_cast<double>(k) * period_s_;
    const Measurement seen = daq::measurement_from_wires(*io_, sensor_in_, alpha_);
    const ControlOutput out = control_.compute(seen, t);
    if (!out.finite) {
        io_->write_safe();
        report_.end = NodeEnd::failed;
        report_.failure = "the controller's command u became non-finite";
        return false;
    }
    // centre_valve: the stage made u = 0 already; 0 A goes out as the wire's safe volts.
    io_->set(static_cast<std::size_t>(u_out_), out.u_a);
    fill_sample(sample_, k, t, seen, out);
    metrics_.add(sample_);
    period_ = k + 1;
    if (out.stop) {
        io_->write_safe();
        report_.end = NodeEnd::safety_stop;
        return false;
    }
    if (periods_ != 0 && period_ >= periods_) {
        report_.end = NodeEnd::duration;
        return false;
    }
    return true;
}

BoardNodeReport BoardControllerNode::wait() {
    thread_.join();
    BoardNodeReport r = report_;
    const double t = static_cast<double>(period_) * period_s_;
    finish_report(r, *io_, thread_, metrics_, period_, start_ns_);
    if (r.end == NodeEnd::failed) r.failure += " at t = " + shortest(t) + " s";
    r.safety = control_.safety().report();
    return r;
}

}  // namespace hil::rt
