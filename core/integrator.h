#pragma once

#include <memory>
#include <string_view>

#include "enum_names.h"
#include "plant_model.h"

namespace hil {

enum class IntegratorKind {
    Rk4,       // classic RK4, n_sub fixed sub-steps per period (the real-time path)
    GslRk4,    // GSL's rk4 stepper at the same fixed sub-steps (a cross-check; ~2.5× the cost)
    GslRk8pd,  // GSL adaptive Runge-Kutta Prince-Dormand (8, 9), to a tolerance (offline)
    GslRkf45,  // GSL adaptive Runge-Kutta-Fehlberg (4, 5), to a tolerance (offline)
};

inline constexpr EnumName<IntegratorKind> kIntegratorKindNames[] = {
    {IntegratorKind::Rk4, "rk4", "RK4"},
    {IntegratorKind::GslRk4, "gsl_rk4", "GSL RK4"},
    {IntegratorKind::GslRk8pd, "rk8pd", "GSL RK8PD (adaptive)"},
    {IntegratorKind::GslRkf45, "rkf45", "GSL RKF45 (adaptive)"},
};
constexpr EnumNames<IntegratorKind> enum_names(IntegratorKind) { return kIntegratorKindNames; }

struct IntegratorSettings {
    IntegratorKind kind = IntegratorKind::Rk4;
    int substeps = 10;        // fixed-step kinds: sub-steps per control period
    double tolerance = 1e-8;  // adaptive kinds: relative and absolute error per step
};

// Advances the plant over one control period with u held constant.
class Integrator {
  public:
    virtual ~Integrator() = default;
    // Returns true when the state touched an end stop during the period.
    // Adaptive kinds return false with `failed` set if GSL reports an error.
    virtual bool advance(const PlantModel& plant, PlantState& x, double u_a, double period_s) = 0;
    virtual bool failed() const { return false; }
};

std::unique_ptr<Integrator> make_integrator(const IntegratorSettings& settings, int dimension);

}  // namespace hil
