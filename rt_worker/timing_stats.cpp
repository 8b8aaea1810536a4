#include "rt_worker/timing_stats.h"

#include <cstdio>

namespace hil::rt {
namespace {

std::size_t period_cap_us(std::int64_t period_ns, std::size_t cap_us) {
    const auto period_us = static_cast<std::size_t>(period_ns > 0 ? period_ns / 1000 : 0);
    return cap_us + 2 * period_us;
}

std::string channel_json(const char* name, const ChannelSummary& c) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "\"%s\":{\"count\":%llu,\"min\":%lld,\"mean\":%.1f,\"p99\":%lld,\"p99_9\":%lld,"
                  "\"max\":%lld,\"overflow\":%llu,\"cap\":%lld}",
                  name, static_cast<unsigned long long>(c.count), static_cast<long long>(c.min_ns),
                  c.mean_ns, static_cast<long long>(c.p99_ns), static_cast<long long>(c.p999_ns),
                  static_cast<long long>(c.max_ns),
                  static_cast<unsigned long long>(c.overflow_count),
                  static_cast<long long>(c.cap_ns));
    return buf;
}

std::string channel_text(const char* name, const ChannelSummary& c) {
    char buf[256];
    std::snprintf(
        buf, sizeof buf,
        "%-15s min %9.1f us  mean %9.1f us  p99 %9.1f us  p99.9 %9.1f us  max %9.1f us%s\n", name,
        c.min_ns / 1e3, c.mean_ns / 1e3, c.p99_ns / 1e3, c.p999_ns / 1e3, c.max_ns / 1e3,
        c.overflow_count ? "  (overflows)" : "");
    return buf;
}

}  // namespace

TimingStats::TimingStats(std::int64_t period_ns, std::size_t cap_us)
    : period_ns_(period_ns),
      latency_(cap_us),
      compute_(cap_us),
      period_(period_cap_us(period_ns, cap_us)) {}

void TimingStats::record_period(std::int64_t latency_ns, std::int64_t compute_ns,
                                std::int64_t measured_period_ns) noexcept {
    latency_.record(latency_ns);
    compute_.record(compute_ns);
    if (measured_period_ns >= 0) period_.record(measured_period_ns);
}

void TimingStats::reset() noexcept {
    latency_.reset();
    compute_.reset();
    period_.reset();
    missed_ = 0;
}

TimingSummary TimingStats::summary() const noexcept {
    TimingSummary s;
    s.period_ns = period_ns_;
    s.periods_run = periods_run();
    s.missed_periods = missed_;
    s.latency = latency_.summary();
    s.compute = compute_.summary();
    s.measured_period = period_.summary();
    return s;
}

std::string to_json_fields(const TimingSummary& s) {
    std::string out = "\"period_ns\":" + std::to_string(s.period_ns) +
                      ",\"periods_run\":" + std::to_string(s.periods_run) +
                      ",\"missed_periods\":" + std::to_string(s.missed_periods) + ",";
    out += channel_json("latency_ns", s.latency) + ",";
    out += channel_json("compute_ns", s.compute) + ",";
    out += channel_json("measured_period_ns", s.measured_period);
    return out;
}

std::string to_text(const TimingSummary& s) {
    std::string out = "period " + std::to_string(s.period_ns / 1000) + " us, " +
                      std::to_string(s.periods_run) + " periods run, " +
                      std::to_string(s.missed_periods) + " missed\n";
    out += channel_text("latency", s.latency);
    out += channel_text("compute", s.compute);
    out += channel_text("measured period", s.measured_period);
    return out;
}

}  // namespace hil::rt
