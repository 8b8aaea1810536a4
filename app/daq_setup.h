#pragma once

#include <memory>

#include "app/run_config.h"
#include "core/signal_path.h"
#include "daq/card_front_end.h"
#include "daq/comedi_io.h"

namespace hil::app {

// The card model's options of a config: the wiring scales from the plant's parameters (k_v,
// i_max, ω_v, α; load wiring for the reduced model), noise, delays and seed.
daq::SimOptions card_options(const RunConfig& config);

// Per sensor, the σ of what the controller side reads: the channel's quantisation (step/√12)
// and daq.ai_noise_V, in engineering units; for the ideal backend the "sim" card's
// quantisation alone. The observer's default measurement noise.
std::array<double, kSensorCount> daq_measurement_noise(const RunConfig& config);

// The sensors the controller side reads (bit 1 << Sensor): the plant's, less those the rig
// lacks (observer.sensors).
std::uint8_t needed_sensors(const RunConfig& config);

// The config's Comedi board opened and its wires checked for `role`. Throws daq::ComediError
// (bad_input: no device, no permission, wiring the board cannot carry; otherwise the board
// failed writing the safe values).
std::unique_ptr<daq::ComediIo> open_comedi(const RunConfig& config, daq::WireRole role);

// The in-process DAQ path of a validated config ("ideal", "sim", or "comedi": every signal out
// and back in on one board; a "udp" config runs as two nodes instead). Throws
// std::invalid_argument if the card set cannot carry the wiring, daq::ComediError as
// open_comedi.
std::unique_ptr<SignalPath> make_daq_path(const RunConfig& config);

// make_setup() with the config's DAQ path in place.
SimulationSetup make_wired_setup(const RunConfig& config);

}  // namespace hil::app
