#include "plant_model.h"

#include <array>
#include <cmath>
#include <limits>

#include "kinematics.h"

namespace hil {

namespace {
constexpr Sensor kChamberSensors[] = {Sensor::theta, Sensor::p1,        Sensor::p2,
                                      Sensor::x_v,   Sensor::theta_dot, Sensor::x_v_dot};
constexpr Sensor kReducedSensors[] = {Sensor::theta, Sensor::p_L, Sensor::x_v, Sensor::theta_dot,
                                      Sensor::x_v_dot};
}  // namespace

std::span<const Sensor> plant_sensors(PlantKind plant) noexcept {
    if (plant == PlantKind::TwoChamber) return kChamberSensors;
    return kReducedSensors;
}

bool plant_has_sensor(PlantKind plant, Sensor sensor) noexcept {
    for (Sensor s : plant_sensors(plant))
        if (s == sensor) return true;
    return false;
}

double signed_root(double delta) { return delta >= 0.0 ? std::sqrt(delta) : -std::sqrt(-delta); }

PlantModel::PlantModel(const PlantParameters& parameters)
    : parameters_(parameters), derived_(derive(parameters)) {}

double PlantModel::joint_acceleration(double theta, double theta_dot, double h,
                                      double piston_force_n) const {
    double torque = h * piston_force_n - gravity_torque(parameters_, theta) -
                    friction_torque(parameters_, theta_dot);
    // Added only when present: without τ_ext or a payload the arithmetic is the plain model's,
    // to the bit.
    if (inputs_.tau_ext_nm != 0.0) torque += inputs_.tau_ext_nm;
    if (inputs_.payload_kg != 0.0) {
        const double dm = inputs_.payload_kg, L = parameters_.L;
        torque -= 0.5 * dm * parameters_.g * L * std::cos(theta);
        return torque / (derived_.J + dm * L * L / 4.0);
    }
    return torque / derived_.J;
}

bool PlantModel::enforce_end_stops(PlantState& x) const {
    if (x[0] <= parameters_.theta_min) {
        x[0] = parameters_.theta_min;
        if (x[1] < 0.0) x[1] = 0.0;
        return true;
    }
    if (x[0] >= parameters_.theta_max) {
        x[0] = parameters_.theta_max;
        if (x[1] > 0.0) x[1] = 0.0;
        return true;
    }
    return false;
}

bool PlantModel::at_end_stop(const PlantState& x) const {
    return x[0] <= parameters_.theta_min || x[0] >= parameters_.theta_max;
}

// ---- two-chamber ----------------------------------------------------------------------

std::span<const std::string_view> TwoChamberPlant::state_names() const {
    static constexpr std::array<std::string_view, 6> names{"theta", "theta_dot", "p1",
                                                           "p2",    "x_v",       "x_v_dot"};
    return names;
}

void TwoChamberPlant::derivatives(const double* x, double u_a, double* dxdt) const {
    const PlantParameters& p = parameters_;
    const double theta = x[0], theta_dot = x[1], p1 = x[2], p2 = x[3], x_v = x[4];
    const auto [x_p, h] = cylinder_geometry(p, derived_.x_0, theta);
    const double x_p_dot = h * theta_dot;
    const double V1 = p.V_h1 + derived_.A_1 * x_p;
    const double V2 = p.V_h2 - derived_.A_2 * x_p;

    const double k_q = derived_.k_q * inputs_.k_q_scale, p_s = supply_pa();
    double q1, q2;
    if (x_v > 0.0) {
        q1 = k_q * x_v * signed_root(p_s - p1);
        q2 = k_q * x_v * signed_root(p2 - p.p_t);
    } else {
        q1 = k_q * x_v * signed_root(p1 - p.p_t);
        q2 = k_q * x_v * signed_root(p_s - p2);
    }
    const double leak = p.c_li * (p1 - p2);

    dxdt[0] = theta_dot;
    dxdt[1] = joint_acceleration(theta, theta_dot, h, derived_.A_1 * p1 - derived_.A_2 * p2);
    dxdt[2] = p.beta_e / V1 * (q1 - derived_.A_1 * x_p_dot - leak);
    dxdt[3] = p.beta_e / V2 * (-q2 + derived_.A_2 * x_p_dot + leak);
    dxdt[4] = inputs_.spool_stuck ? 0.0 : x[5];
    dxdt[5] = inputs_.spool_stuck ? 0.0 : valve_acceleration(p, x_v, x[5], u_a);
}

PlantState TwoChamberPlant::initial_state() const {
    const double a = derived_.alpha, a3 = a * a * a;
    PlantState x = PlantState::Zero();
    x[2] = (derived_.p_L0 + a3 * parameters_.p_s) / (1.0 + a3);
    x[3] = a * a * (parameters_.p_s - derived_.p_L0) / (1.0 + a3);
    return x;
}

Measurement TwoChamberPlant::measure(const PlantState& x) const {
    return {x[0], x[1], x[2] - derived_.alpha * x[3], x[2], x[3], x[4], x[5]};
}

// ---- reduced (eq. 38) -----------------------------------------------------------------

std::span<const std::string_view> ReducedPlant::state_names() const {
    static constexpr std::array<std::string_view, 5> names{"theta", "theta_dot", "p_L", "x_v",
                                                           "x_v_dot"};
    return names;
}

void ReducedPlant::derivatives(const double* x, double u_a, double* dxdt) const {
    const PlantParameters& p = parameters_;
    const double theta = x[0], theta_dot = x[1], p_L = x[2], x_v = x[3];
    const double a = derived_.alpha, a3 = a * a * a;
    const double h = moment_arm(p, theta);
    // The signed root (instead of a plain √) keeps the model defined if p_L ever leaves
    // (−α p_s, p_s); inside that physical range it equals g_3 and g_3' exactly.
    const double p_s = supply_pa();
    const double g = x_v > 0.0 ? signed_root((p_s - p_L) / (1.0 + a3))
                               : signed_root((a * p_s + p_L) / (1.0 + a3));
    dxdt[0] = theta_dot;
    dxdt[1] = joint_acceleration(theta, theta_dot, h, derived_.A_1 * p_L);
    // ψ_3 carries k_q: a blockage scales it alike.
    dxdt[2] = -derived_.phi_3 * h * theta_dot + derived_.psi_3 * inputs_.k_q_scale * g * x_v;
    dxdt[3] = inputs_.spool_stuck ? 0.0 : x[4];
    dxdt[4] = inputs_.spool_stuck ? 0.0 : valve_acceleration(p, x_v, x[4], u_a);
}

PlantState ReducedPlant::initial_state() const {
    PlantState x = PlantState::Zero();
    x[2] = derived_.p_L0;
    return x;
}

Measurement ReducedPlant::measure(const PlantState& x) const {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {x[0], x[1], x[2], nan, nan, x[3], x[4]};
}

std::unique_ptr<PlantModel> make_plant(PlantKind kind, const PlantParameters& parameters) {
    if (kind == PlantKind::Reduced) return std::make_unique<ReducedPlant>(parameters);
    return std::make_unique<TwoChamberPlant>(parameters);
}

}  // namespace hil
