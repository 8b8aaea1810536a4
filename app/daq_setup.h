#pragma once

#include <memory>

#include "core/run_config.h"
#include "core/signal_path.h"

namespace hil::app {

// The in-process DAQ path of a validated config ("ideal" or "sim"; a "udp" config runs as two
// nodes instead). Throws std::invalid_argument if the card set cannot carry the wiring.
std::unique_ptr<SignalPath> make_daq_path(const RunConfig& config);

// make_setup() with the config's DAQ path in place.
SimulationSetup make_wired_setup(const RunConfig& config);

}  // namespace hil::app
