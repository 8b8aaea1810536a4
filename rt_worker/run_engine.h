#pragma once

#include <atomic>
#include <boost/lockfree/spsc_queue.hpp>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "core/metrics.h"
#include "core/simulation.h"
#include "rt_worker/mailbox.h"
#include "rt_worker/recorder.h"
#include "rt_worker/rt_thread.h"
#include "rt_worker/sample_ring.h"

namespace hil::rt {

struct EngineOptions {
    RtConfig rt;                // rt.paced: real time on the RT thread; else free-running
    std::uint64_t periods = 0;  // run length; 0 = until stopped
    double t_ss_s = 2.0;        // for the steady-state metric
    bool record = false;        // samples go to a recorder (attach_recorder after start)
    std::size_t record_ring_capacity = 1 << 16;  // to the recorder (CSV)
    std::size_t live_ring_capacity = 0;          // to a live view (GUI); 0 = none
    // Polled every period besides request_stop(): e.g. a flag a SIGINT handler sets.
    const std::atomic<bool>* external_stop = nullptr;
    // Called once, on the RT thread, at the start of its first period (before the first step):
    // e.g. a test marking the thread it counts allocations on. Must not block.
    std::function<void()> on_rt_thread_start;
};

// SafetyStopped: the safety monitor's `stop` reaction ended the run (docs/model.md §6.7).
enum class EngineState { Idle, Running, Paused, Finished, Failed, Stopped, SafetyStopped };

// What a run did, once it has ended.
struct EngineResult {
    EngineState state = EngineState::Idle;
    std::string failure;        // why the run failed (state Failed)
    bool daq_failed = false;    // ... because the signal path's I/O failed (a board's insnlist)
    bool plant_failed = false;  // ... because an FMU plant refused a step
    // An FMU plant's per-period step cost (steps 0: a native plant)
    StepCost plant_step;
    RunMetrics metrics;
    std::uint64_t periods = 0;  // control periods simulated
    double wall_time_s = 0.0;
    RtStatus rt;  // real-time or not, and why
    TimingSummary timing;
    RecorderReport recorder;  // only if a recorder was attached
    std::uint64_t live_overruns = 0;
    FaultReport faults;   // each configured fault, when it took effect and cleared
    SafetyReport safety;  // the monitor's events
};

// Runs the one loop (hil::Simulation::run_period) on a PeriodicThread. Each period, on the RT
// thread: poll the settings mailbox (a change applies whole at this boundary), step the simulation
// unless paused, add the sample to the metrics and push it into the rings. Nothing allocates,
// locks or does I/O there. Samples leave through two SPSC rings: one drained by a Recorder
// thread into a sink (the CSV), one for a live view; a full live ring counts an overrun. When
// paced, a full record ring counts an overrun too (the loop never waits); free-running, the loop
// waits for the recorder instead, so a batch run never loses a row.
class RunEngine {
  public:
    RunEngine(SimulationSetup setup, EngineOptions options);
    ~RunEngine();
    RunEngine(const RunEngine&) = delete;
    RunEngine& operator=(const RunEngine&) = delete;

    // Starts the RT thread. Throws std::invalid_argument for a bad RtConfig.
    void start();
    // After start(): the recorder thread that hands every sample to `sink` (e.g. the CSV
    // writer, opened once the real-time status is known). At most once.
    void attach_recorder(Recorder::Sink sink);

    // Paused periods count in no timing figure (latency, missed deadlines) and the paused time
    // is left out of the wall time. Called from one control thread.
    void pause();
    void resume();
    double paused_s() const;
    void request_stop() { stop_requested_.store(true, std::memory_order_release); }
    void post(const LiveSettings& settings) { mailbox_.post(settings); }
    // A fault to add now (docs/model.md §6.3-§6.5): the loop takes it at its next period boundary,
    // with at_s set to that period's time (the rest of `fault` as given). The queue is a fixed
    // array, so the RT side neither allocates nor waits; false when kMaxFaults are waiting. Called
    // from one control thread.
    bool inject(const FaultSpec& fault) { return injections_.push(fault); }

    // Waits for the loop to end (duration, failure or request_stop) and the recorder to drain.
    EngineResult wait();

    EngineState state() const;
    bool running() const { return thread_.running(); }
    std::uint64_t periods_done() const { return periods_done_.load(std::memory_order_relaxed); }
    const RtStatus& rt_status() const { return thread_.status(); }
    // Live timing, readable from any thread while the loop runs (e.g. a GUI's status panel).
    const LiveLatency& live_latency() const { return thread_.live_latency(); }
    std::uint64_t missed_periods() const { return thread_.missed_periods(); }
    SampleRing* live_ring() { return live_ring_.get(); }
    std::uint64_t record_overruns() const { return record_ring_.overruns(); }
    // Rows the recorder handed to its sink so far (live; 0 without a recorder).
    std::uint64_t recorded_rows() const { return recorder_ ? recorder_->rows() : 0; }
    double period_s() const { return simulation_.period_s(); }
    // The run's wires, for their counters once wait() has returned.
    SignalPath& signal_path() { return simulation_.signal_path(); }
    const SignalPath& signal_path() const { return simulation_.signal_path(); }

  private:
    bool run_period();

    Simulation simulation_;
    EngineOptions options_;
    MetricsAccumulator metrics_;
    SampleRing record_ring_;
    std::unique_ptr<SampleRing> live_ring_;
    Mailbox<LiveSettings> mailbox_;
    boost::lockfree::spsc_queue<FaultSpec, boost::lockfree::capacity<kMaxFaults>> injections_;
    std::unique_ptr<Recorder> recorder_;
    PeriodicThread thread_;
    std::atomic<bool> paused_{false};
    std::atomic<bool> stop_requested_{false};
    std::atomic<bool> failed_{false};
    std::atomic<bool> finished_{false};
    std::atomic<bool> safety_stopped_{false};
    std::atomic<std::uint64_t> periods_done_{0};
    Sample sample_;
    LiveSettings incoming_{};
    std::int64_t start_ns_ = 0;
    std::int64_t pause_began_ns_ = 0;  // control thread only
    std::int64_t paused_ns_ = 0;       // control thread only
    bool rt_thread_started_ = false;   // RT thread only
};

}  // namespace hil::rt
