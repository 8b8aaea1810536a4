#include "run_engine.h"

#include <chrono>
#include <thread>

#include "rt_worker/monotonic_clock.h"

namespace hil::rt {

RunEngine::RunEngine(SimulationSetup setup, EngineOptions options)
    : simulation_(std::move(setup)),
      options_(options),
      metrics_(simulation_.period_s(), options.t_ss_s),
      record_ring_(options.record_ring_capacity),
      live_ring_(options.live_ring_capacity
                     ? std::make_unique<SampleRing>(options.live_ring_capacity)
                     : nullptr) {}

RunEngine::~RunEngine() {
    request_stop();
    if (thread_.running() || recorder_) wait();
}

void RunEngine::start() {
    start_ns_ = monotonic_now_ns();
    rt_thread_started_ = false;
    thread_.set_uncounted_flag(&paused_);
    thread_.start(options_.rt, [this](std::uint64_t) {
        if (!rt_thread_started_) {
            rt_thread_started_ = true;
            if (options_.on_rt_thread_start) options_.on_rt_thread_start();
        }
        return run_period();
    });
}

void RunEngine::pause() {
    if (!paused_.exchange(true, std::memory_order_acq_rel)) pause_began_ns_ = monotonic_now_ns();
}

void RunEngine::resume() {
    if (paused_.exchange(false, std::memory_order_acq_rel))
        paused_ns_ += monotonic_now_ns() - pause_began_ns_;
}

double RunEngine::paused_s() const {
    const std::int64_t open =
        paused_.load(std::memory_order_acquire) ? monotonic_now_ns() - pause_began_ns_ : 0;
    return static_cast<double>(paused_ns_ + open) * 1e-9;
}

void RunEngine::attach_recorder(Recorder::Sink sink) {
    recorder_ = std::make_unique<Recorder>(record_ring_, std::move(sink));
    recorder_->start();
}

bool RunEngine::run_period() {
    if (options_.external_stop && options_.external_stop->load(std::memory_order_relaxed)) {
        stop_requested_.store(true, std::memory_order_release);
    }
    if (stop_requested_.load(std::memory_order_acquire)) return false;
    if (mailbox_.poll(incoming_)) simulation_.apply(incoming_);
    FaultSpec fault;
    while (injections_.pop(fault)) {  // takes effect in the period about to be stepped
        fault.at_s = simulation_.time_s();
        simulation_.plant_stage().inject(fault);
    }
    if (paused_.load(std::memory_order_acquire)) {
        // Free-running has no deadline to sleep to: without this a paused run spins a core.
        if (!options_.rt.paced) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        return true;
    }

    const PeriodStatus status = simulation_.run_period(sample_);
    // A non-finite command or a failed DAQ leaves the period without a row.
    if (status != PeriodStatus::NonFiniteCommand && status != PeriodStatus::DaqFailed) {
        metrics_.add(sample_);
        if (options_.record) {
            // Free-running: wait for the recorder rather than drop a row (this is not real time).
            while (!options_.rt.paced && record_ring_.write_available() == 0 &&
                   !stop_requested_.load(std::memory_order_acquire)) {
                std::this_thread::yield();
            }
            record_ring_.push(sample_);
        }
        if (live_ring_) live_ring_->push(sample_);
    }
    periods_done_.store(simulation_.period_index(), std::memory_order_relaxed);
    if (status == PeriodStatus::SafetyStop) {
        safety_stopped_.store(true, std::memory_order_release);
        return false;
    }
    if (status != PeriodStatus::Ok) {
        failed_.store(true, std::memory_order_release);
        return false;
    }
    if (options_.periods && simulation_.period_index() >= options_.periods) {
        finished_.store(true, std::memory_order_release);
        return false;
    }
    return true;
}

EngineState RunEngine::state() const {
    if (failed_.load(std::memory_order_acquire)) return EngineState::Failed;
    if (safety_stopped_.load(std::memory_order_acquire)) return EngineState::SafetyStopped;
    if (finished_.load(std::memory_order_acquire)) return EngineState::Finished;
    if (thread_.running())
        return paused_.load(std::memory_order_acquire) ? EngineState::Paused : EngineState::Running;
    return stop_requested_.load(std::memory_order_acquire) ? EngineState::Stopped
                                                           : EngineState::Idle;
}

EngineResult RunEngine::wait() {
    thread_.join();
    EngineResult result;
    result.wall_time_s = static_cast<double>(monotonic_now_ns() - start_ns_) * 1e-9 - paused_s();
    if (recorder_) {
        result.recorder = recorder_->stop();
        recorder_.reset();
    }
    result.state = state();
    if (result.state == EngineState::Failed) {
        result.failure = simulation_.failure_message();
        result.daq_failed = simulation_.failure() == PeriodStatus::DaqFailed;
        result.plant_failed = simulation_.failure() == PeriodStatus::PlantFailed;
    }
    result.metrics = metrics_.result();
    result.periods = simulation_.period_index();
    result.rt = thread_.status();
    result.timing = thread_.summary();
    result.live_overruns = live_ring_ ? live_ring_->overruns() : 0;
    result.faults = simulation_.plant_stage().fault_report();
    if (const ExternalPlant* plant = simulation_.plant_stage().external())
        result.plant_step = plant->step_cost();
    result.safety = simulation_.control().safety().report();
    return result;
}

}  // namespace hil::rt
