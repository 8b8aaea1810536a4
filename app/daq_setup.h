#pragma once

#include <memory>

#include "app/run_config.h"
#include "core/signal_path.h"
#include "daq/card_front_end.h"

namespace hil::app {

// The card model's options of a config: the wiring scales from the plant's parameters (k_v,
// i_max, ω_v, α; load wiring for the reduced model), noise, delays and seed.
daq::SimOptions card_options(const RunConfig& config);

// Per sensor, the σ of what the controller side reads: the channel's quantisation (step/√12)
// and daq.ai_noise_V, in engineering units; for the ideal backend the "sim" card's
// quantisation alone. The observer's default measurement noise.
std::array<double, kSensorCount> daq_measurement_noise(const RunConfig& config);

// The in-process DAQ path of a validated config ("ideal" or "sim"; a "udp" config runs as two
// nodes instead). Throws std::invalid_argument if the card set cannot carry the wiring.
std::unique_ptr<SignalPath> make_daq_path(const RunConfig& config);

// make_setup() with the config's DAQ path in place.
SimulationSetup make_wired_setup(const RunConfig& config);

}  // namespace hil::app
