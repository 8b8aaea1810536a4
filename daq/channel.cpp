#include "daq/channel.h"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "daq/validation.h"

namespace hil::daq {

using detail::format_value;
using detail::require;

ChannelConfig scaled_channel(std::string name, std::string unit, double v_min, double v_max,
                             int bits, double eng_a, double volts_a, double eng_b, double volts_b) {
    const std::string what = "channel '" + name + "' scale";
    require(std::isfinite(eng_a), what, "eng_a", eng_a, unit, "(finite)");
    require(std::isfinite(eng_b), what, "eng_b", eng_b, unit, "(finite)");
    require(std::isfinite(volts_a), what, "volts_a", volts_a, "V", "(finite)");
    require(std::isfinite(volts_b), what, "volts_b", volts_b, "V",
            "(finite, different from volts_a = " + format_value(volts_a) + " V)");
    require(volts_b != volts_a, what, "volts_b", volts_b, "V",
            "(different from volts_a = " + format_value(volts_a) + " V)");
    const double slope = (eng_b - eng_a) / (volts_b - volts_a);  // eng per volt
    ChannelConfig config;
    config.name = std::move(name);
    config.unit = std::move(unit);
    config.v_min = v_min;
    config.v_max = v_max;
    config.bits = bits;
    config.eng_min = eng_a + (v_min - volts_a) * slope;
    config.eng_max = eng_a + (v_max - volts_a) * slope;
    return config;
}

AnalogChannel::AnalogChannel(ChannelConfig config) : config_(std::move(config)) {
    const std::string what = "channel '" + config_.name + "'";
    const ChannelConfig& c = config_;
    require(std::isfinite(c.v_min), what, "v_min", c.v_min, "V", "(finite)");
    require(std::isfinite(c.v_max) && c.v_max > c.v_min, what, "v_max", c.v_max, "V",
            "(finite, > v_min = " + format_value(c.v_min) + " V)");
    require(c.bits >= 0 && c.bits <= kMaxBits, what, "bits", c.bits, "",
            "[0, " + std::to_string(kMaxBits) + "] (0 = ideal)");
    require(std::isfinite(c.eng_min), what, "eng_min", c.eng_min, c.unit, "(finite)");
    require(std::isfinite(c.eng_max) && c.eng_max != c.eng_min, what, "eng_max", c.eng_max, c.unit,
            "(finite, != eng_min = " + format_value(c.eng_min) + " " + c.unit + ")");

    const double span_v = c.v_max - c.v_min;
    volts_per_eng_ = span_v / (c.eng_max - c.eng_min);
    eng_per_volt_ = (c.eng_max - c.eng_min) / span_v;
    if (c.bits > 0) {
        max_code_ = std::ldexp(1.0, c.bits) - 1.0;  // exact in double up to 2^53
        step_v_ = span_v / max_code_;
    }
}

std::uint64_t AnalogChannel::levels() const noexcept {
    return config_.bits == 0 ? 0 : (std::uint64_t{1} << config_.bits);
}

double AnalogChannel::quantize(double volts) noexcept {
    if (std::isnan(volts)) {
        non_finite_.add();
        return volts;
    }
    if (volts < config_.v_min) {
        clipped_low_.add();
        volts = config_.v_min;
    } else if (volts > config_.v_max) {
        clipped_high_.add();
        volts = config_.v_max;
    }
    if (config_.bits == 0) return volts;
    const double code = std::floor((volts - config_.v_min) / step_v_ + 0.5);
    if (code >= max_code_) return config_.v_max;  // the top level, exactly
    return config_.v_min + code * step_v_;
}

void AnalogChannel::reset_counters() noexcept {
    clipped_low_.reset();
    clipped_high_.reset();
    non_finite_.reset();
}

}  // namespace hil::daq
