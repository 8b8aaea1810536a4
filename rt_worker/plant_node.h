#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/metrics.h"
#include "core/simulation.h"
#include "daq/card_front_end.h"
#include "daq/latency_histogram.h"
#include "daq/sensor_frame.h"
#include "daq/udp_link.h"
#include "rt_worker/command_watchdog.h"
#include "rt_worker/node_common.h"
#include "rt_worker/rt_thread.h"
#include "rt_worker/sample_ring.h"

namespace hil::rt {

// Everything the plant node needs, built (and validated) before the first period.
struct PlantNodeSetup {
    // make_setup(config): the plant model, its integrator, the period, the rig (disturbances
    // and faults) and the reference (θ_d, used only to record the error). The controller, the
    // safety limits and the signal path in it are not used.
    SimulationSetup simulation;
    std::vector<daq::CardProfile> cards;  // the card set the sensors and the valve are wired to
    daq::SimOptions card_options;         // wiring scales, noise, delays, seed
    // own_port: this node listens here for u (daq.plant_port); peer_port: the controller node
    // listens there for the sensors (daq.controller_port).
    NodeAddress link{"127.0.0.1", 47810, "127.0.0.1", 47811, {}};
    std::uint64_t session = 0;            // 0 = a fresh random one (daq::random_session_id)
    std::uint64_t periods = 0;            // run length; 0 = until stopped
    std::uint64_t watchdog_periods = 50;  // periods without a new command before u := 0
    std::uint64_t hold_periods = 3;       // periods without one before it decays to centre
    double decay_time_s = 0.010;          // the decay's time constant
    // How long (in periods, from the tick) to wait for the answer to a frame; see PlantNode.
    double command_wait_fraction = 0.8;
    double t_ss_s = 2.0;  // start of the steady state for the metrics
    bool record = false;  // push every period into ring() for a Recorder
    std::size_t ring_capacity = 1 << 16;
};

// What the plant node did, once its loop has ended.
struct PlantNodeReport {
    NodeEnd end = NodeEnd::running;
    std::string failure;  // end == failed: the state and the time
    RunMetrics metrics;   // e = θ − θ_d from the true plant state
    std::uint64_t periods = 0;
    double wall_time_s = 0.0;
    RtStatus rt;
    TimingSummary timing;
    std::uint64_t session = 0;
    daq::UdpLinkCounters link;  // sent: the sensors; received ...: the commands
    // Periods the plant held its initial state, sending it, before the controller's first
    // answer started its clock and reference (t = 0); -1 wall time: never started.
    std::uint64_t held_periods = 0;
    double started_after_s = -1.0;
    std::uint64_t watchdog_periods = 0;
    std::uint64_t hold_periods = 0;
    std::uint64_t decayed_periods = 0;  // periods the held command was decaying
    std::uint64_t watchdog_trips = 0;
    std::uint64_t watchdog_resumes = 0;
    std::uint64_t tripped_periods = 0;  // periods held at u = 0 by a trip
    std::uint64_t waiting_periods = 0;  // periods at u = 0 before the first command
    std::uint64_t longest_silence_periods = 0;
    bool tripped_at_end = false;
    double first_command_t_s = -1.0;  // -1: never
    double first_trip_t_s = -1.0;
    double last_trip_t_s = -1.0;
    double last_resume_t_s = -1.0;
    // Loop delay, per period once commands flow: the plant period minus the sensor sequence
    // the command it applied answers. [0]: the answer to this period's frame, in time (the
    // one-process loop's timing); [1], [2]: that many periods old (late or lost: the newest
    // one held); [3]: three or more.
    std::array<std::uint64_t, 4> command_age_periods{};
    // From the plant's tick to the arrival of the answer to that tick's frame, for the
    // answers that came in time: the split's round trip (UDP both ways and the controller).
    ChannelSummary round_trip;
    std::uint64_t ai_clipped = 0;
    std::uint64_t ao_clipped = 0;
    std::uint64_t ring_overruns = 0;
    FaultReport faults;   // when each of the config's faults took effect and cleared
    StepCost plant_step;  // an FMU plant's steps (steps 0: the native plant)
    // The controller's safety monitor as its commands told it: periods whose command said a
    // rule was violated, the first period the valve was held at u = 0 for its centre_valve, and
    // the period its stop ended the run (-1: never).
    std::uint64_t safety_periods = 0;
    double valve_centred_t_s = -1.0;
    double safety_stop_t_s = -1.0;
};

// The plant half of the split HIL (the paper's Figure 6): the plant model with its sensors and
// valve behind a card set, exchanging channel volts with a controller node over UDP. Each
// period k (t_k = k·T), on a PeriodicThread, the plant half of the one-process loop
// (Simulation::run_period):
//   the rig's period begins (PlantStage::begin_period: faults, τ_ext, p_s,plant) → measure the
//   plant → the sensor faults (PlantStage::sense) → digitize the sensors (CardFrontEnd) → send
//   the AI volts with sequence k → command in → watchdog → convert the AO volts (CardFrontEnd)
//   → advance the plant by T with u held → metrics (on the true θ), and the row for t_k into
//   the ring. The faults act here, where the rig is; the safety monitor is the controller's.
// Command in: as in the one-process loop, u over [t_k, t_k + T) is the controller's answer to
// frame k. The controller node's ticks sit a fraction of a period after the plant's frames
// arrive (ControllerNode::start), so while commands flow the plant waits on the socket for
// that answer, up to command_wait_fraction·T after its tick: the simulated plant loses nothing
// by waiting inside its period. An answer later than that (or lost) is a miss: the newest
// command received is held, one period old or more (command_age_periods).
// Start: until the controller's first answer arrives the plant holds its initial state and
// sends it as the frame of t = 0 (sequence 0) every period, waiting for the answer as above;
// the period the answer arrives in becomes period 0, so the clock, the reference and the CSV
// start with the controller, whichever node was started first.
// The command carries the controller's safety monitor (node_common.h's flags): centre_valve
// puts u = 0 at the valve from the period its first such command is applied on, bypassing the
// converter as a trip does; stop ends the run at the period whose command says it (the row is
// written, the plant not advanced: --batch's last row), status safety_stop.
// After watchdog hold_periods without a new command the held command decays to centre
// (time constant decay_time_s); from the trip on u = 0 at the valve (bypassing the converter,
// whose 0 V is not a level), without waiting, until commands arrive again.
// Only the controller's datagrams count (the link: connected, authenticated, this run's
// session, a sequence no newer than the frames sent, volts inside the AO card's range).
// run_period() allocates nothing, takes no lock, does no I/O but the non-blocking UDP calls and the
// bounded wait for the command, and never throws.
class PlantNode {
  public:
    // Throws std::invalid_argument for bad cards/options, std::system_error when a socket
    // cannot be bound.
    explicit PlantNode(PlantNodeSetup setup);
    PlantNode(const PlantNode&) = delete;
    PlantNode& operator=(const PlantNode&) = delete;

