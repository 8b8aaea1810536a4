#pragma once

#include <span>
#include <string_view>

#include "core/parameters.h"
#include "core/plant_model.h"

// The exported joint FMU's variables: one table that the FMU's binary (joint_fmu.cpp) and the
// modelDescription writer (app/export_fmu_command.cpp) both read, so the two never disagree.
namespace hil::fmi {

enum class Causality { Input, Output };
enum class VariableType { Real, Boolean };

// An input or an output. The signal's value reference is `vr`; parameters follow at
// kParameterVrBase + their row in parameter_table().
struct JointSignal {
    unsigned vr;
    std::string_view name;
    std::string_view unit;  // "" for the Boolean
    std::string_view description;
    Causality causality;
    VariableType type = VariableType::Real;
    bool two_chamber_only = false;  // p1 and p2: the reduced model has no chambers
};

enum SignalVr : unsigned {
    kVrU = 0,
    kVrTauExt = 1,
    kVrSupply = 2,
    kVrTheta = 10,
    kVrThetaDot = 11,
    kVrP1 = 12,
    kVrP2 = 13,
    kVrPL = 14,
    kVrXv = 15,
    kVrXvDot = 16,
    kVrEndstop = 17,
};
inline constexpr unsigned kParameterVrBase = 100;

inline constexpr JointSignal kJointSignals[] = {
    {kVrU, "u_A", "A", "valve current command, held over the step", Causality::Input},
    {kVrTauExt, "tau_ext_Nm", "N.m", "external joint torque, positive raises theta",
     Causality::Input},
    {kVrSupply, "p_s_Pa", "Pa", "supply pressure reaching the valve", Causality::Input},
    {kVrTheta, "theta_rad", "rad", "joint angle", Causality::Output},
    {kVrThetaDot, "theta_dot_rad_s", "rad/s", "joint angular velocity", Causality::Output},
    {kVrP1, "p1_Pa", "Pa", "piston-chamber pressure", Causality::Output, VariableType::Real, true},
    {kVrP2, "p2_Pa", "Pa", "rod-chamber pressure", Causality::Output, VariableType::Real, true},
    {kVrPL, "p_L_Pa", "Pa", "load pressure p1 - alpha p2", Causality::Output},
    {kVrXv, "x_v_m", "m", "spool position", Causality::Output},
    {kVrXvDot, "x_v_dot_m_s", "m/s", "spool velocity", Causality::Output},
    {kVrEndstop, "endstop", "", "true while theta rests on an end stop", Causality::Output,
     VariableType::Boolean},
};

// Parameters an FMU takes between steps (the model recomputes its derived values); the
// geometry (areas, volumes, lever arms, stroke, end stops) is fixed: a change would move the
// meaning of the state the FMU holds.
inline constexpr std::string_view kTunableParameters[] = {
    "C_d", "w",   "omega_v", "zeta_v", "k_v",  "rho",  "p_s", "p_t",   "beta_e",
    "m",   "I_z", "g",       "F_N",    "mu_v", "mu_c", "k",   "i_max", "c_li"};

inline bool parameter_tunable(std::string_view key) {
    for (std::string_view k : kTunableParameters)
        if (k == key) return true;
    return false;
}

inline bool signal_in_model(const JointSignal& s, PlantKind kind) {
    return !s.two_chamber_only || kind == PlantKind::TwoChamber;
}

// The FMU's resources/ file with the exported config's values (one "key value" a line):
// "guid", "model" (two_chamber|reduced), "max_substep_s", then "param NAME VALUE" for every
// parameter, and "input NAME VALUE" for the inputs' start values.
inline constexpr std::string_view kStartFileName = "start_values.txt";

}  // namespace hil::fmi
