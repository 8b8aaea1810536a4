#pragma once

#include <optional>
#include <string>

#include "core/range.h"
#include "core/run_config.h"
#include "daq/backend.h"
#include "daq/comedi_wiring.h"
#include "fmi/fmu_plant.h"

namespace hil {

// The DAQ between plant and controller (daq/backend.h: ideal wires, a card model, or the split
// HIL of Figure 6 over UDP with the card model applied at the plant).
struct DaqConfig {
    daq::Backend backend = daq::Backend::Ideal;
    std::string profile = "sim";  // a card or card set: "usb-5817+usb-5817+usb-5820", ...
    double ai_noise_v = 0.0;
    double ao_noise_v = 0.0;
    int ai_delay_periods = 0;
    int ao_delay_periods = 0;
    unsigned long long seed = 1;
    std::string bind_address = "127.0.0.1";  // udp: this node's address
    std::string peer_address = "127.0.0.1";  // udp: the other node's, the only sender heard
    std::string key_file;                    // udp: the nodes' shared key (link_key.h)
    int plant_port = 47810;                  // udp: the plant node listens here for u
    int controller_port = 47811;             // udp: the controller node listens here for sensors
    int watchdog_periods = 50;               // udp: periods without a command before u := 0
    int hold_periods = 3;                    // udp: ... before the held command decays to 0
    double decay_s = 0.010;                  // udp: that decay's time constant
    daq::ComediSpec comedi;                  // comedi: the device and its wires
    // daq.csv_values "measured": the CSV's state columns hold what the controller read through
    // the DAQ (a rig's recording: noise, quantization, delay), not the model's state.
    bool csv_measured = false;
};

// How a paced run is scheduled (the RT worker's settings).
struct RealtimeConfig {
    int priority = 80;  // SCHED_FIFO priority
    int cpu = -1;       // CPU affinity; -1 = none
};

// A whole run, as one JSON config describes it (app/config_json.* reads and writes it): the
// simulation core runs plus how it is wired and scheduled here.
struct RunConfig : SimConfig {
    DaqConfig daq;
    RealtimeConfig realtime;
    // plant.model "fmu": the FMU and its mapping; SimConfig::external_plant is built from it.
    std::optional<fmi::FmuSpec> plant_fmu;
};

inline constexpr Range kDelayPeriodsRange{0, 1000};
inline constexpr Range kPortRange{1024, 65535};
inline constexpr Range kWatchdogRange{1, 100000};
inline constexpr Range kNoiseRange{0.0, 10.0};  // V

}  // namespace hil
