#include "daq/card_front_end.h"

#include <cmath>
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
    const std::string max_delay = "[0, " + std::to_string(CardFrontEnd::kMaxDelayPeriods) + "]";
    require(o.ai_delay_periods <= CardFrontEnd::kMaxDelayPeriods, what, "ai_delay_periods",
            static_cast<double>(o.ai_delay_periods), "periods", max_delay);
    require(o.ao_delay_periods <= CardFrontEnd::kMaxDelayPeriods, what, "ao_delay_periods",
            static_cast<double>(o.ao_delay_periods), "periods", max_delay);
    return o;
}

}  // namespace

CardFrontEnd::CardFrontEnd(std::span<const CardProfile> cards, const SimOptions& options)
    : map_(cards, options.wiring),
      options_(validated(options)),
      ai_noise_(derive_seed(options.seed)),
      ao_noise_(derive_seed(derive_seed(options.seed))),
      ai_delay_(options.ai_delay_periods),
      ao_delay_(options.ao_delay_periods) {}

SensorFrame CardFrontEnd::digitize_sensors(const Measurement& truth) noexcept {
    const double sigma = options_.ai_noise_sigma_v;
    SensorFrame frame;
    frame.count = map_.ai_count();
    for (std::size_t i = 0; i < frame.count; ++i) {
        AnalogChannel& channel = map_.ai(i);
        double v = channel.to_volts(sensor_value(truth, map_.ai_sensor(i)));
        if (sigma > 0.0) v += ai_noise_(sigma);
        frame.volts[i] = channel.quantize(v);
    }
    return ai_delay_.push(frame);
}

double CardFrontEnd::convert_command(double volts) noexcept {
    double v = volts;
    if (options_.ao_noise_sigma_v > 0.0) v += ao_noise_(options_.ao_noise_sigma_v);
    return ao_delay_.push(map_.ao().quantize(v));
}

std::uint64_t CardFrontEnd::ai_clipped() const noexcept {
    std::uint64_t total = 0;
    for (std::size_t i = 0; i < map_.ai_count(); ++i) total += map_.ai(i).clipped();
    return total;
}

void CardFrontEnd::reset_counters() noexcept {
    for (std::size_t i = 0; i < map_.ai_count(); ++i) map_.ai(i).reset_counters();
    map_.ao().reset_counters();
}

}  // namespace hil::daq
