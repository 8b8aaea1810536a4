#include "rt_worker/waveform_timer_test.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "core/units.h"
#include "rt_worker/monotonic_clock.h"
#include "rt_worker/rt_thread.h"

namespace hil::rt {
namespace {

const char* waveform_name(Waveform w) { return w == Waveform::square ? "square" : "sine"; }

}  // namespace

WaveformTimerResult run_waveform_timer_test(const WaveformTimerConfig& config) {
    if (config.duration_ns <= 0) throw std::invalid_argument("duration_ns must be positive");
    if (config.waveform == Waveform::sine && config.sine_samples_per_cycle < 4) {
        throw std::invalid_argument("sine_samples_per_cycle = " +
                                    std::to_string(config.sine_samples_per_cycle) + " is below 4");
    }
    const std::int64_t period_ns = config.rt.period_ns;
    const std::int64_t steps_per_cycle =
        config.waveform == Waveform::square ? 2 : config.sine_samples_per_cycle;

    WaveformTimerResult result;
    result.waveform = config.waveform;
    result.loaded = static_cast<bool>(config.load);
    result.timer_period_ns = period_ns;
    result.nominal_period_ns = steps_per_cycle * period_ns;

    // Everything the loop touches is allocated here.
    const auto max_edges = static_cast<std::size_t>(
        config.duration_ns / std::max<std::int64_t>(result.nominal_period_ns, 1) + 4);
    std::vector<std::int64_t> edge_ns(max_edges, 0);
    std::size_t edges = 0;
    std::uint64_t step_count = 0;
    double previous = -1.0;  // below both thresholds: the first sample is the first edge
    volatile double output = 0.0;
    const double threshold = config.waveform == Waveform::square ? 0.5 : 0.0;
    const bool square = config.waveform == Waveform::square;
    const double radians_per_step = 2.0 * kPi / static_cast<double>(steps_per_cycle);

    auto step = [&](std::uint64_t period_index) {
        const auto phase =
            static_cast<std::int64_t>(step_count % static_cast<std::uint64_t>(steps_per_cycle));
        const double value = square ? (phase == 0 ? 1.0 : 0.0)
                                    : std::sin(radians_per_step * static_cast<double>(phase));
        if (config.load) config.load(period_index);
        output = value;
        if (config.write_output) config.write_output(value);
        const std::int64_t written_ns = monotonic_now_ns();
        if (previous < threshold && value >= threshold && edges < max_edges)
            edge_ns[edges++] = written_ns;
        previous = value;
        ++step_count;
        return static_cast<std::int64_t>(period_index + 1) * period_ns < config.duration_ns;
    };

    PeriodicThread thread;
    thread.start(config.rt, step);
    thread.join();
    result.status = thread.status();
    result.timing = thread.summary();

    if (edges >= 2) {
        result.cycles = edges - 1;
        result.min_ns = edge_ns[1] - edge_ns[0];
        result.max_ns = result.min_ns;
        for (std::size_t i = 1; i < edges; ++i) {
            const std::int64_t cycle_ns = edge_ns[i] - edge_ns[i - 1];
            result.min_ns = std::min(result.min_ns, cycle_ns);
            result.max_ns = std::max(result.max_ns, cycle_ns);
        }
        result.average_ns = static_cast<double>(edge_ns[edges - 1] - edge_ns[0]) /
                            static_cast<double>(result.cycles);
    }
    return result;
}

std::string WaveformTimerResult::text() const {
    char buf[256];
    std::snprintf(
        buf, sizeof buf,
        "%-6s timer %.3f ms  generated %.3f ms  average %.3f ms  max %.3f ms  min %.3f ms  "
        "(%llu cycles)  ",
        waveform_name(waveform), timer_period_ns / 1e6, nominal_period_ns / 1e6, average_ns / 1e6,
        max_ns / 1e6, min_ns / 1e6, static_cast<unsigned long long>(cycles));
    return buf + status.text();
}

std::string WaveformTimerResult::waveform_label() const {
    return std::string(waveform == Waveform::square ? "Square wave" : "Sine wave") +
           (loaded ? " (calculated load)" : "");
}

std::string WaveformTimerResult::json_fields() const {
    char buf[320];
    std::snprintf(
        buf, sizeof buf,
        "\"waveform\":\"%s\",\"load\":%s,\"timer_period_ns\":%lld,\"nominal_period_ns\":%lld,"
        "\"cycles\":%llu,"
        "\"average_ns\":%.1f,\"max_ns\":%lld,\"min_ns\":%lld,\"realtime\":%s,",
        waveform_name(waveform), loaded ? "true" : "false", static_cast<long long>(timer_period_ns),
        static_cast<long long>(nominal_period_ns), static_cast<unsigned long long>(cycles),
        average_ns, static_cast<long long>(max_ns), static_cast<long long>(min_ns),
        status.realtime ? "true" : "false");
    return buf + to_json_fields(timing);
}

}  // namespace hil::rt
