#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "measurement.h"
#include "plant_model.h"

namespace hil {

// What one period of an external plant cost, in the loop (docs/fmi.md): the project cannot stop
// a foreign FMU from allocating or blocking inside its step, so the loop measures it.
struct StepCost {
    std::uint64_t steps = 0;
    double min_us = 0.0, mean_us = 0.0, p99_us = 0.0, max_us = 0.0;
};

// A plant that advances itself over a period: an FMU's fmi2DoStep (fmi/fmu_plant.h). The loop
// depends on this, never on how it integrates. Instantiated and initialised before the first
// period; step() is called once per period from the loop.
class ExternalPlant {
  public:
    virtual ~ExternalPlant() = default;
    // [t, t + dt] with u and the rig's inputs held. False when the plant refused the step;
    // failure() then says why (a fixed text: no allocation in the loop).
    virtual bool step(double t_s, double dt_s, double u_a, const PlantInputs& inputs) = 0;
    // The outputs after the last step (or the initialisation); channels the plant does not
    // give are NaN.
    virtual const Measurement& measurement() const = 0;
    virtual const char* failure() const = 0;
    // Back to the initialised state at t = 0 (outside the loop's periods: may allocate).
    virtual bool reset() = 0;
    virtual StepCost step_cost() const = 0;
};

// Makes the instances of one external plant (one per run: a sweep's threads each have theirs).
class ExternalPlantFactory {
  public:
    virtual ~ExternalPlantFactory() = default;
    // Throws std::runtime_error, saying why, when the plant cannot be instantiated.
    virtual std::unique_ptr<ExternalPlant> instantiate() const = 0;
    // What the summary and the window call it ("rig.fmu (Modelica.Hydraulics ...)").
    virtual std::string label() const = 0;
};

}  // namespace hil
