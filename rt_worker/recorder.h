#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <thread>

#include "core/sample.h"
#include "rt_worker/sample_ring.h"
#include "rt_worker/sequence_checker.h"

namespace hil::rt {

// What a recorder saw, once it has stopped.
struct RecorderReport {
    std::uint64_t rows = 0;  // samples taken from the ring
    std::uint64_t lost = 0;  // sequences never seen (ring overruns show up here)
    std::uint64_t gaps = 0;
    std::uint64_t out_of_order = 0;
    std::uint64_t ring_overruns = 0;  // as counted by the producer side of the ring
    bool continuous = false;          // no sequence lost, none out of order, sink never failed
    std::string sink_error;           // the first exception a sink threw, if any

    // "3000 rows, continuous" or "2990 rows, 10 lost in 1 gap (ring overruns: 10)".
    std::string text() const;
};

// The non-real-time consumer of a SampleRing: a thread that hands every sample to a sink (the CSV
// writer, say), sleeping idle_sleep whenever the ring is empty, and checks with a SequenceChecker
// that it lost nothing. stop() drains the ring fully before it returns, so stop the producer first.
class Recorder {
  public:
    using Sink = std::function<void(const hil::Sample&)>;

    Recorder(SampleRing& ring, Sink sink,
             std::chrono::microseconds idle_sleep = std::chrono::milliseconds(2));
    ~Recorder();  // stops (and drains) if still running
    Recorder(const Recorder&) = delete;
    Recorder& operator=(const Recorder&) = delete;

    void start();  // once; throws std::logic_error when called again
    // Drains what is left, joins the thread and checks that every sequence the producer had
    // stamped when stop() was called reached the sink.
    RecorderReport stop();

    bool running() const noexcept { return thread_.joinable(); }
    std::uint64_t rows() const noexcept { return rows_.load(std::memory_order_relaxed); }  // live
    const RecorderReport& report() const noexcept { return report_; }  // valid after stop()

  private:
    void run();
    void deliver(const hil::Sample& sample);

    SampleRing& ring_;
    Sink sink_;
    std::chrono::microseconds idle_sleep_;
    SequenceChecker checker_;
    std::string sink_error_;
    std::atomic<bool> stop_requested_{false};
    std::atomic<std::uint64_t> rows_{0};
    bool started_ = false;
    std::thread thread_;
    RecorderReport report_;
};

}  // namespace hil::rt
