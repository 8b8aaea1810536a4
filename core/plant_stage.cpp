#include "plant_stage.h"

#include <cmath>

namespace hil {

PlantStage::PlantStage(PlantKind kind, const PlantParameters& parameters,
                       const IntegratorSettings& integrator, RigSetup rig, double period_s,
                       const ExternalPlantFactory* external)
    : plant_(make_plant(kind, parameters)),
      integrator_(make_integrator(integrator, plant_->dimension())),
      external_(external ? external->instantiate() : nullptr),
      state_(plant_->initial_state()),
      disturbance_(std::move(rig.torque_nm), std::move(rig.supply_pa), std::move(rig.payload_kg)),
      faults_(rig.faults, rig.faults_seed, period_s, plant_->derived().alpha,
              kind == PlantKind::TwoChamber),
      rig_on_(!disturbance_.empty() || !faults_.empty()) {}

void PlantStage::reset() {
    if (external_) external_->reset();
    state_ = plant_->initial_state();
    in_contact_ = false;
    failed_variable_ = nullptr;
    faults_.reset();
    plant_->set_inputs({});
}

void PlantStage::begin_period(double t_s) {
    t_s_ = t_s;
    if (!rig_on_) return;
    const PlantParameters& p = plant_->parameters();
    faults_.begin_period(t_s, measure());
    // A stuck spool stops where it is: ẋ_v (the last state of both models) becomes 0.
    if (faults_.spool_stuck_began()) state_[plant_->dimension() - 1] = 0.0;
    PlantInputs inputs;
    inputs.tau_ext_nm = disturbance_.torque_nm(t_s);
    inputs.payload_kg = disturbance_.payload_kg(t_s);
    inputs.supply_pa = faults_.supply_pa(disturbance_.supply_pa(t_s, p.p_s), p.p_t, t_s);
    inputs.k_q_scale = faults_.k_q_scale();
    inputs.spool_stuck = faults_.spool_stuck();
    plant_->set_inputs(inputs);
}

double PlantStage::supply_pa() const {
    const double p_s = plant_->inputs().supply_pa;
    return std::isnan(p_s) ? plant_->parameters().p_s : p_s;
}

PeriodStatus PlantStage::advance(double u_a, double period_s, bool& endstop_hit) {
    if (external_) return advance_external(u_a, period_s, endstop_hit);
    const bool touched = integrator_->advance(*plant_, state_, u_a, period_s);
    endstop_hit = touched && !in_contact_;
    in_contact_ = plant_->at_end_stop(state_);
    if (integrator_->failed()) {
        failed_variable_ = "integrator";
        return PeriodStatus::IntegratorFailed;
    }
    for (int i = 0; i < plant_->dimension(); ++i) {
        if (!std::isfinite(state_[i])) {
            failed_variable_ = plant_->state_names()[i].data();
            return PeriodStatus::NonFiniteState;
        }
    }
    return PeriodStatus::Ok;
}

PeriodStatus PlantStage::advance_external(double u_a, double period_s, bool& endstop_hit) {
    PlantInputs inputs = plant_->inputs();
    inputs.supply_pa = supply_pa();
    if (!external_->step(t_s_, period_s, u_a, inputs)) {
        failed_variable_ = external_->failure();
        return PeriodStatus::PlantFailed;
    }
    // The end stops as the native model places them, on the angle the plant reports.
    PlantState x = PlantState::Zero();
    x[0] = external_->measurement().theta_rad;
    const bool touching = plant_->at_end_stop(x);
    endstop_hit = touching && !in_contact_;
    in_contact_ = touching;
    if (!std::isfinite(x[0])) {
        failed_variable_ = "theta";
        return PeriodStatus::NonFiniteState;
    }
    return PeriodStatus::Ok;
}

}  // namespace hil
