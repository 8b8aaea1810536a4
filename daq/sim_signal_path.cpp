#include "daq/sim_signal_path.h"

#include <cmath>
#include <limits>
#include <string>

#include "daq/validation.h"

namespace hil::daq {

namespace {

const SimOptions& validated(const SimOptions& o) {
    using detail::require;
    constexpr std::string_view what = "sim DAQ options";
    require(std::isfinite(o.ai_noise_sigma_v) && o.ai_noise_sigma_v >= 0, what, "ai_noise_sigma",
            o.ai_noise_sigma_v, "V", "[0, inf)");
    require(std::isfinite(o.ao_noise_sigma_v) && o.ao_noise_sigma_v >= 0, what, "ao_noise_sigma",
            o.ao_noise_sigma_v, "V", "[0, inf)");
    const std::string max_delay = "[0, " + std::to_string(SimSignalPath::kMaxDelayPeriods) + "]";
    require(o.ai_delay_periods <= SimSignalPath::kMaxDelayPeriods, what, "ai_delay_periods",
            static_cast<double>(o.ai_delay_periods), "periods", max_delay);
    require(o.ao_delay_periods <= SimSignalPath::kMaxDelayPeriods, what, "ao_delay_periods",
            static_cast<double>(o.ao_delay_periods), "periods", max_delay);
    return o;
}

}  // namespace

SimSignalPath::SimSignalPath(std::span<const CardProfile> cards, const SimOptions& options)
    : map_(cards, options.wiring),
      options_(validated(options)),
      ai_noise_(derive_seed(options.seed)),
      ao_noise_(derive_seed(derive_seed(options.seed))),
      ai_delay_(options.ai_delay_periods),
      ao_delay_(options.ao_delay_periods) {}

Measurement SimSignalPath::sense(const Measurement& truth) {
    const std::size_t n = map_.ai_count();
    const double sigma = options_.ai_noise_sigma_v;
    AiFrame volts{};
    for (std::size_t i = 0; i < n; ++i) {
        AnalogChannel& channel = map_.ai(i);
        double v = channel.to_volts(sensor_value(truth, map_.ai_sensor(i)));
        if (sigma > 0.0) v += ai_noise_(sigma);
        volts[i] = channel.quantize(v);
    }
    volts = ai_delay_.push(volts);

    Measurement sensed = truth;  // every field of today's Measurement is overwritten below
    constexpr double kNotWired = std::numeric_limits<double>::quiet_NaN();
    sensed.p1_pa = kNotWired;
    sensed.p2_pa = kNotWired;
    for (std::size_t i = 0; i < n; ++i) {
        set_sensor_value(sensed, map_.ai_sensor(i), map_.ai(i).to_eng(volts[i]));
    }
    if (map_.wiring().pressures == PressureWiring::chambers) {
        sensed.p_L_pa = sensed.p1_pa - map_.wiring().alpha * sensed.p2_pa;
    }
    return sensed;
}

double SimSignalPath::actuate(double command_a) {
    AnalogChannel& channel = map_.ao();
    double v = channel.to_volts(command_a);
    if (options_.ao_noise_sigma_v > 0.0) v += ao_noise_(options_.ao_noise_sigma_v);
    v = ao_delay_.push(channel.quantize(v));
    return channel.to_eng(v);
}

std::uint64_t SimSignalPath::ai_clipped() const noexcept {
    std::uint64_t total = 0;
    for (std::size_t i = 0; i < map_.ai_count(); ++i) total += map_.ai(i).clipped();
    return total;
}

void SimSignalPath::reset_counters() noexcept {
    for (std::size_t i = 0; i < map_.ai_count(); ++i) map_.ai(i).reset_counters();
    map_.ao().reset_counters();
}

}  // namespace hil::daq
