#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "measurement.h"

namespace hil {

// Room for a controller's internal signals in a Sample (fixed: the ring stays plain data).
inline constexpr std::size_t kMaxInternalSignals = 16;
using InternalSignals = std::array<double, kMaxInternalSignals>;

// No internal signals: every slot NaN.
constexpr InternalSignals no_internal_signals() {
    InternalSignals s{};
    for (double& v : s) v = std::numeric_limits<double>::quiet_NaN();
    return s;
}

// One control period as it leaves the loop: plain data, copyable into a lock-free ring.
// Row k holds the plant state measured at t_k = k·T and the command u held over [t_k, t_k + T).
struct Sample {
    std::uint64_t sequence = 0;
    double t_s = 0.0;
    double theta_rad = 0.0;
    double theta_ref_rad = 0.0;
    double error_rad = 0.0;  // e = θ − θ_d
    double theta_dot_rad_s = 0.0;
    double p_L_pa = 0.0;
    double p1_pa = 0.0;  // NaN for the reduced model
    double p2_pa = 0.0;  // NaN for the reduced model
    double x_v_m = 0.0;
    double x_v_dot_m_s = 0.0;
    double u_a = 0.0;          // command after clipping to ±i_max
    double u_applied_a = 0.0;  // what reached the valve: u through the DAQ's output (quantized)
    // The controller's internal signals (ControllerInfo::internal_signals gives their meaning
    // and order; NaN beyond them), e.g. backstepping's e_1..e_5.
    InternalSignals internal{};
    std::uint32_t settings_generation = 0;  // counts live changes applied before this row
    bool command_clipped = false;
    bool endstop_hit = false;  // an end-stop contact began during this period
    // docs/model.md §6, the real rig (τ_ext 0, p_s,plant the parameter on an ideal rig).
    double tau_ext_nm = 0.0;          // external joint torque held over this period
    double p_s_plant_pa = 0.0;        // the supply the plant's valve sees
    double theta_measured_rad = 0.0;  // θ as the controller saw it (sensor faults, DAQ)
    Measurement measured;             // every sensor as the controller read it
    std::uint32_t faults_active = 0;  // bit i: faults[i] in effect
    bool safety = false;              // a safety rule is violated this period
    // With an observer: its estimate of the plant state at t_k (two-chamber order θ, θ̇, p1,
    // p2, x_v, ẋ_v; reduced θ, θ̇, p_L, x_v, ẋ_v, 0) and the normalised estimation error squared
    // against the true state. Without one: estimated false, the values unset.
    bool estimated = false;
    std::array<double, 6> estimate{};
    double estimate_nees = 0.0;
};

}  // namespace hil
