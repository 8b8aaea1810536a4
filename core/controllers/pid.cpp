#include "core/controllers/pid.h"

#include <cmath>

namespace hil {

PidController::PidController(const GainValues& gains, const PlantParameters& model, double period_s)
    : gains_(gains), i_max_(model.i_max), period_s_(period_s) {}

void PidController::reset() {
    integral_ = 0.0;
    previous_error_ = 0.0;
    first_ = true;
}

double PidController::update(const Measurement& y, const ReferenceSample& reference, double) {
    const double k_P = gains_[PidGain::k_P], k_I = gains_[PidGain::k_I], k_D = gains_[PidGain::k_D];
    const double e = reference.theta_rad - y.theta_rad;
    const double e_dot = first_ ? 0.0 : (e - previous_error_) / period_s_;
    first_ = false;
    previous_error_ = e;

    // Conditional integration: while the command is already in the clip and e pushes it
    // further, the integral holds; otherwise it integrates.
    const double held = k_P * e + k_I * integral_ + k_D * e_dot;
    if (std::abs(held) >= i_max_ && e * held > 0.0) return held;
    integral_ += e * period_s_;
    return k_P * e + k_I * integral_ + k_D * e_dot;
}

namespace {

constexpr GainInfo kGains[] = {
    {"k_P", "k_P", "A/rad", kGainRange, PidGain::k_P, kTable4Gains[PidGain::k_P]},
    {"k_I", "k_I", "A/(rad·s)", kGainRange, PidGain::k_I, kTable4Gains[PidGain::k_I]},
    {"k_D", "k_D", "A·s/rad", kGainRange, PidGain::k_D, kTable4Gains[PidGain::k_D]},
};

constexpr GainPreset kPresets[] = {
    {"Table 4 (PID)", "PID, k_P 25, k_I 265, k_D 2", kTable4Gains},
};

std::unique_ptr<Controller> make(ControllerSetup s) {
    return std::make_unique<PidController>(s.gains, s.model, s.period_s);
}

}  // namespace

const ControllerInfo& pid_controller() {
    static const ControllerInfo info = [] {
        ControllerInfo row{ControllerKind::Pid, "pid", "PID", kGains, {}, make, kPresets};
        row.reads = ControllerReads::theta;
        return row;
    }();
    return info;
}

}  // namespace hil
