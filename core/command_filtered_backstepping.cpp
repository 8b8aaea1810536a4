#include "command_filtered_backstepping.h"

#include <algorithm>
#include <cmath>

#include "kinematics.h"

namespace hil {

namespace {

// One period of ξ̇ = −k ξ + w with w held: exact, ξ ← e^{−kT} ξ + (1 − e^{−kT})/k · w.
double decay(double xi, double k, double w, double T) {
    if (k <= 0.0) return xi + w * T;
    const double d = std::exp(-k * T);
    return d * xi + (1.0 - d) / k * w;
}

}  // namespace

CommandFilteredBackstepping::CommandFilteredBackstepping(const CommandFilterConfig& config,
                                                         double period_s)
    : period_s_(period_s), compensation_(config.compensation) {
    for (CommandFilter& f : filters_) f = CommandFilter(config.omega_rad_s, config.zeta, period_s);
}

void CommandFilteredBackstepping::reset() noexcept {
    for (CommandFilter& f : filters_) f.reset();
    xi_ = {};
    signals_ = {};
}

double CommandFilteredBackstepping::update(const Measurement& y, const ReferenceSample& r,
                                           const std::array<double, 5>& k, const PlantParameters& p,
                                           const DerivedParameters& q,
                                           const BacksteppingOffsets& offsets) noexcept {
    const double T = period_s_;
    const double theta = y.theta_rad, theta_dot = y.theta_dot_rad_s;
    const double h = moment_arm(p, theta);
    Signals& s = signals_;
    s.xi = xi_;

    // Steps 1-2: x_2c = α_1 exactly (its derivative is known), so ξ_1 ≡ 0.
    const double e1 = theta - r.theta_rad;
    const double alpha1 = -k[0] * e1 + r.theta_dot_rad_s;
    const double alpha1_dot = -k[0] * (theta_dot - r.theta_dot_rad_s) + r.theta_ddot_rad_s2;
    const double e2 = theta_dot - alpha1;

    // Step 3: load pressure, g_2 = A_1 h / J.
    const double g2 = q.A_1 * h / q.J;
    const double load_torque =
        gravity_torque(p, theta) + friction_torque(p, theta_dot) - offsets.torque_nm;
    const double alpha2 = (-k[1] * e2 + alpha1_dot + load_torque / q.J) / g2;
    s.raw[0] = alpha2 - xi_[2];
    const CommandFilter::Output x3 = filters_[0].update(s.raw[0]);
    const double e3 = y.p_L_pa - x3.value;

    // Step 4: spool position, g_3 = ψ_3 g with the root's argument floored as in section 4.
    const double n =
        -k[2] * e3 + x3.derivative + q.phi_3 * h * theta_dot - offsets.pressure_rate_pa_s;
    const double a3 = q.alpha * q.alpha * q.alpha;
    const double floor_pa = 0.01 * p.p_s / (1.0 + a3);
    const double root_argument =
        n > 0.0 ? (p.p_s - y.p_L_pa) / (1.0 + a3) : (q.alpha * p.p_s + y.p_L_pa) / (1.0 + a3);
    const double g3 = q.psi_3 * std::sqrt(std::max(root_argument, floor_pa));
    const double alpha3 = n / g3;
    s.raw[1] = alpha3 - xi_[3];
    const CommandFilter::Output x4 = filters_[1].update(s.raw[1]);
    const double e4 = y.x_v_m - x4.value;

    // Step 5: spool velocity (g_4 = 1), then the current (g_5 = k_v ω_v²).
    const double alpha4 = -k[3] * e4 + x4.derivative;
    s.raw[2] = alpha4 - xi_[4];
    const CommandFilter::Output x5 = filters_[2].update(s.raw[2]);
    const double e5 = y.x_v_dot_m_s - x5.value;
    const double w2 = p.omega_v * p.omega_v;
    const double g5 = p.k_v * w2;
    const double u0 =
        (-k[4] * e5 + x5.derivative + 2.0 * p.zeta_v * p.omega_v * y.x_v_dot_m_s + w2 * y.x_v_m) /
        g5;
    const double u = std::clamp(u0, -p.i_max, p.i_max);

    s.filtered = {x3.value, x4.value, x5.value};
    s.derivative = {x3.derivative, x4.derivative, x5.derivative};
    s.errors = {e1, e2, e3, e4, e5};
    s.terms = {alpha1_dot, (g3 * x4.value - q.phi_3 * h * theta_dot) / p.beta_e};
    for (std::size_t i = 0; i < 5; ++i) s.compensated[i] = s.errors[i] - xi_[i];

    // The compensating signals, ξ̇_i = −k_i ξ_i + g_i (x_{i+1,c} − x⁰_{i+1,c}), to the next sample
    // (without compensation ξ stays 0: dynamic surface control, v = ẽ).
    if (!compensation_) return u0;
    xi_[1] = decay(xi_[1], k[1], g2 * (x3.value - s.raw[0]), T);
    xi_[2] = decay(xi_[2], k[2], g3 * (x4.value - s.raw[1]), T);
    xi_[3] = decay(xi_[3], k[3], x5.value - s.raw[2], T);
    xi_[4] = decay(xi_[4], k[4], g5 * (u - u0), T);
    return u0;
}

}  // namespace hil
