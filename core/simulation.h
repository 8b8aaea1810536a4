#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "controller.h"
#include "integrator.h"
#include "plant_model.h"
#include "reference.h"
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
    std::unique_ptr<Waveform> reference;  // θ_d in rad
    std::unique_ptr<SignalPath> signal_path;  // null: ideal wires
};

// NonFiniteCommand leaves `out` unfilled (the controller produced no usable u); the other
// failures fill `out` with the valid row for t_k and fail while advancing past it.
enum class StepStatus { Ok, NonFiniteCommand, NonFiniteState, IntegratorFailed };

// The one control/plant loop of DESIGN.md: GUI, batch and nodes all drive this step.
// step() allocates nothing, takes no lock and does no I/O.
class Simulation {
public:
    explicit Simulation(SimulationSetup setup);

    // One control period: sense, control, clip, actuate, advance the plant.
    // `out` receives the row for t_k (state at t_k, command held over the period).
    StepStatus step(Sample& out);

    // Back to the initial state at t = 0 with the controller's memory cleared.
    void reset();

    double time_s() const { return static_cast<double>(period_index_) * period_s_; }
    std::uint64_t period_index() const { return period_index_; }
    double period_s() const { return period_s_; }
    const PlantState& state() const { return state_; }
    const PlantModel& plant() const { return *plant_; }
    Controller& controller() { return *controller_; }
    // After a failed step: which state turned non-finite (or "u" for the command).
    const char* failed_variable() const { return failed_variable_; }
    double failed_time_s() const { return failed_time_s_; }
    // A readable description of the failure, for the caller to print (allocates).
    std::string failure_message() const;

private:
    std::unique_ptr<PlantModel> plant_;
    std::unique_ptr<Integrator> integrator_;
    std::unique_ptr<Controller> controller_;
    std::unique_ptr<Waveform> reference_;
    std::unique_ptr<SignalPath> signal_path_;
    double period_s_;
    PlantState state_;
    std::uint64_t period_index_ = 0;
    bool in_contact_ = false;
    const char* failed_variable_ = nullptr;
    double failed_time_s_ = 0.0;
    StepStatus failure_ = StepStatus::Ok;
};

}  // namespace hil
