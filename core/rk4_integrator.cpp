#include "rk4_integrator.h"

namespace hil {

bool Rk4Integrator::advance(const PlantModel& plant, PlantState& x, double u_a, double period_s) {
    const double dt = period_s / substeps_;
    bool touched = false;
    for (int i = 0; i < substeps_; ++i) {
        rk4_step(plant, x, u_a, dt);
        touched |= plant.enforce_end_stops(x);
    }
    return touched;
}

void rk4_step(const PlantModel& plant, PlantState& x, double u_a, double dt) {
    PlantState k1 = PlantState::Zero(), k2 = PlantState::Zero(), k3 = PlantState::Zero(),
               k4 = PlantState::Zero();
    plant.derivatives(x.data(), u_a, k1.data());
    const PlantState x2 = x + 0.5 * dt * k1;
    plant.derivatives(x2.data(), u_a, k2.data());
    const PlantState x3 = x + 0.5 * dt * k2;
    plant.derivatives(x3.data(), u_a, k3.data());
    const PlantState x4 = x + dt * k3;
    plant.derivatives(x4.data(), u_a, k4.data());
    x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace hil
