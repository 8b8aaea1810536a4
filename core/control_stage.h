#pragma once

#include <array>
#include <memory>

#include "controller.h"
#include "reference.h"

namespace hil {

// What the controller half produced in one period.
struct ControlOutput {
    ReferenceSample reference;
    double u_a = 0.0;       // clipped to ±i_max
    bool clipped = false;
    bool finite = true;     // false: the controller produced a non-finite command
    std::array<double, 5> errors{};
};

// The controller half of the loop: the reference, the controller and the valve's current
// limit. A split HIL's controller node runs only this half.
class ControlStage {
public:
    ControlStage(std::unique_ptr<Controller> controller, std::unique_ptr<Waveform> reference, double i_max_a);

    ControlOutput compute(const Measurement& seen, double t_s);
    void reset() { controller_->reset(); }
    Controller& controller() { return *controller_; }
    // Replaces the controller (a whole new one, built outside the loop); returns the old one.
    std::unique_ptr<Controller> swap_controller(std::unique_ptr<Controller> next);
    std::unique_ptr<Waveform> swap_reference(std::unique_ptr<Waveform> next);

private:
    std::unique_ptr<Controller> controller_;
    std::unique_ptr<Waveform> reference_;
    double i_max_a_;
};

}  // namespace hil
