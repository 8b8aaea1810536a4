#pragma once

namespace hil {

// The additive terms the adaptive design estimates (core/controllers/adaptive_backstepping.h).
// Plain backstepping leaves them 0, and adding 0 changes none of its numbers.
struct BacksteppingOffsets {
    double torque_nm = 0.0;           // τ̂_d: a constant torque on the joint, positive raises θ
    double pressure_rate_pa_s = 0.0;  // Δ̂: what ṗ_L has beyond the model's −φ_3 h θ̇ + ψ_3 g x_v
};

// What one update's adaptation regresses on (docs/model.md §4.7).
struct BacksteppingTerms {
    // ẋ_2d, rad/s²: what J multiplies in x_3d besides the feedback −k_2 e_2 (whose J error
    // only scales k_2: it stays out of the regressor)
    double desired_acceleration = 0.0;
    // (ψ_3 g x_4 − φ_3 h θ̇)/β_e at the commanded spool x_4 (x_4d, or x_4c filtered), 1/s:
    // what β_e multiplies in the model's ṗ_L.
    double flow_term = 0.0;
};

}  // namespace hil
