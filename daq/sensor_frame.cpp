#include "daq/sensor_frame.h"

#include <limits>

namespace hil::daq {

Measurement decode_sensor_frame(const ChannelMap& map, std::span<const double> volts) noexcept {
    constexpr double kNotWired = std::numeric_limits<double>::quiet_NaN();
    Measurement sensed{kNotWired, kNotWired, kNotWired, kNotWired,
                       kNotWired, kNotWired, kNotWired};  // what no channel carries
    for (std::size_t i = 0; i < map.ai_count(); ++i) {
        const double v = i < volts.size() ? volts[i] : kNotWired;
        set_sensor_value(sensed, map.ai_sensor(i), map.ai(i).to_eng(v));
    }
    if (map.wiring().pressures == PressureWiring::chambers) {
        sensed.p_L_pa = sensed.p1_pa - map.wiring().alpha * sensed.p2_pa;
    }
    return sensed;
}

}  // namespace hil::daq
