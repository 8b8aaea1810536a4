#pragma once

#include "integrator.h"

namespace hil {

// The real-time path's integrator: classic RK4 at n fixed sub-steps, the end stops applied
// after each. No GSL, so the exported FMU (fmi/) builds from it too.
class Rk4Integrator final : public Integrator {
  public:
    explicit Rk4Integrator(int substeps) : substeps_(substeps) {}
    bool advance(const PlantModel& plant, PlantState& x, double u_a, double period_s) override;

  private:
    int substeps_;
};

// One classic RK4 step of size dt (no allocation), exposed for tests.
void rk4_step(const PlantModel& plant, PlantState& x, double u_a, double dt);

}  // namespace hil
