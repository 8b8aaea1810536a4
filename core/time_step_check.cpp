#include "time_step_check.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>

#include "format.h"
#include "kinematics.h"

namespace hil {

namespace {

using Complex = std::complex<double>;

// The root of s² + b s + c = 0 with the larger magnitude.
Complex fastest_root(double b, double c) {
    const Complex disc = std::sqrt(Complex(b * b - 4.0 * c, 0.0));
    const Complex r1 = (-b + disc) / 2.0, r2 = (-b - disc) / 2.0;
    return std::abs(r1) > std::abs(r2) ? r1 : r2;
}

// RK4's amplification over one step, R(z) = 1 + z + z²/2 + z³/6 + z⁴/24.
double rk4_gain(Complex z) {
    return std::abs(1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6 + z / 24.0))));
}

// The largest r with |R(r·e^{iφ})| ≤ 1 along the ray of λ: the first crossing, then bisection.
double stable_radius(Complex lambda) {
    if (std::abs(lambda) == 0.0) return INFINITY;
    const Complex unit = lambda / std::abs(lambda);
    constexpr double kTolerance = 1e-12;
    double lo = 0.0, hi = 0.0;
    for (double r = 0.01; r <= 4.0; r += 0.01) {  // RK4's region lies within |z| < 3
        if (rk4_gain(r * unit) > 1.0 + kTolerance) {
            hi = r;
            break;
        }
        lo = r;
    }
    if (hi == 0.0) return lo;
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (rk4_gain(mid * unit) > 1.0 + kTolerance ? hi : lo) = mid;
    }
    return lo;
}

// x rounded down to three significant digits, so that the step a message offers still works.
double floor_3_digits(double x) {
    const double unit = std::pow(10.0, std::floor(std::log10(x)) - 2.0);
    return std::floor(x / unit) * unit;
}

}  // namespace

std::vector<StiffMode> stiff_modes(const PlantParameters& p, PlantKind kind) {
    const DerivedParameters q = derive(p);
    std::vector<StiffMode> modes;
    modes.push_back({format("the valve spool (omega_v = %s rad/s, zeta_v = %s)",
                            shortest(p.omega_v).c_str(), shortest(p.zeta_v).c_str()),
                     fastest_root(2.0 * p.zeta_v * p.omega_v, p.omega_v * p.omega_v)});

    const double damping = p.F_N * (p.mu_v * p.k + p.mu_c) / q.J;  // 1/s, at θ̇ = 0
    Complex stiffest{0.0, 0.0};
    double v1_min = INFINITY, v2_min = INFINITY;
    constexpr int kAngles = 64;
    for (int i = 0; i <= kAngles; ++i) {
        const double theta = p.theta_min + (p.theta_max - p.theta_min) * i / kAngles;
        const double x_p = piston_position(p, theta);
        const double h = moment_arm(p, theta);
        const double v1 = p.V_h1 + q.A_1 * x_p, v2 = p.V_h2 - q.A_2 * x_p;
        v1_min = std::min(v1_min, v1);
        v2_min = std::min(v2_min, v2);
        const double spring = kind == PlantKind::Reduced
                                  ? h * h * q.A_1 * q.phi_3  // N·m/rad
                                  : h * h * p.beta_e * (q.A_1 * q.A_1 / v1 + q.A_2 * q.A_2 / v2);
        const Complex root = fastest_root(damping, spring / q.J);
        if (std::abs(root) > std::abs(stiffest)) stiffest = root;
    }
    modes.push_back({format("the arm on the oil's spring, damped by the friction's slope at rest "
                            "(|lambda| = %.4g 1/s; J = %.4g kg m^2)",
                            std::abs(stiffest), q.J),
                     stiffest});
    if (kind == PlantKind::TwoChamber && p.c_li > 0.0) {
        const double rate = p.beta_e * p.c_li * (1.0 / v1_min + 1.0 / v2_min);
        modes.push_back({format("the internal leakage's pressure decay (beta_e c_li (1/V_1 + "
                                "1/V_2) = %.4g 1/s)",
                                rate),
                         Complex(-rate, 0.0)});
    }
    return modes;
}

double largest_stable_step(const PlantParameters& p, PlantKind kind, IntegratorKind integrator,
                           StiffMode* limiting) {
    // GSL's rk4 stepper estimates its error by step doubling and returns the two half steps.
    const double factor = integrator == IntegratorKind::GslRk4 ? 2.0 : 1.0;
    double best = INFINITY;
    for (const StiffMode& mode : stiff_modes(p, kind)) {
        const double h = factor * stable_radius(mode.lambda) / std::abs(mode.lambda);
        if (h < best) {
            best = h;
            if (limiting) *limiting = mode;
        }
    }
    return best;
}

std::string check_time_step(const PlantParameters& p, PlantKind kind,
                            const IntegratorSettings& integrator, double period_s,
                            int max_substeps) {
    if (integrator.kind != IntegratorKind::Rk4 && integrator.kind != IntegratorKind::GslRk4)
        return {};
    // A sweep checks millions of configs that mostly share their plant: the last answer is
    // kept per thread, keyed on the exact bytes of what it depends on.
    struct Last {
        PlantParameters p;
        PlantKind kind;
        IntegratorKind integrator;
        double h_max;
        StiffMode mode;
        bool valid = false;
    };
    static_assert(std::is_trivially_copyable_v<PlantParameters>);
    thread_local Last last;
    if (!last.valid || last.kind != kind || last.integrator != integrator.kind ||
        std::memcmp(&last.p, &p, sizeof p) != 0) {
        last.h_max = largest_stable_step(p, kind, integrator.kind, &last.mode);
        last.p = p;
        last.kind = kind;
        last.integrator = integrator.kind;
        last.valid = true;
    }
    const double h_max = last.h_max;
    const StiffMode& mode = last.mode;
    const double h = period_s / integrator.substeps;
    if (h <= h_max) return {};
    const double needed = std::ceil(period_s / h_max);
    std::string advice =
        needed <= max_substeps
            ? format("use simulation.substeps >= %.0f or a shorter simulation.control_period_s",
                     needed)
            : format(
                  "that needs simulation.substeps >= %.0f, above its maximum %d: shorten "
                  "simulation.control_period_s or change the parameters",
                  needed, max_substeps);
    return format(
        "simulation.control_period_s = %s s with simulation.substeps = %d gives "
        "integration steps of %s s, but %s cannot be integrated with steps above %.3g s "
        "(the largest sub-step that works): %s",
        shortest(period_s).c_str(), integrator.substeps, shortest(h).c_str(), mode.what.c_str(),
        floor_3_digits(h_max), advice.c_str());
}

}  // namespace hil
