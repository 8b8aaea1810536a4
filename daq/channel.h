#pragma once

#include <cstdint>
#include <string>

#include "daq/relaxed_counter.h"

namespace hil::daq {

// One analog channel of a DAQ card: its electrical range, its resolution and the linear scale
// between volts and the engineering unit of the signal it carries.
struct ChannelConfig {
    std::string name = "channel";  // appears in error messages and reports, e.g. "theta"
    std::string unit;              // engineering unit, e.g. "rad", "Pa", "A"
    double v_min = -10.0;          // electrical range of the card channel, V
    double v_max = 10.0;
    int bits = 16;           // converter resolution; 0 = ideal (no quantization, still clipped)
    double eng_min = -10.0;  // engineering value at v_min
    double eng_max = 10.0;   // engineering value at v_max (may be < eng_min: inverted sensor)
};

// A ChannelConfig on the card range [v_min, v_max] whose scale passes through two points of the
// sensor's own specification (eng_a ↔ volts_a, eng_b ↔ volts_b). eng_min/eng_max are obtained
// by extending that line to the ends of the card range, so a 0–10 V transmitter on a ±10 V
// input keeps its own scale (0–25 MPa ↔ 0–10 V reads −25 MPa at −10 V). Throws
// std::invalid_argument if the two points coincide in volts or are not finite.
ChannelConfig scaled_channel(std::string name, std::string unit, double v_min, double v_max,
                             int bits, double eng_a, double volts_a, double eng_b, double volts_b);

// Quantization convention (documented once, used everywhere): a b-bit converter has 2^b codes
// k = 0 .. 2^b − 1 spread evenly over the whole range, *including both ends*:
//     level(k) = v_min + k·step,  step = (v_max − v_min) / (2^b − 1),
// so v_min and v_max are exact levels (16 bits on ±10 V: step = 20/65535 V ≈ 0.305 mV).
// A voltage is first clipped to [v_min, v_max], then rounded to the nearest level; a voltage
// exactly half-way rounds up (towards v_max). Consequence worth knowing: with an even number of
// codes the midpoint of a symmetric range is *not* a level, so 0 V on ±10 V reads +step/2
// (0.15 mV at 16 bits, 4.9 mV at 11 bits). Real bipolar converters often use step = range/2^b
// with 0 V as a code instead; that convention is not modelled here.
class AnalogChannel {
  public:
    static constexpr int kMaxBits = 32;

    // Validates the configuration; throws std::invalid_argument with a message naming the
    // channel, the field, the offending value and the allowed range.
    explicit AnalogChannel(ChannelConfig config);

    const ChannelConfig& config() const noexcept { return config_; }
    const std::string& name() const noexcept { return config_.name; }

    // Linear scale between engineering units and volts (no clipping, no quantization).
    double to_volts(double eng) const noexcept {
        return config_.v_min + (eng - config_.eng_min) * volts_per_eng_;
    }
    double to_eng(double volts) const noexcept {
        return config_.eng_min + (volts - config_.v_min) * eng_per_volt_;
    }

    // Clip to [v_min, v_max] (counting clipped samples), then round to the nearest level (see
    // above). NaN passes through unchanged and is counted as non-finite; ±inf clips.
    // Never allocates, never throws.
    double quantize(double volts) noexcept;

    // The level spacing in volts; 0 for an ideal (0-bit) channel.
    double step_v() const noexcept { return step_v_; }
    // Number of codes, 2^bits; 0 for an ideal channel.
    std::uint64_t levels() const noexcept;

    std::uint64_t clipped_low() const noexcept { return clipped_low_.value(); }
    std::uint64_t clipped_high() const noexcept { return clipped_high_.value(); }
    std::uint64_t clipped() const noexcept { return clipped_low() + clipped_high(); }
    std::uint64_t non_finite() const noexcept { return non_finite_.value(); }
    void reset_counters() noexcept;

  private:
    ChannelConfig config_;
    double step_v_ = 0.0;
    double max_code_ = 0.0;
    double volts_per_eng_ = 1.0;
    double eng_per_volt_ = 1.0;
    RelaxedCounter clipped_low_;
    RelaxedCounter clipped_high_;
    RelaxedCounter non_finite_;
};

}  // namespace hil::daq