    // Starts the loop on a PeriodicThread; it also ends when *stop becomes true (polled every
    // period). Throws like PeriodicThread::start.
    void start(const RtConfig& rt, const std::atomic<bool>* stop);
    const RtStatus& rt_status() const { return thread_.status(); }
    SampleRing& ring() { return ring_; }
    std::uint64_t report_session() const { return report_.session; }  // this run's session id
    // Waits for the loop to end and reports.
    PlantNodeReport wait();

    // One period with its tick now (stepping by hand, as tests do); the loop calls run_period_at
    // with the period's scheduled tick. False: the run is over (see report).
    bool run_period() noexcept;
    bool run_period_at(std::int64_t tick_ns) noexcept;
    std::uint64_t periods_done() const { return periods_done_.load(std::memory_order_relaxed); }

  private:
    // run_period_at's steps. Before the first answer: send the held frame of t = 0 and wait; true
    // once the controller answered (this period is then period 0).
    bool start_when_answered(const Measurement& truth, double t, std::int64_t tick_ns) noexcept;
    // After it: send this period's frame, take its command (or hold the newest), feed the watchdog.
    void exchange(std::uint64_t k, const Measurement& truth, double t,
                  std::int64_t tick_ns) noexcept;
    // The valve current over [t_k, t_k + T) from the held command volts, the watchdog's gain and
    // a centre-valve request.
    double valve_current(double t, bool& clipped) noexcept;
    // The row for t_k, the plant advanced, the run's end decided; false when it ends.
    bool finish_period(std::uint64_t k, double t, const Measurement& truth, double u_a,
                       bool clipped) noexcept;
    // One poll: takes the newest command (the link refuses any answer to a frame not sent yet).
    bool receive_command(std::uint64_t period) noexcept;
    // Waits on the socket (ppoll) until the command answering frame `period` is here or the
    // budget from the tick is spent. True if any new command arrived.
    bool wait_for_command(std::uint64_t period, std::int64_t tick_ns) noexcept;
    // The sensors' frame of `truth` at t_s: through the sensor faults, then the AI converters.
    daq::SensorFrame digitize(const Measurement& truth, double t_s) noexcept;

    static constexpr std::size_t kRoundTripCapUs = 20'000;

    PlantStage plant_;
    std::unique_ptr<Waveform> reference_;
    daq::CardFrontEnd cards_;
    daq::UdpLink link_;  // sends the AI volts, receives u in volts
    CommandWatchdog watchdog_;
    MetricsAccumulator metrics_;
    SampleRing ring_;
    PeriodicThread thread_;
    double period_s_;
    std::uint64_t periods_;
    bool record_;
    std::int64_t command_wait_ns_;
    std::uint64_t newest_command_ = 0;  // the sensor sequence the held command answers
    LatencyHistogram round_trip_;
    const std::atomic<bool>* stop_ = nullptr;
    std::uint64_t period_ = 0;
    std::atomic<std::uint64_t> periods_done_{0};
    double held_volts_ = 0.0;
    unsigned held_flags_ = 0;  // the held command's safety flags (node_common.h)
    bool centred_ = false;     // the controller's centre_valve reached the plant: u = 0 from now
    double gain_ = 1.0;        // the watchdog's share of the held command
    bool started_ = false;     // the controller's first answer has arrived
    std::int64_t held_tick_ns_ = 0;  // the tick of the last resend of frame 0 (0: none yet)
    daq::SensorFrame held_frame_;    // the frame of t = 0, sent until then
    bool held_frame_ready_ = false;
    double measured_theta_rad_ = 0.0;  // θ in the frame sent last, as the controller decodes it
    PeriodStatus failed_status_ = PeriodStatus::Ok;  // why the run ended failed
    Sample sample_;
    PlantNodeReport report_;
    std::int64_t start_ns_ = 0;
};

}  // namespace hil::rt
