#pragma once

#include <string>
#include <utility>
#include <vector>

#include "controllers/controller_info.h"
#include "external_plant.h"
#include "integrator.h"
#include "measurement_filters.h"
#include "observer_config.h"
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

// controller.replay: the recording whose u_A column a replay controller plays back.
struct ReplayConfig {
    std::string path;  // as given (for saving)
    std::string column = "u_A";
    std::shared_ptr<const ReplayTrack> track;  // loaded by the config reader
    int last_line = 0;                         // the file's line of the track's last row
};

// The paper's reference: θ_d = 10° sin(2π · 1 Hz · t).
inline WaveConfig paper_reference() {
    WaveConfig w;
    w.shape.amplitude = 10.0 * kRadPerDeg;
    return w;
}

// docs/model.md §6.1-§6.2: what the world does to the rig. Off: no τ_ext, the parameter p_s.
struct DisturbanceConfig {
    bool torque_on = false;
    WaveConfig torque;  // N·m
    bool supply_on = false;
    WaveConfig supply;  // Pa (step or csv)
    bool payload_on = false;
    WaveConfig payload;  // kg added to the arm (§6.1)
};

// A simulated run: the model, the controller, the references, faults and the integrator. What
// is not physics (the DAQ path, the RT worker's scheduling) is added by app/run_config.h.
struct SimConfig {
    std::string description;
    PlantKind plant_model = PlantKind::TwoChamber;
    PlantParameters plant;
    ControllerKind controller = ControllerKind::Backstepping;
    ControllerGains gains;  // every controller's; the run uses those of `controller`
    // The controller's own model: the plant's parameters with these replaced.
    std::vector<std::pair<std::string, double>> controller_model_overrides;
    WaveConfig stimulus;            // open loop only, in A
    ReplayConfig replay;            // replay only
    DerivativeOptions derivatives;  // backstepping: controller.derivatives
    AdaptationBounds adaptation = default_adaptation_bounds();  // controller.adaptation
    WaveConfig reference = paper_reference();                   // in rad
    FilterConfigs filters{};  // controller.filters: per sensor channel, none by default
    ObserverConfig observer;  // observer: none by default
    DisturbanceConfig disturbance;
    FaultList faults;
    unsigned long long faults_seed = 1;  // the noise faults' generator (GSL mt19937)
    SafetyLimits safety;
    IntegratorSettings integrator;
    double control_period_s = 1e-3;
    // false lets a control period / sub-step pair that the plant's stiffness makes unstable run
    // anyway (to watch an integration blow up); the run then ends non-finite.
    bool check_time_step = true;
    double duration_s = 5.0;
    double t_ss_s = 2.0;
    // plant.model "fmu": the FMU that is the plant (app/config_fmu.*); plant_model then names the
    // native model whose sensors it gives (two_chamber when it gives p1 and p2).
    std::shared_ptr<const ExternalPlantFactory> external_plant;
};

inline constexpr Range kControlPeriodRange{1e-4, 1e-2};
inline constexpr Range kSubstepRange{1, 1000};
inline constexpr Range kDurationRange{1e-3, 86400.0};
inline constexpr Range kToleranceRange{1e-14, 1e-2};
inline constexpr Range kFrequencyRange{1e-3, 100.0};
inline constexpr Range kSweepDurationRange{1e-3, 86400.0};
inline constexpr Range kStimulusRange{-1.0, 1.0};  // A

// The plant's parameters with the controller's overrides applied (keys already validated).
PlantParameters controller_model(const SimConfig& config);

// Whether the run uses any of docs/model.md §6 (disturbance, faults, safety): its CSV and
// summary then carry their columns and fields; otherwise they have none of them.
bool uses_real_rig(const SimConfig& config);
bool has_sensor_fault(const SimConfig& config);

// Number of control periods the run lasts (duration rounded to whole periods).
unsigned long long period_count(const SimConfig& config);

// Throws std::invalid_argument, naming the problem, for a table whose samples cannot drive it.
std::unique_ptr<Waveform> make_waveform(const WaveConfig& wave);
std::unique_ptr<Controller> make_controller(const SimConfig& config);

// The live part of a config: what the running loop can take through its mailbox.
LiveSettings live_settings(const SimConfig& config);

// The filters and observer between the wires and the controller.
SensorProcessing make_sensor_processing(const SimConfig& config);

// The sensors a config's wiring carries for its plant model (every one, or the observer's).
std::array<bool, kSensorCount> sensed_channels(const SimConfig& config);

// The simulation of a validated config, with ideal wires; callers add a DAQ path. Throws
// std::invalid_argument as make_waveform does.
SimulationSetup make_setup(const SimConfig& config);

}  // namespace hil
