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
#include "daq/udp_link.h"
#include "rt_worker/command_watchdog.h"
#include "rt_worker/latency_histogram.h"
#include "rt_worker/node_common.h"
#include "rt_worker/rt_thread.h"
#include "rt_worker/sample_ring.h"

namespace hil::rt {

// Everything the plant node needs, built (and validated) before the first period.
struct PlantNodeSetup {
    // make_setup(config): the plant model, its integrator, the period and the reference (θ_d,
    // used only to record the error). The controller and signal path in it are not used.
    SimulationSetup simulation;
    std::vector<daq::CardProfile> cards;  // the card set the sensors and the valve are wired to
    daq::SimOptions card_options;         // wiring scales, noise, delays, seed
    std::string address = "127.0.0.1";    // bind and send
    std::uint16_t command_port = 47810;   // this node listens here for u
    std::uint16_t sensor_port = 47811;    // the controller node listens here for the sensors
    std::uint64_t periods = 0;            // run length; 0 = until stopped
    std::uint64_t watchdog_periods = 50;  // periods without a new command before u := 0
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
    daq::UdpLinkCounters sensor_link;   // sent / send_failed matter
    daq::UdpLinkCounters command_link;  // what arrived
    std::uint64_t watchdog_periods = 0;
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
    std::uint64_t implausible_commands = 0;  // answering sensors not sent yet: ignored
    // From the plant's tick to the arrival of the answer to that tick's frame, for the
    // answers that came in time: the split's round trip (UDP both ways and the controller).
    ChannelSummary round_trip;
    std::uint64_t ai_clipped = 0;
    std::uint64_t ao_clipped = 0;
    std::uint64_t ring_overruns = 0;
};

// The plant half of the split HIL (the paper's Figure 6): the plant model with its sensors and
// valve behind a card set, exchanging channel volts with a controller node over UDP. Each
// period k (t_k = k·T), on a PeriodicThread, the plant half of the one-process loop
// (Simulation::step):
//   measure the plant → digitize the sensors (CardFrontEnd) → send the AI volts with sequence k
//   → command in → watchdog → convert the AO volts (CardFrontEnd) → advance the plant by T with
//   u held → metrics, and the row for t_k into the ring.
// Command in: as in the one-process loop, u over [t_k, t_k + T) is the controller's answer to
// frame k. The controller node's ticks sit a fraction of a period after the plant's frames
// arrive (ControllerNode::start), so while commands flow the plant waits on the socket for
// that answer, up to command_wait_fraction·T after its tick: the simulated plant loses nothing
// by waiting inside its period. An answer later than that (or lost) is a miss: the newest
// command received is held, one period old or more (command_age_periods).
// Until the first command arrives and while the watchdog is tripped, u = 0 at the valve
// (bypassing the converter, whose 0 V is not a level), without waiting.
// step() allocates nothing, takes no lock, does no I/O but the non-blocking UDP calls and the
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
    // Waits for the loop to end and reports.
    PlantNodeReport wait();

    // One period with its tick now (stepping by hand, as tests do); the loop calls step_at with
    // the period's scheduled tick. False: the run is over (see report).
    bool step() noexcept;
    bool step_at(std::int64_t tick_ns) noexcept;
    std::uint64_t periods_done() const { return periods_done_.load(std::memory_order_relaxed); }

  private:
    // One poll: takes the newest command if it is plausible (answers a frame already sent).
    bool receive_command(std::uint64_t period) noexcept;
    // Waits on the socket (ppoll) until the command answering frame `period` is here or the
    // budget from the tick is spent. True if any new command arrived.
    bool wait_for_command(std::uint64_t period, std::int64_t tick_ns) noexcept;

    static constexpr std::size_t kCommandValues = 1;
    static constexpr std::size_t kRoundTripCapUs = 20'000;

    PlantStage plant_;
    std::unique_ptr<Waveform> reference_;
    daq::CardFrontEnd cards_;
    daq::UdpLink sensor_link_;   // sends the AI volts
    daq::UdpLink command_link_;  // receives u in volts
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
    Sample sample_;
    PlantNodeReport report_;
    std::int64_t start_ns_ = 0;
};

}  // namespace hil::rt
