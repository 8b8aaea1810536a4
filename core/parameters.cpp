#include "parameters.h"

#include <array>
#include <cmath>

#include "format.h"
#include "kinematics.h"
#include "units.h"

namespace hil {

namespace {

// Cross-checks of what a physical rig can be (the paper's Table 3 is well inside each):
constexpr double kMaxRodRatio = 0.894;  // d/D: rod side keeps ≥ 20 % of the area (paper 0.5)
constexpr double kMinEndStopSpan = kRadPerDeg;  // θ_max − θ_min (paper 120°)
constexpr double kMaxSpoolOpening = 2e-3;       // k_v·i_max, m (paper 0.33 mm)

// Ranges are physical plausibility bounds for a small servo-hydraulic joint; they keep
// the model well posed (positive volumes, areas, masses) without hiding the paper's case.
constexpr std::array kParameters{
    ParameterInfo{"D", "D", "m", "piston diameter", 0.005, 0.2, &PlantParameters::D},
    ParameterInfo{"d", "d", "m", "rod diameter", 0.0, 0.19, &PlantParameters::d},
    ParameterInfo{"C_d", "C_d", "-", "orifice discharge coefficient", 0.1, 1.0,
                  &PlantParameters::C_d},
    ParameterInfo{"d_v", "d_v", "m", "spool diameter (informative)", 0.001, 0.05,
                  &PlantParameters::d_v},
    ParameterInfo{"w", "w", "m", "valve area gradient", 1e-4, 0.2, &PlantParameters::w},
    ParameterInfo{"V_h1", "V_h1", "m³", "piston-chamber volume at mid-stroke", 1e-7, 1e-2,
                  &PlantParameters::V_h1},
    ParameterInfo{"V_h2", "V_h2", "m³", "rod-chamber volume at mid-stroke", 1e-7, 1e-2,
                  &PlantParameters::V_h2},
    ParameterInfo{"omega_v", "ω_v", "rad/s", "valve natural frequency", 10.0, 1e4,
                  &PlantParameters::omega_v},
    ParameterInfo{"zeta_v", "ζ_v", "-", "valve damping ratio", 0.01, 5.0, &PlantParameters::zeta_v},
    ParameterInfo{"k_v", "k_v", "m/A", "static spool gain x_v/u", 1e-4, 1.0, &PlantParameters::k_v},
    ParameterInfo{"S", "S", "m", "cylinder stroke", 0.01, 1.0, &PlantParameters::S},
    ParameterInfo{"rho", "ρ", "kg/m³", "oil density", 500.0, 1200.0, &PlantParameters::rho},
    ParameterInfo{"p_s", "p_s", "Pa", "supply pressure", 1e5, 5e7, &PlantParameters::p_s},
    ParameterInfo{"p_t", "p_t", "Pa", "return pressure", 0.0, 1e7, &PlantParameters::p_t},
    ParameterInfo{"beta_e", "β_e", "Pa", "effective bulk modulus", 1e7, 2e9,
                  &PlantParameters::beta_e},
    ParameterInfo{"m", "m", "kg", "arm mass", 0.01, 200.0, &PlantParameters::m},
    ParameterInfo{"l_1", "l_1", "m", "base pivot to cylinder base", 0.01, 2.0,
                  &PlantParameters::l_1},
    ParameterInfo{"l_2", "l_2", "m", "joint to cylinder rod eye", 0.005, 1.0,
                  &PlantParameters::l_2},
    ParameterInfo{"L", "L", "m", "arm length", 0.01, 3.0, &PlantParameters::L},
    ParameterInfo{"I_z", "I_z", "kg·m²", "arm inertia about its centre", 0.0, 100.0,
                  &PlantParameters::I_z},
    ParameterInfo{"g", "g", "m/s²", "gravitational acceleration", 0.0, 20.0, &PlantParameters::g},
    ParameterInfo{"F_N", "F_N", "N", "friction normal force", 0.0, 1e4, &PlantParameters::F_N},
    ParameterInfo{"mu_v", "μ_v", "-", "coefficient of the tanh friction term", 0.0, 10.0,
                  &PlantParameters::mu_v},
    ParameterInfo{"mu_c", "μ_c", "-", "coefficient of the linear friction term", 0.0, 10.0,
                  &PlantParameters::mu_c},
    ParameterInfo{"k", "k", "s/rad", "steepness of the tanh friction term", 0.0, 1e6,
                  &PlantParameters::k},
    ParameterInfo{"i_max", "i_max", "A", "rated valve current (command limit)", 1e-4, 1.0,
                  &PlantParameters::i_max},
    // 1e-12 m³/(s·Pa) leaks 1.3 l/min at 21 MPa, a worn cylinder; 1e-9 would drain 420 l/min.
    ParameterInfo{"c_li", "c_li", "m³/(s·Pa)", "internal leakage coefficient", 0.0, 1e-12,
                  &PlantParameters::c_li},
    ParameterInfo{"theta_min", "θ_min", "rad", "lower joint end stop", -89.0 * kRadPerDeg, 0.0,
                  &PlantParameters::theta_min},
    ParameterInfo{"theta_max", "θ_max", "rad", "upper joint end stop", 0.0, 89.0 * kRadPerDeg,
                  &PlantParameters::theta_max},
};

constexpr std::array kDerived{
    DerivedInfo{"A_1", "A_1", "m²", "π D²/4", &DerivedParameters::A_1},
    DerivedInfo{"A_2", "A_2", "m²", "π (D² − d²)/4", &DerivedParameters::A_2},
    DerivedInfo{"alpha", "α", "-", "A_2/A_1", &DerivedParameters::alpha},
    DerivedInfo{"k_q", "k_q", "m²/(s·√Pa)", "C_d w √(2/ρ)", &DerivedParameters::k_q},
    DerivedInfo{"V_0", "V_0", "m³", "(V_h1 + α³ V_h2)/(1 + α³)", &DerivedParameters::V_0},
    DerivedInfo{"J", "J", "kg·m²", "I_z + m L²/4", &DerivedParameters::J},
    DerivedInfo{"x_0", "x_0", "m", "√(l_1² + l_2²)", &DerivedParameters::x_0},
    DerivedInfo{"phi_3", "φ_3", "Pa/m", "A_1 β_e (1 + α²)/V_0", &DerivedParameters::phi_3},
    DerivedInfo{"psi_3", "ψ_3", "Pa/(m·s)·√Pa⁻¹", "k_q β_e (1 + α²)/V_0",
                &DerivedParameters::psi_3},
    DerivedInfo{"p_L0", "p_L0", "Pa", "τ_g(0)/(A_1 h(0))", &DerivedParameters::p_L0},
};

}  // namespace

DerivedParameters derive(const PlantParameters& p) {
    DerivedParameters q;
    q.A_1 = kPi * p.D * p.D / 4.0;
    q.A_2 = kPi * (p.D * p.D - p.d * p.d) / 4.0;
    q.alpha = q.A_2 / q.A_1;
    q.k_q = p.C_d * p.w * std::sqrt(2.0 / p.rho);
    const double a3 = q.alpha * q.alpha * q.alpha;
    q.V_0 = (p.V_h1 + a3 * p.V_h2) / (1.0 + a3);
    q.J = p.I_z + p.m * p.L * p.L / 4.0;
    q.x_0 = std::sqrt(p.l_1 * p.l_1 + p.l_2 * p.l_2);
    q.phi_3 = q.A_1 * p.beta_e * (1.0 + q.alpha * q.alpha) / q.V_0;
    q.psi_3 = q.k_q * p.beta_e * (1.0 + q.alpha * q.alpha) / q.V_0;
    q.p_L0 = 0.5 * p.m * p.g * p.L / (q.A_1 * moment_arm(p, 0.0));
    return q;
}

std::span<const ParameterInfo> parameter_table() { return kParameters; }
std::span<const DerivedInfo> derived_table() { return kDerived; }

const ParameterInfo* find_parameter(std::string_view key) {
    for (const auto& info : kParameters) {
        if (info.key == key) return &info;
    }
    return nullptr;
}

std::string check_range(const ParameterInfo& info, double value) {
    if (std::isfinite(value) && value >= info.min && value <= info.max) return {};
    return format("%s = %s %s is outside the allowed range [%s, %s] %s (%s)",
                  std::string(info.key).c_str(), shortest(value).c_str(),
                  std::string(info.unit).c_str(), shortest(info.min).c_str(),
                  shortest(info.max).c_str(), std::string(info.unit).c_str(),
                  std::string(info.description).c_str());
}

std::vector<ParameterProblem> validate(const PlantParameters& p) {
    std::vector<ParameterProblem> problems;
    for (const auto& info : kParameters) {
        std::string message = check_range(info, p.*info.member);
        if (!message.empty()) problems.push_back({std::string(info.key), std::move(message)});
    }
    if (!problems.empty()) return problems;  // the constraints below assume sane values

    auto add = [&](const char* key, std::string message) {
        problems.push_back({key, std::move(message)});
    };
    if (p.d >= p.D) {
        add("d", format("d = %s m must be smaller than D = %s m (the rod must fit the piston)",
                        shortest(p.d).c_str(), shortest(p.D).c_str()));
    } else if (p.d > kMaxRodRatio * p.D) {
        add("d", format("d = %s m leaves the rod side less than 20 %% of the piston area: at most "
                        "%s m for D = %s m (a thinner annulus is no cylinder a rig uses)",
                        shortest(p.d).c_str(), shortest(kMaxRodRatio * p.D).c_str(),
                        shortest(p.D).c_str()));
    }
    if (p.p_t >= p.p_s) {
        add("p_t", format("p_t = %s Pa must be below p_s = %s Pa", shortest(p.p_t).c_str(),
                          shortest(p.p_s).c_str()));
    }
    if (p.theta_min >= p.theta_max) {
        add("theta_min", format("theta_min = %s rad must be below theta_max = %s rad",
                                shortest(p.theta_min).c_str(), shortest(p.theta_max).c_str()));
    } else if (p.theta_max - p.theta_min < kMinEndStopSpan) {
        add("theta_min",
            format("theta_min = %s rad and theta_max = %s rad leave the joint %s rad of travel; "
                   "it needs at least %s rad (1 degree) between the end stops",
                   shortest(p.theta_min).c_str(), shortest(p.theta_max).c_str(),
                   shortest(p.theta_max - p.theta_min).c_str(), shortest(kMinEndStopSpan).c_str()));
    }
    if (p.k_v * p.i_max > kMaxSpoolOpening) {
        add("k_v", format("k_v = %s m/A opens the spool by k_v i_max = %s m at i_max = %s A; a "
                          "servo valve's spool travels at most %s m",
                          shortest(p.k_v).c_str(), shortest(p.k_v * p.i_max).c_str(),
                          shortest(p.i_max).c_str(), shortest(kMaxSpoolOpening).c_str()));
    }
    if (std::abs(p.l_1 - p.l_2) < 1e-6) {
        add("l_2", format("l_2 = %s m must differ from l_1 = %s m (the cylinder length would "
                          "reach zero)",
                          shortest(p.l_2).c_str(), shortest(p.l_1).c_str()));
    }
    if (!problems.empty()) return problems;

    const DerivedParameters q = derive(p);
    const double x_low = piston_position(p, p.theta_min);
    const double x_high = piston_position(p, p.theta_max);
    if (x_low < -p.S / 2.0 || x_high > p.S / 2.0) {
        add("S", format("stroke S = %s m is too short: the end stops need x_p from %s m to %s m "
                        "(allowed: within ±S/2)",
                        shortest(p.S).c_str(), shortest(x_low).c_str(), shortest(x_high).c_str()));
    }
    if (p.V_h1 + q.A_1 * x_low <= 0.0) {
        add("V_h1", format("V_h1 = %s m³ leaves no oil in chamber 1 at theta_min (needs > %s m³)",
                           shortest(p.V_h1).c_str(), shortest(-q.A_1 * x_low).c_str()));
    }
    if (p.V_h2 - q.A_2 * x_high <= 0.0) {
        add("V_h2", format("V_h2 = %s m³ leaves no oil in chamber 2 at theta_max (needs > %s m³)",
                           shortest(p.V_h2).c_str(), shortest(q.A_2 * x_high).c_str()));
    }
    if (q.p_L0 >= p.p_s - p.p_t) {
        add("p_s", format("p_s = %s Pa cannot hold the arm against gravity: it needs a load "
                          "pressure of %s Pa at theta = 0",
                          shortest(p.p_s).c_str(), shortest(q.p_L0).c_str()));
    }
    return problems;
}

}  // namespace hil
