#pragma once

#include <cstdint>
#include <memory>

#include "disturbance.h"
#include "external_plant.h"
#include "faults.h"
#include "integrator.h"
#include "measurement.h"
#include "plant_model.h"

namespace hil {

// DaqFailed: the signal path's I/O failed (SignalPath::failed; a real board's insnlist).
enum class PeriodStatus {
    Ok,
    NonFiniteCommand,
    NonFiniteState,
    IntegratorFailed,
    SafetyStop,
    DaqFailed,
    PlantFailed  // an external plant (an FMU) refused a step
};

// What the real rig adds around the ideal plant (docs/model.md §6). Empty: the ideal rig.
struct RigSetup {
    std::unique_ptr<Waveform> torque_nm;   // τ_ext(t); null: none
    std::unique_ptr<Waveform> supply_pa;   // p_s,plant(t) before faults; null: the parameter p_s
    std::unique_ptr<Waveform> payload_kg;  // mass added to the arm (t); null: none
    FaultList faults;
    std::uint64_t faults_seed = 1;
    bool empty() const { return !torque_nm && !supply_pa && !payload_kg && faults.count == 0; }
};

// The plant half of the loop: the model, its integrator and state, the end-stop contact,
// the non-finite check, and the rig's disturbances and faults (sensor faults act on the true
// outputs before the DAQ). A split HIL's plant node runs only this half.
class PlantStage {
  public:
    // With `external` (an FMU plant), the periods are its steps and its outputs the
    // measurement; the native model of `kind` then only holds the parameters the rig's faults
    // and the controller's model read. Instantiates it here: throws std::runtime_error if it
    // cannot be.
    PlantStage(PlantKind kind, const PlantParameters& parameters,
               const IntegratorSettings& integrator, RigSetup rig = {}, double period_s = 1e-3,
               const ExternalPlantFactory* external = nullptr);

    // At t_k, before measuring: faults take effect or clear, τ_ext and p_s,plant are evaluated
    // and held over the period. Does nothing on an ideal rig. No allocation.
    void begin_period(double t_s);
    Measurement measure() const {
        return external_ ? external_->measurement() : plant_->measure(state_);
    }
    // What the sensors send to the DAQ: `truth` through the sensor faults.
    Measurement sense(const Measurement& truth, double t_s) {
        return faults_.empty() ? truth : faults_.sense(truth, t_s);
    }
    // Advances one period with u held; `endstop_hit` tells whether a contact began.
    PeriodStatus advance(double u_a, double period_s, bool& endstop_hit);
    void reset();
    void set_parameters(const PlantParameters& parameters) { plant_->set_parameters(parameters); }
    // Adds a fault while running (no allocation); false when the list is full.
    bool inject(const FaultSpec& spec) {
        rig_on_ = true;
        return faults_.inject(spec);
    }

    // The native model's state; an external plant's state is its own (external()).
    const PlantState& state() const { return state_; }
    const ExternalPlant* external() const { return external_.get(); }
    const PlantModel& plant() const { return *plant_; }
    // After a failed advance: the state that turned non-finite ("integrator" for GSL).
    const char* failed_variable() const { return failed_variable_; }
    double tau_ext_nm() const { return plant_->inputs().tau_ext_nm; }
    double supply_pa() const;  // p_s,plant this period
    std::uint32_t faults_active() const { return faults_.active_bits(); }
    FaultReport fault_report() const { return faults_.report(); }

  private:
    PeriodStatus advance_external(double u_a, double period_s, bool& endstop_hit);

    std::unique_ptr<PlantModel> plant_;
    std::unique_ptr<Integrator> integrator_;
    std::unique_ptr<ExternalPlant> external_;
    PlantState state_;
    Disturbance disturbance_;
    FaultInjector faults_;
    bool rig_on_;
    bool in_contact_ = false;
    double t_s_ = 0.0;  // the period's start, for an external plant's step
    const char* failed_variable_ = nullptr;
};

}  // namespace hil
