#pragma once

#include <string>
#include <utility>
#include <vector>

#include "controllers/controller_info.h"
#include "integrator.h"
#include "parameters.h"
#include "plant_model.h"
#include "range.h"
#include "reference.h"
#include "simulation.h"
#include "units.h"

namespace hil {

// One waveform in the units of its use: rad for the reference θ_d, A for the stimulus u.
struct WaveConfig {
    WaveShape shape;
    std::string table_file;  // WaveKind::Table: where the samples came from (for saving)
    TableWave table;         // WaveKind::Table: the samples, loaded by the caller
};

// The paper's reference: θ_d = 10° sin(2π · 1 Hz · t).
inline WaveConfig paper_reference() {
    WaveConfig w;
    w.shape.amplitude = 10.0 * kRadPerDeg;
    return w;
}

// The DAQ between plant and controller. "ideal" keeps the wires perfect (the default);
// "sim" passes every channel through a card model; "udp" is the split HIL of Figure 6
// (`hilbench plant-node` and `controller-node`), the card model applied at the plant.
struct DaqConfig {
    std::string backend = "ideal";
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
};

// MODEL.md section 6: what the world does to the rig. Off: no τ_ext, the parameter p_s.
struct DisturbanceConfig {
    bool torque_on = false;
    WaveConfig torque;  // N·m
    bool supply_on = false;
    WaveConfig supply;  // Pa (step or csv)
};

// How a paced run is scheduled (the RT worker's settings).
struct RealtimeConfig {
    int priority = 80;  // SCHED_FIFO priority
    int cpu = -1;       // CPU affinity; -1 = none
};

// A whole run, as one JSON config describes it (app/config_json.* reads and writes it).
struct RunConfig {
    std::string description;
    PlantKind plant_model = PlantKind::TwoChamber;
    PlantParameters plant;
    ControllerKind controller = ControllerKind::Backstepping;
    ControllerGains gains;  // every controller's; the run uses those of `controller`
    // The controller's own model: the plant's parameters with these replaced.
    std::vector<std::pair<std::string, double>> controller_model_overrides;
    WaveConfig stimulus;                       // open loop only, in A
    WaveConfig reference = paper_reference();  // in rad
    DaqConfig daq;
    DisturbanceConfig disturbance;
    FaultList faults;
    unsigned long long faults_seed = 1;  // the noise faults' generator (GSL mt19937)
    SafetyLimits safety;
    RealtimeConfig realtime;
    IntegratorSettings integrator;
    double control_period_s = 1e-3;
    // false lets a control period / sub-step pair that the plant's stiffness makes unstable run
    // anyway (to watch an integration blow up); the run then ends non-finite.
    bool check_time_step = true;
    double duration_s = 5.0;
    double t_ss_s = 2.0;
};

inline constexpr Range kControlPeriodRange{1e-4, 1e-2};
inline constexpr Range kSubstepRange{1, 1000};
inline constexpr Range kDurationRange{1e-3, 86400.0};
inline constexpr Range kToleranceRange{1e-14, 1e-2};
inline constexpr Range kFrequencyRange{1e-3, 100.0};
inline constexpr Range kSweepDurationRange{1e-3, 86400.0};
inline constexpr Range kStimulusRange{-1.0, 1.0};  // A
inline constexpr Range kDelayPeriodsRange{0, 1000};
inline constexpr Range kPortRange{1024, 65535};
inline constexpr Range kWatchdogRange{1, 100000};
inline constexpr Range kNoiseRange{0.0, 10.0};  // V

// The plant's parameters with the controller's overrides applied (keys already validated).
PlantParameters controller_model(const RunConfig& config);

// Whether the run uses any of MODEL.md section 6 (disturbance, faults, safety): its CSV and
// summary then carry their columns and fields; otherwise they stay as they were.
bool uses_real_rig(const RunConfig& config);
bool has_sensor_fault(const RunConfig& config);

// Number of control periods the run lasts (duration rounded to whole periods).
unsigned long long period_count(const RunConfig& config);

// Throws std::invalid_argument, naming the problem, for a table whose samples cannot drive it.
std::unique_ptr<Waveform> make_waveform(const WaveConfig& wave);
std::unique_ptr<Controller> make_controller(const RunConfig& config);

// The live part of a config: what the running loop can take through its mailbox.
LiveSettings live_settings(const RunConfig& config);

// The simulation of a validated config, with ideal wires; callers add a DAQ path. Throws
// std::invalid_argument as make_waveform does.
SimulationSetup make_setup(const RunConfig& config);

}  // namespace hil
