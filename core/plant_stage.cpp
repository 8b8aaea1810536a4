#include "plant_stage.h"

#include <cmath>

namespace hil {

PlantStage::PlantStage(PlantKind kind, const PlantParameters& parameters,
                       const IntegratorSettings& integrator)
    : plant_(make_plant(kind, parameters)),
      integrator_(make_integrator(integrator, plant_->dimension())),
      state_(plant_->initial_state()) {}

void PlantStage::reset() {
    state_ = plant_->initial_state();
    in_contact_ = false;
    failed_variable_ = nullptr;
}

StepStatus PlantStage::advance(double u_a, double period_s, bool& endstop_hit) {
    const bool touched = integrator_->advance(*plant_, state_, u_a, period_s);
    endstop_hit = touched && !in_contact_;
    in_contact_ = plant_->at_end_stop(state_);
    if (integrator_->failed()) {
        failed_variable_ = "integrator";
        return StepStatus::IntegratorFailed;
    }
    for (int i = 0; i < plant_->dimension(); ++i) {
        if (!std::isfinite(state_[i])) {
            failed_variable_ = plant_->state_names()[i].data();
            return StepStatus::NonFiniteState;
        }
    }
    return StepStatus::Ok;
}

}  // namespace hil
