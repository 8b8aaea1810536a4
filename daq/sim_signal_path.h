#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/signal_path.h"
#include "daq/card_front_end.h"

namespace hil::daq {

// The "sim" DAQ backend: the plant's outputs and the controller's command pass through the
// channels of a card set as they would through real converters, in one process. The converters
// are a CardFrontEnd (noise, clipping, quantization, transport delay; see card_front_end.h);
// sense() digitizes every wired AI and decodes the volts at once (decode_sensor_frame, which
// rebuilds p_L = p1 − α p2 for chamber wiring), actuate() turns the command into AO volts,
// converts them and gives the valve the engineering value. The split HIL nodes use the same
// two pieces with UDP between them.
// Everything is allocated in the constructor; sense()/actuate() do not allocate, lock or
// block. Deterministic given the seed and the sequence of calls.
// Not thread-safe: one thread (the loop) calls sense/actuate; counters are readable anywhere.
class SimSignalPath final : public hil::SignalPath {
  public:
    static constexpr std::size_t kMaxDelayPeriods = CardFrontEnd::kMaxDelayPeriods;

    // Throws std::invalid_argument for an invalid option or a card set that cannot carry the
    // wiring (see ChannelMap).
    SimSignalPath(std::span<const CardProfile> cards, const SimOptions& options);
    SimSignalPath(const CardProfile& card, const SimOptions& options)
        : SimSignalPath(std::span<const CardProfile>(&card, 1), options) {}

    Measurement sense(const Measurement& truth) override;
    double actuate(double command_a) override;

    const ChannelMap& channels() const noexcept { return cards_.channels(); }
    const SimOptions& options() const noexcept { return cards_.options(); }
    // Clipped samples summed over all AI channels, and on the AO channel.
    std::uint64_t ai_clipped() const noexcept { return cards_.ai_clipped(); }
    std::uint64_t ao_clipped() const noexcept { return cards_.ao_clipped(); }
    void reset_counters() noexcept { cards_.reset_counters(); }

  private:
    CardFrontEnd cards_;
};

}  // namespace hil::daq
