#pragma once

#include <array>
#include <cstddef>
#include <span>

#include "core/measurement.h"
#include "daq/channel_map.h"

namespace hil::daq {

// The analog-input volts of one period, one value per wired AI channel in ChannelMap order
// (ai(0) .. ai(count − 1)): what travels in a sensor datagram of the split HIL, and what the
// "sim" backend carries between its converters and the controller. Plain data, no allocation.
struct SensorFrame {
    std::array<double, ChannelMap::kMaxAi> volts{};
    std::size_t count = 0;

    std::span<const double> values() const noexcept { return {volts.data(), count}; }
};

// The controller side of the AI wires: each channel's volts back to its engineering value
// (AnalogChannel::to_eng, no clipping or quantization: that happened at the converter). With
// chamber wiring p_L = p1 − α·p2 is rebuilt from the *sensed* p1, p2; with load wiring p1 and
// p2 are NaN (not wired). volts.size() must equal map.ai_count(); extra values are ignored,
// missing channels and sensors left unwired (WiringParams::unwired) read NaN. Never allocates or
// throws.
Measurement decode_sensor_frame(const ChannelMap& map, std::span<const double> volts) noexcept;

// The command u on the AO wire, in both directions (AnalogChannel's linear scale,
// ±10 V ↔ ±i_max): what the controller writes, and what the valve makes of the volts that
// reach it. Quantization and clipping are the converter's (CardFrontEnd::convert_command).
inline double command_to_volts(const ChannelMap& map, double u_a) noexcept {
    return map.ao().to_volts(u_a);
}
inline double command_from_volts(const ChannelMap& map, double volts) noexcept {
    return map.ao().to_eng(volts);
}

}  // namespace hil::daq
