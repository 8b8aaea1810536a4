#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "daq/latency_histogram.h"

namespace hil::rt {

// The histogram lives with the DAQ, which times its boards' calls with it too.
using daq::ChannelSummary;
using daq::LatencyHistogram;

// What a periodic run measured. Plain data; copy it out after the run.
struct TimingSummary {
    std::int64_t period_ns = 0;        // the requested period
    std::uint64_t periods_run = 0;     // steps executed
    std::uint64_t missed_periods = 0;  // deadlines skipped because they had passed
    ChannelSummary latency;            // wake-up latency: actual start − scheduled start
    ChannelSummary compute;            // step duration
    ChannelSummary measured_period;    // start − previous start (periods_run − 1 samples)
};

// Per-period timing of the RT loop: three histograms and the missed-period count. All storage is
// allocated in the constructor, before the loop starts; record_period() and add_missed() never
// allocate, lock or do I/O.
class TimingStats {
  public:
    static constexpr std::size_t kDefaultCapUs = 10'000;

    // Latency and compute histograms cover [0, cap_us) µs; the measured-period histogram covers
    // [0, cap_us + 2·period) so that periods up to the 10 ms maximum and a skipped one still land
    // in buckets.
    explicit TimingStats(std::int64_t period_ns = 1'000'000, std::size_t cap_us = kDefaultCapUs);

    // measured_period_ns < 0 means "no previous start" (the first period).
    void record_period(std::int64_t latency_ns, std::int64_t compute_ns,
                       std::int64_t measured_period_ns) noexcept;
    void add_missed(std::uint64_t periods) noexcept { missed_ += periods; }
    void reset() noexcept;

    std::uint64_t periods_run() const noexcept { return latency_.count(); }
    std::uint64_t missed_periods() const noexcept { return missed_; }
    const LatencyHistogram& latency() const noexcept { return latency_; }
    const LatencyHistogram& compute() const noexcept { return compute_; }
    const LatencyHistogram& measured_period() const noexcept { return period_; }

    TimingSummary summary() const noexcept;

  private:
    std::int64_t period_ns_;
    LatencyHistogram latency_;
    LatencyHistogram compute_;
    LatencyHistogram period_;
    std::uint64_t missed_ = 0;
};

// The summary as JSON object members, without the surrounding braces, e.g.
// "period_ns":1000000,"periods_run":300,"missed_periods":0,"latency_ns":{"min":..,...},...
// Builds a string: call it outside the RT loop.
std::string to_json_fields(const TimingSummary& summary);

// A few human lines ("latency  min 3.1 us  mean 5.2 us  p99 9.0 us ...").
std::string to_text(const TimingSummary& summary);

}  // namespace hil::rt
