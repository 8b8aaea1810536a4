#pragma once

#include <array>
#include <memory>

#include "controller.h"
#include "live_reference.h"
#include "reference.h"

namespace hil {

// What the controller half produced in one period.
struct ControlOutput {
    ReferenceSample reference;
    double u_a = 0.0;  // clipped to ±i_max
    bool clipped = false;
    bool finite = true;  // false: the controller produced a non-finite command
    InternalSignals internal = no_internal_signals();  // the controller's, as it declares them
};

// The controller half of the loop: the reference, the controller and the valve's current
// limit. A split HIL's controller node runs only this half.
class ControlStage {
  public:
    // `table` is the sampled reference when shape.kind is Table (null otherwise).
    ControlStage(std::unique_ptr<Controller> controller, const WaveShape& reference,
                 std::unique_ptr<Waveform> table, double i_max_a);

    ControlOutput compute(const Measurement& seen, double t_s);
    void reset() {
        controller_->reset();
        reference_.reset();
    }
    Controller& controller() { return *controller_; }
    // Live changes, whole and without allocation, from t_s on: continuous (LiveReference). A
    // Table shape keeps the loaded samples (or, with none loaded, holds θ_d = 0).
    void set_reference(const WaveShape& shape, double t_s) { reference_.set(shape, t_s); }
    void set_current_limit(double i_max_a) { i_max_a_ = i_max_a; }
    const WaveShape& reference() const { return reference_.shape(); }

  private:
    std::unique_ptr<Controller> controller_;
    LiveReference reference_;
    std::unique_ptr<Waveform> table_;
    double i_max_a_;
};

}  // namespace hil
