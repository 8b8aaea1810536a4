#include "core/controllers/backstepping.h"

#include <algorithm>
#include <cmath>

#include "core/kinematics.h"
#include "core/units.h"

namespace hil {

BacksteppingController::BacksteppingController(const GainValues& gains,
                                               const PlantParameters& model, double period_s,
                                               const DerivativeOptions& derivatives)
    : gains_(gains),
      model_(model),
      derived_(derive(model)),
      period_s_(period_s),
      command_filter_(derivatives.kind == DerivativeKind::CommandFilter),
      filtered_(derivatives.command_filter, period_s) {}

void BacksteppingController::apply(const ControllerSettings& settings) {
    gains_ = settings.gains;
    model_ = settings.model;
    derived_ = derive(settings.model);
}

void BacksteppingController::set_estimates(const PlantParameters& model,
                                           const DerivedParameters& derived,
                                           const BacksteppingOffsets& offsets) noexcept {
    model_ = model;
    derived_ = derived;
    offsets_ = offsets;
}

void BacksteppingController::reset() {
    previous_x3d_ = previous_x4d_ = previous_x5d_ = 0.0;
    first_ = true;
    errors_ = {};
    filtered_.reset();
}

double BacksteppingController::update(const Measurement& y, const ReferenceSample& r, double) {
    const PlantParameters& p = model_;
    const DerivedParameters& q = derived_;
    using G = BacksteppingGain;
    const double k_1 = gains_[G::k_1], k_2 = gains_[G::k_2], k_3 = gains_[G::k_3],
                 k_4 = gains_[G::k_4], k_5 = gains_[G::k_5];
    const double theta = y.theta_rad, theta_dot = y.theta_dot_rad_s;
    if (command_filter_) {
        const double u = filtered_.update(y, r, {k_1, k_2, k_3, k_4, k_5}, p, q, offsets_);
        errors_ = filtered_.last_signals().errors;
        return u;
    }
    const double h = moment_arm(p, theta);

    // Steps 1-2: angle and velocity.
    const double e1 = theta - r.theta_rad;
    const double x2d = -k_1 * e1 + r.theta_dot_rad_s;
    const double e2 = theta_dot - x2d;
    const double x2d_dot = -k_1 * (theta_dot - r.theta_dot_rad_s) + r.theta_ddot_rad_s2;

    // Step 3: load pressure.
    const double load_torque =
        gravity_torque(p, theta) + friction_torque(p, theta_dot) - offsets_.torque_nm;
    const double x3d = (-k_2 * e2 + x2d_dot + load_torque / q.J) / (q.A_1 * h / q.J);
    const double e3 = y.p_L_pa - x3d;
    const double x3d_dot = first_ ? 0.0 : (x3d - previous_x3d_) / period_s_;

    // Step 4: spool position; the root's argument is floored to keep x_4d finite near p_s.
    const double n = -k_3 * e3 + x3d_dot + q.phi_3 * h * theta_dot - offsets_.pressure_rate_pa_s;
    const double a3 = q.alpha * q.alpha * q.alpha;
    const double floor_pa = 0.01 * p.p_s / (1.0 + a3);
    const double root_argument =
        n > 0.0 ? (p.p_s - y.p_L_pa) / (1.0 + a3) : (q.alpha * p.p_s + y.p_L_pa) / (1.0 + a3);
    const double g = std::sqrt(std::max(root_argument, floor_pa));
    const double x4d = n / (q.psi_3 * g);
    const double e4 = y.x_v_m - x4d;
    const double x4d_dot = first_ ? 0.0 : (x4d - previous_x4d_) / period_s_;

    // Step 5: spool velocity, then the current.
    const double x5d = -k_4 * e4 + x4d_dot;
    const double e5 = y.x_v_dot_m_s - x5d;
    const double x5d_dot = first_ ? 0.0 : (x5d - previous_x5d_) / period_s_;
    const double w2 = p.omega_v * p.omega_v;
    const double u =
        (-k_5 * e5 + x5d_dot + 2.0 * p.zeta_v * p.omega_v * y.x_v_dot_m_s + w2 * y.x_v_m) /
        (p.k_v * w2);

    previous_x3d_ = x3d;
    previous_x4d_ = x4d;
    previous_x5d_ = x5d;
    first_ = false;
    errors_ = {e1, e2, e3, e4, e5};
    terms_ = {x2d_dot, (q.psi_3 * g * x4d - q.phi_3 * h * theta_dot) / p.beta_e};
    return u;
}

namespace {

constexpr GainPreset kPresets[] = {
    {"Table 5", "backstepping 200, 80, 100, 280, 80", kTable5Gains},
    {"Table 6", "backstepping 200, 200, 400, 400, 40 (the paper's good set)", kTable6Gains},
};

std::unique_ptr<Controller> make(ControllerSetup s) {
    return std::make_unique<BacksteppingController>(s.gains, s.model, s.period_s, s.derivatives);
}

}  // namespace

const ControllerInfo& backstepping_controller() {
    static const ControllerInfo info{
        ControllerKind::Backstepping, "backstepping", "Backstepping", kBacksteppingGains,
        kBacksteppingSignals,         make,           kPresets,
        /*uses_model=*/true,
        /*uses_stimulus=*/false,
        /*uses_derivatives=*/true};
    return info;
}

}  // namespace hil
