#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "core/metrics.h"
#include "core/simulation.h"
#include "daq/comedi_io.h"
#include "daq/comedi_signal_path.h"
#include "rt_worker/node_common.h"
#include "rt_worker/rt_thread.h"
#include "rt_worker/sample_ring.h"

namespace hil::rt {

// The split HIL's two halves on real wires (daq.backend "comedi"): the volts on the boards'
// channels are the link, so there are no datagrams, sessions or sequence numbers. Each period
// is one comedi_do_insnlist holding every write and every read of the node, built before the
// first period; the loop allocates nothing and takes no lock. A failed insnlist ends the node
// (daq_failed) with its outputs written safe; so does every other way out (ComediIo).

// What a board node did, once its loop has ended.
struct BoardNodeReport {
    NodeEnd end = NodeEnd::running;
    bool daq_failed = false;  // end == failed because an insnlist failed
    std::string failure;
    RunMetrics metrics;  // plant: e = θ − θ_d from the true state; controller: as it saw θ
    std::uint64_t periods = 0;
    double wall_time_s = 0.0;
    RtStatus rt;
    TimingSummary timing;
    // Plant: how long it held its initial state, in periods, before the controller's commands
    // came and its ticks were found; when its own loop started (-1: never); whether its ticks
    // were put half a period after the controller's (phase_ns: where they fell, mod T, after
    // the changes of u it saw; -1: not locked).
    std::uint64_t held_periods = 0;
    double started_after_s = -1.0;
    bool phase_locked = false;
    std::int64_t phase_ns = -1;
    // Plant: the period it started at, counted from the controller's first command, so its
    // clock, reference and end are the controller's (its rows are periods first_period..).
    std::uint64_t first_period = 0;
    std::uint64_t caught_up_periods = 0;  // plant: run late, for ticks the thread missed
    std::uint64_t ring_overruns = 0;
    FaultReport faults;   // plant: the rig's faults
    StepCost plant_step;  // plant: an FMU plant's steps (steps 0: the native plant)
    SafetyReport safety;  // controller: its safety monitor
    daq::ComediReport board;
};

struct BoardPlantSetup {
    SimulationSetup simulation;         // make_setup(config): the plant, its rig and reference
    std::unique_ptr<daq::ComediIo> io;  // sensors out, u in (WireRole::plant)
    std::uint64_t periods = 0;          // 0: until stopped
    double t_ss_s = 2.0;
    // The plant holds its initial state until u reads this far from the volts of 0 A (the
    // controller's first command).
    double start_threshold_v = 0.02;
    // ... and then until it has seen u change this many times (each change is a tick of the
    // controller), or lock_timeout_s has passed (then it starts unlocked, and says so).
    int lock_changes = 8;
    double lock_timeout_s = 1.0;
    bool record = false;
    std::size_t ring_capacity = 1 << 16;
};

// The plant model behind a board: each period [write the sensors (after the sensor faults),
// read u], then the plant advanced by T with that u (docs/daq.md).
// Start: two free-running 1 ms loops on two clocks sample each other's held outputs; where
// their ticks nearly coincide, a sample is read twice or missed, and a controller's backward
// differences see it. So the plant, holding its initial state (writing it, reading u every
// 50 µs), waits for the controller's commands, times their changes (the controller's ticks)
// and starts its own ticks half a period after them (start_in_phase).
class BoardPlantNode {
  public:
    explicit BoardPlantNode(BoardPlantSetup setup);
    BoardPlantNode(const BoardPlantNode&) = delete;
    BoardPlantNode& operator=(const BoardPlantNode&) = delete;

    // Holds and locks as above (blocking the caller, not in real time), then starts the loop.
    // False, nothing started, when *stop became true first or the board failed while holding.
    bool start(const RtConfig& rt, const std::atomic<bool>* stop);
    const RtStatus& rt_status() const { return status_; }
    SampleRing& ring() { return ring_; }
    const daq::ComediBoardInfo& board_info() const { return io_->board().info(); }
    BoardNodeReport wait();
    // One tick of the thread (its period index: it jumps over missed deadlines).
    bool run_period(std::uint64_t tick) noexcept;

  private:
    bool step(bool exchange) noexcept;  // one plant period; without exchange: u held

    PlantStage plant_;
    std::unique_ptr<Waveform> reference_;
    std::unique_ptr<daq::ComediIo> io_;
    std::array<int, kSensorCount> sensor_out_{};
    int u_in_ = -1;
    std::size_t exchange_ = 0;
    MetricsAccumulator metrics_;
    SampleRing ring_;
    PeriodicThread thread_;
    double period_s_;
    std::uint64_t periods_;
    double start_threshold_v_;
    int lock_changes_;
    double lock_timeout_s_;
    bool record_;
    const std::atomic<bool>* stop_ = nullptr;
    std::uint64_t period_ = 0;
    bool aligned_ = false;            // period_ set from the controller's first command
    std::uint64_t tick_base_ = 0;     // period_ − the thread's tick
    std::int64_t commanded_ns_ = -1;  // when u first left 0 A (-1: not yet)
    PeriodStatus failed_status_ = PeriodStatus::Ok;
    RtStatus status_;
    Sample sample_;
    BoardNodeReport report_;
    std::int64_t start_ns_ = 0;
};

struct BoardControllerSetup {
    SimulationSetup simulation;         // make_setup(config): the controller, reference, safety
    std::unique_ptr<daq::ComediIo> io;  // sensors in, u out (WireRole::controller)
    double alpha = 0.75;                // p_L = p1 − α·p2 from the read chamber pressures
    std::uint64_t periods = 0;
    double t_ss_s = 2.0;
};

// The controller under test on a board: each period [write the command of the last period,
// read the sensors] in one insnlist, then the command for them computed at t = k·T: it goes out
// at the next tick, one period later, with the timing of the tick and not of the computation.
class BoardControllerNode {
  public:
    explicit BoardControllerNode(BoardControllerSetup setup);
    BoardControllerNode(const BoardControllerNode&) = delete;
    BoardControllerNode& operator=(const BoardControllerNode&) = delete;

    void start(const RtConfig& rt, const std::atomic<bool>* stop);
    const RtStatus& rt_status() const { return thread_.status(); }
    BoardNodeReport wait();
    bool run_period(std::uint64_t tick) noexcept;

  private:
    ControlStage control_;
    std::unique_ptr<daq::ComediIo> io_;
    std::array<int, kSensorCount> sensor_in_{};
    int u_out_ = -1;
    std::size_t exchange_ = 0;
    double alpha_;
    MetricsAccumulator metrics_;
    PeriodicThread thread_;
    double period_s_;
    std::uint64_t periods_;
    const std::atomic<bool>* stop_ = nullptr;
    std::uint64_t period_ = 0;
    Sample sample_;
    BoardNodeReport report_;
    std::int64_t start_ns_ = 0;
};

}  // namespace hil::rt
