#include "control_stage.h"

#include <algorithm>
#include <cmath>

namespace hil {

ControlStage::ControlStage(std::unique_ptr<Controller> controller, std::unique_ptr<Waveform> reference,
                           double i_max_a)
    : controller_(std::move(controller)), reference_(std::move(reference)), i_max_a_(i_max_a) {}

ControlOutput ControlStage::compute(const Measurement& seen, double t_s) {
    ControlOutput out;
    const WaveSample wave = reference_->at(t_s);
    out.reference = {wave.value, wave.first_derivative, wave.second_derivative};
    const double u_raw = controller_->update(seen, out.reference, t_s);
    out.errors = controller_->errors();
    out.finite = std::isfinite(u_raw);
    out.u_a = out.finite ? std::clamp(u_raw, -i_max_a_, i_max_a_) : 0.0;
    out.clipped = out.finite && out.u_a != u_raw;
    return out;
}

std::unique_ptr<Controller> ControlStage::swap_controller(std::unique_ptr<Controller> next) {
    std::swap(controller_, next);
    return next;
}

std::unique_ptr<Waveform> ControlStage::swap_reference(std::unique_ptr<Waveform> next) {
    std::swap(reference_, next);
    return next;
}

}  // namespace hil
