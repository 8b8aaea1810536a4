#include "control_stage.h"

#include <algorithm>
#include <cmath>

namespace hil {

ControlStage::ControlStage(std::unique_ptr<Controller> controller, const WaveShape& reference,
                           std::unique_ptr<Waveform> table, double i_max_a,
                           SensorProcessing sensing, const SafetyLimits& safety,
                           double theta_min_rad, double theta_max_rad)
    : controller_(std::move(controller)),
      reference_(reference),
      table_(std::move(table)),
      i_max_a_(i_max_a),
      safety_(safety, theta_min_rad, theta_max_rad),
      sensing_(std::move(sensing)) {}

ControlOutput ControlStage::compute(const Measurement& seen, double t_s) {
    ControlOutput out;
    const WaveSample wave = reference_.shape().kind != WaveKind::Table ? reference_.at(t_s)
                            : table_                                   ? table_->at(t_s)
                                                                       : WaveSample{};
    out.reference = {wave.value, wave.first_derivative, wave.second_derivative};
    const Measurement used = sensing_.process(seen, last_u_a_);
    const double u_raw = controller_->update(used, out.reference, t_s);
    const std::span<const double> internal = controller_->internal();
    std::copy_n(internal.begin(), std::min(internal.size(), out.internal.size()),
                out.internal.begin());
    out.finite = std::isfinite(u_raw);
    out.u_a = out.finite ? std::clamp(u_raw, -i_max_a_, i_max_a_) : 0.0;
    out.clipped = out.finite && out.u_a != u_raw;
    if (safety_.enabled()) {
        // The monitor sees the processed values the controller acts on, not the raw wires: a
        // rig sensing only θ, p1, p2, x_v has θ̇ only as the observer's estimate (the raw one is
        // NaN and would never trip max_speed_rad_s), and a rule should not trip on a single
        // noisy sample the controller itself filters out. The cost is the filters' lag
        // (1/(2π f_c) for a first order) before a rule fires. Without filters or observer the
        // two are the same value (every preset).
        out.safety = safety_.check(used, out.reference.theta_rad, t_s);
        out.stop = safety_.stop_requested();
        // Centred: the spool closes both chambers and the arm holds, whatever the controller says.
        if (safety_.valve_centred() && out.finite) {
            out.u_a = 0.0;
            out.clipped = false;
        }
    }
    last_u_a_ = out.u_a;  // what the valve gets, centred or not (the observer's next prediction)
    return out;
}

}  // namespace hil
