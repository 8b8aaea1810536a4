#include "control_stage.h"

#include <algorithm>
#include <cmath>

namespace hil {

ControlStage::ControlStage(std::unique_ptr<Controller> controller, const WaveShape& reference,
                           std::unique_ptr<Waveform> table, double i_max_a,
                           const SafetyLimits& safety, double theta_min_rad, double theta_max_rad)
    : controller_(std::move(controller)),
      reference_(reference),
      table_(std::move(table)),
      i_max_a_(i_max_a),
      safety_(safety, theta_min_rad, theta_max_rad) {}

ControlOutput ControlStage::compute(const Measurement& seen, double t_s) {
    ControlOutput out;
    const WaveSample wave = reference_.shape().kind != WaveKind::Table ? reference_.at(t_s)
                            : table_                                   ? table_->at(t_s)
                                                                       : WaveSample{};
    out.reference = {wave.value, wave.first_derivative, wave.second_derivative};
    const double u_raw = controller_->update(seen, out.reference, t_s);
    const std::span<const double> internal = controller_->internal();
    std::copy_n(internal.begin(), std::min(internal.size(), out.internal.size()),
                out.internal.begin());
    out.finite = std::isfinite(u_raw);
    out.u_a = out.finite ? std::clamp(u_raw, -i_max_a_, i_max_a_) : 0.0;
    out.clipped = out.finite && out.u_a != u_raw;
    if (safety_.enabled()) {
        out.safety = safety_.check(seen, out.reference.theta_rad, t_s);
        out.stop = safety_.stop_requested();
        // Centred: the spool closes both chambers and the arm holds, whatever the controller says.
        if (safety_.valve_centred() && out.finite) {
            out.u_a = 0.0;
            out.clipped = false;
        }
    }
    return out;
}

}  // namespace hil
