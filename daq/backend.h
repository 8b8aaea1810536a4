#pragma once

#include "core/enum_names.h"

namespace hil::daq {

// What sits between the plant and the controller (the config's daq.backend).
enum class Backend {
    Ideal,   // perfect wires
    Sim,     // every channel through a card model (range, bits, noise, delay)
    Udp,     // the split HIL of Figure 6: two processes, the card model applied at the plant
    Comedi,  // a real board through comedilib (comedi_signal_path.h); its wiring: daq.comedi
};

inline constexpr EnumName<Backend> kBackendNames[] = {
    {Backend::Ideal, "ideal", "ideal"},
    {Backend::Sim, "sim", "sim"},
    {Backend::Udp, "udp", "udp"},
    {Backend::Comedi, "comedi", "comedi"},
};
constexpr EnumNames<Backend> enum_names(Backend) { return kBackendNames; }

}  // namespace hil::daq
