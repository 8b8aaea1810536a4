#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "core/measurement.h"
#include "daq/channel_map.h"
#include "daq/delay_line.h"
#include "daq/gaussian_noise.h"
#include "daq/sensor_frame.h"

namespace hil::daq {

struct SimOptions {
    WiringParams wiring;
    double ai_noise_sigma_v = 0.0;     // Gaussian noise added in volts before the ADC, σ ≥ 0
    double ao_noise_sigma_v = 0.0;     // likewise after the DAC, before the valve sees it
    std::size_t ai_delay_periods = 0;  // transport delay of the measurements, whole periods
    std::size_t ao_delay_periods = 0;  // transport delay of the command, whole periods
    std::uint64_t seed = 1;  // AI and AO draw from two independent streams derived from it
};

// The converters of a card set, seen from the plant's side of the wires. Per period:
//   digitize_sensors: each wired sensor's true value → volts → + N(0, σ_ai²) → clip to the
//                     card range (counted) → round to the card's 2^bits levels → transport
//                     delay → the AI volts (SensorFrame, ChannelMap order);
//   convert_command:  the AO volts a controller wrote → + N(0, σ_ao²) → clip → quantize →
//                     delay → the volts that reach the valve.
// Delay 0 delivers in the same period; with delay N the value written in period k comes out in
// period k + N, and during the first N periods the first value is repeated. The in-process
// "sim" backend (SimSignalPath) decodes the volts at once; the split HIL's plant node sends
// them over UDP and the controller node decodes them (decode_sensor_frame).
// Everything is allocated in the constructor; the per-period calls never allocate, lock, block
// or throw. Deterministic given the seed and the sequence of calls. One thread converts;
// the channel counters are readable from any thread.
class CardFrontEnd {
  public:
    static constexpr std::size_t kMaxDelayPeriods = 1u << 20;

    // Throws std::invalid_argument for an invalid option or a card set that cannot carry the
    // wiring (see ChannelMap).
    CardFrontEnd(std::span<const CardProfile> cards, const SimOptions& options);

    SensorFrame digitize_sensors(const Measurement& truth) noexcept;
    double convert_command(double volts) noexcept;

    ChannelMap& channels() noexcept { return map_; }
    const ChannelMap& channels() const noexcept { return map_; }
    const SimOptions& options() const noexcept { return options_; }
    // Clipped samples summed over all AI channels, and on the AO channel.
    std::uint64_t ai_clipped() const noexcept;
    std::uint64_t ao_clipped() const noexcept { return map_.ao().clipped(); }
    void reset_counters() noexcept;

  private:
    ChannelMap map_;
    SimOptions options_;
    GaussianNoise ai_noise_;
    GaussianNoise ao_noise_;
    DelayLine<SensorFrame> ai_delay_;
    DelayLine<double> ao_delay_;
};

}  // namespace hil::daq
