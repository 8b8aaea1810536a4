#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "control_stage.h"
#include "plant_stage.h"
#include "sample.h"
#include "signal_path.h"

namespace hil {

// Everything one run needs, built (and validated) before the first period.
struct SimulationSetup {
    PlantKind plant_kind = PlantKind::TwoChamber;
    PlantParameters plant_parameters;
    IntegratorSettings integrator;
    double period_s = 1e-3;
    std::unique_ptr<Controller> controller;
    WaveShape reference;                        // θ_d in rad
    std::unique_ptr<Waveform> reference_table;  // when reference.kind is Table
    std::unique_ptr<SignalPath> signal_path;    // null: ideal wires
    RigSetup rig;                               // disturbances and faults (docs/model.md §6)
    SafetyLimits safety;                        // the safety monitor, off by default
    SensorProcessing sensing;                   // filters and observer (default: none)
    // An FMU plant instead of the native model of plant_kind (null: the native one)
    std::shared_ptr<const ExternalPlantFactory> external_plant;
};

// Everything that may change while a run goes on, crossing into the loop whole.
struct LiveSettings {
    ControllerSettings controller;
    WaveShape reference;
    PlantParameters plant;
    // Non-zero: the generation the rows carry from this change on (a poster numbering its
    // changes can tell which of them reached the loop); 0: one more than before.
    std::uint32_t generation = 0;
};

// Fills the row for t_k from the true plant outputs and the controller's output.
void fill_sample(Sample& out, std::uint64_t sequence, double t_s, const Measurement& truth,
                 const ControlOutput& control);
// The rig's columns of that row (docs/csv.md): τ_ext, p_s,plant and the active faults of this
// period, and θ as the controller sees it. Both loops (this one and the plant node) fill them so.
void fill_rig_columns(Sample& out, const PlantStage& plant, double theta_measured_rad);
// What a failed period says: which state (or u) turned non-finite and when, or the integrator.
std::string failure_text(PeriodStatus status, const char* variable, double t_s);

// The one control/plant loop (docs/model.md §5.5): GUI, batch and nodes all drive these
// stages; this class runs both halves in one process. run_period() allocates nothing, takes no lock
// and does no I/O. NonFiniteCommand leaves `out` unfilled; the other failures fill `out` with the
// valid row for t_k and fail while advancing past it.
class Simulation {
  public:
    explicit Simulation(SimulationSetup setup);

    // One control period: sense, control, clip, actuate, advance the plant.
    PeriodStatus run_period(Sample& out);
    // Back to the initial state at t = 0 with the controller's memory cleared.
    void reset();
    // Applies live changes at this period boundary; the next sample carries the new
    // generation. No allocation. The caller validated the parameters.
    void apply(const LiveSettings& settings);
    std::uint32_t settings_generation() const { return settings_generation_; }

    double time_s() const { return static_cast<double>(period_index_) * period_s_; }
    std::uint64_t period_index() const { return period_index_; }
    double period_s() const { return period_s_; }
    const PlantState& state() const { return plant_.state(); }
    const PlantModel& plant() const { return plant_.plant(); }
    ControlStage& control() { return control_; }
    const ControlStage& control() const { return control_; }
    PlantStage& plant_stage() { return plant_; }
    const PlantStage& plant_stage() const { return plant_; }
    Controller& controller() { return control_.controller(); }
    SignalPath& signal_path() { return *signal_path_; }
    const SignalPath& signal_path() const { return *signal_path_; }
    PeriodStatus failure() const { return failure_; }
    // A readable description of the last failure, for the caller to print (allocates).
    std::string failure_message() const;

  private:
    PlantStage plant_;
    ControlStage control_;
    std::unique_ptr<SignalPath> signal_path_;
    double period_s_;
    std::uint64_t period_index_ = 0;
    std::uint32_t settings_generation_ = 0;
    PeriodStatus failure_ = PeriodStatus::Ok;
    const char* failed_variable_ = nullptr;
    double failed_time_s_ = 0.0;
};

}  // namespace hil
