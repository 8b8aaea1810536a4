#include "daq_setup.h"

#include <cmath>

#include "daq/card_profile.h"
#include "daq/channel_map.h"
#include "daq/comedi_signal_path.h"
#include "daq/signal_path_factory.h"

namespace hil::app {

daq::SimOptions card_options(const RunConfig& config) {
    const DaqConfig& d = config.daq;
    daq::SimOptions options;
    options.wiring.k_v_m_per_a = config.plant.k_v;
    options.wiring.i_max_a = config.plant.i_max;
    options.wiring.omega_v_rad_s = config.plant.omega_v;
    options.wiring.alpha = derive(config.plant).alpha;
    options.wiring.pressures = config.plant_model == PlantKind::Reduced
                                   ? daq::PressureWiring::load
                                   : daq::PressureWiring::chambers;
    options.ai_noise_sigma_v = d.ai_noise_v;
    options.ao_noise_sigma_v = d.ao_noise_v;
    options.ai_delay_periods = static_cast<std::size_t>(d.ai_delay_periods);
    options.ao_delay_periods = static_cast<std::size_t>(d.ao_delay_periods);
    options.seed = d.seed;
    // Sensors the rig lacks (an observer lists the ones it has) take no AI channel.
    const std::array<bool, kSensorCount> sensed = sensed_channels(config);
    for (int i = 0; i < kSensorCount; ++i)
        if (!sensed[static_cast<std::size_t>(i)]) options.wiring.unwired |= 1u << i;
    return options;
}

std::array<double, kSensorCount> daq_measurement_noise(const RunConfig& config) {
    std::array<double, kSensorCount> sigma = config.observer.default_measurement_noise;
    // No card model to know a real board's steps from: the "sim" card's (daq check measures).
    const bool ideal =
        config.daq.backend == daq::Backend::Ideal || config.daq.backend == daq::Backend::Comedi;
    const daq::SimOptions options = card_options(config);
    const daq::ChannelMap map(daq::parse_card_set(ideal ? "sim" : config.daq.profile),
                              options.wiring);
    const double noise_v = ideal ? 0.0 : config.daq.ai_noise_v;
    for (std::size_t i = 0; i < map.ai_count(); ++i) {
        const daq::AnalogChannel& ch = map.ai(i);
        const daq::ChannelConfig& c = ch.config();
        const double eng_per_volt = std::abs((c.eng_max - c.eng_min) / (c.v_max - c.v_min));
        const double step = ch.step_v();
        const double volts = std::sqrt(noise_v * noise_v + step * step / 12.0);
        sigma[static_cast<std::size_t>(map.ai_sensor(i))] = eng_per_volt * volts;
    }
    // p_L of chamber wiring is rebuilt as p1 − α p2: its σ follows from theirs.
    return sigma;
}

std::uint8_t needed_sensors(const RunConfig& config) {
    const daq::SimOptions options = card_options(config);
    std::uint8_t bits = 0;
    for (Sensor s : daq::ChannelMap::wired_sensors(options.wiring.pressures))
        if (!(options.wiring.unwired & (1u << static_cast<unsigned>(s))))
            bits |= static_cast<std::uint8_t>(1u << static_cast<unsigned>(s));
    return bits;
}

std::unique_ptr<daq::ComediIo> open_comedi(const RunConfig& config, daq::WireRole role) {
    auto board = std::make_unique<daq::ComediBoard>(config.daq.comedi.device);
    std::vector<daq::ResolvedWire> wires =
        daq::resolve_wiring(board->info(), config.daq.comedi, card_options(config).wiring, role,
                            needed_sensors(config));
    return std::make_unique<daq::ComediIo>(std::move(board), std::move(wires));
}

std::unique_ptr<SignalPath> make_daq_path(const RunConfig& config) {
    const DaqConfig& d = config.daq;
    if (d.backend == daq::Backend::Comedi) {
        return std::make_unique<daq::ComediSignalPath>(open_comedi(config, daq::WireRole::loopback),
                                                       derive(config.plant).alpha);
    }
    return daq::make_signal_path(d.backend, d.profile, card_options(config));
}

SimulationSetup make_wired_setup(const RunConfig& config) {
    SimulationSetup setup = make_setup(config);
    setup.signal_path = make_daq_path(config);
    return setup;
}

}  // namespace hil::app
