#include "daq/sim_signal_path.h"

namespace hil::daq {

SimSignalPath::SimSignalPath(std::span<const CardProfile> cards, const SimOptions& options)
    : cards_(cards, options) {}

Measurement SimSignalPath::sense(const Measurement& truth) {
    const SensorFrame frame = cards_.digitize_sensors(truth);
    return decode_sensor_frame(cards_.channels(), frame.values());
}

double SimSignalPath::actuate(double command_a) {
    const ChannelMap& map = cards_.channels();
    return command_from_volts(map, cards_.convert_command(command_to_volts(map, command_a)));
}

}  // namespace hil::daq
