#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/signal_path.h"
#include "daq/channel_map.h"
#include "daq/delay_line.h"
#include "daq/gaussian_noise.h"

namespace hil::daq {

struct SimOptions {
    WiringParams wiring;
    double ai_noise_sigma_v = 0.0;     // Gaussian noise added in volts before the ADC, σ ≥ 0
    double ao_noise_sigma_v = 0.0;     // likewise after the DAC, before the valve sees it
    std::size_t ai_delay_periods = 0;  // transport delay of the measurements, whole periods
    std::size_t ao_delay_periods = 0;  // transport delay of the command, whole periods
    std::uint64_t seed = 1;  // AI and AO draw from two independent streams derived from it
};

// The "sim" DAQ backend: the plant's outputs and the controller's command pass through the
// channels of a card set as they would through real converters. Per period and channel:
//   engineering value → volts → + N(0, σ²) → clip to the card range (counted) →
//   round to the card's 2^bits levels → transport delay of N periods → engineering value.
// sense() does this for every wired AI (and rebuilds p_L = p1 − α p2 for chamber wiring);
// actuate() for the command on the AO. Delay 0 delivers in the same period; with delay N the
// value written in period k comes out in period k + N, and during the first N periods the
// first value is repeated (the line is taken to have held it before the run began).
// Everything is allocated in the constructor; sense()/actuate() do not allocate, lock or
// block. Deterministic given the seed and the sequence of calls.
// Not thread-safe: one thread (the loop) calls sense/actuate; counters are readable anywhere.
class SimSignalPath final : public hil::SignalPath {
  public:
    static constexpr std::size_t kMaxDelayPeriods = 1u << 20;

    // Throws std::invalid_argument for an invalid option or a card set that cannot carry the
    // wiring (see ChannelMap).
    SimSignalPath(std::span<const CardProfile> cards, const SimOptions& options);
    SimSignalPath(const CardProfile& card, const SimOptions& options)
        : SimSignalPath(std::span<const CardProfile>(&card, 1), options) {}

    Measurement sense(const Measurement& truth) override;
    double actuate(double command_a) override;

    const ChannelMap& channels() const noexcept { return map_; }
    const SimOptions& options() const noexcept { return options_; }
    // Clipped samples summed over all AI channels, and on the AO channel.
    std::uint64_t ai_clipped() const noexcept;
    std::uint64_t ao_clipped() const noexcept { return map_.ao().clipped(); }
    void reset_counters() noexcept;

  private:
    using AiFrame = std::array<double, ChannelMap::kMaxAi>;  // volts, in channel order

    ChannelMap map_;
    SimOptions options_;
    GaussianNoise ai_noise_;
    GaussianNoise ao_noise_;
    DelayLine<AiFrame> ai_delay_;
    DelayLine<double> ao_delay_;
};

}  // namespace hil::daq
