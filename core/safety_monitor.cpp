#include "safety_monitor.h"

#include <cmath>

namespace hil {

void SafetyMonitor::reset() {
    violated_ = 0;
    centred_ = stop_ = false;
    report_ = {};
}

void SafetyMonitor::rule(SafetyRule which, bool violated, double value, double limit, double t_s) {
    const std::uint32_t bit = 1u << static_cast<unsigned>(which);
    if (violated && !(violated_ & bit)) {
        if (report_.count < kMaxSafetyEvents)
            report_.events[report_.count++] = {t_s, which, value, limit, limits_.reaction};
        ++report_.total;
        if (limits_.reaction == SafetyReaction::CentreValve) centred_ = true;
        if (limits_.reaction == SafetyReaction::Stop) stop_ = true;
    }
    violated_ = violated ? violated_ | bit : violated_ & ~bit;
    any_ |= violated;
}

bool SafetyMonitor::check(const Measurement& y, double theta_ref_rad, double t_s) {
    if (!limits_.enabled) return false;
    const SafetyLimits& l = limits_;
    any_ = false;
    // A NaN limit compares false: that rule is off. A NaN reading trips the rules it feeds.
    if (!std::isnan(l.theta_margin_rad)) {
        const double low = theta_min_ + l.theta_margin_rad, high = theta_max_ - l.theta_margin_rad;
        const bool below = !(y.theta_rad >= low);
        rule(SafetyRule::ThetaMargin, below || !(y.theta_rad <= high), y.theta_rad,
             below ? low : high, t_s);
    }
    if (!std::isnan(l.max_speed_rad_s)) {
        rule(SafetyRule::MaxSpeed, !(std::abs(y.theta_dot_rad_s) <= l.max_speed_rad_s),
             y.theta_dot_rad_s, l.max_speed_rad_s, t_s);
    }
    // A nanosecond of slack: t_k = k·T may round just below the arming time it equals.
    if (!std::isnan(l.max_error_rad) && t_s >= l.arm_after_s - 1e-9) {
        const double e = y.theta_rad - theta_ref_rad;
        rule(SafetyRule::MaxError, !(std::abs(e) <= l.max_error_rad), e, l.max_error_rad, t_s);
    }
    // The pressures the controller reads: both chambers, or p_L on the reduced plant.
    const bool chambers = !std::isnan(y.p1_pa);
    const double lowest = chambers ? std::fmin(y.p1_pa, y.p2_pa) : y.p_L_pa;
    const double highest = chambers ? std::fmax(y.p1_pa, y.p2_pa) : y.p_L_pa;
    if (!std::isnan(l.pressure_min_pa))
        rule(SafetyRule::PressureMin, !(lowest >= l.pressure_min_pa), lowest, l.pressure_min_pa,
             t_s);
    if (!std::isnan(l.pressure_max_pa))
        rule(SafetyRule::PressureMax, !(highest <= l.pressure_max_pa), highest, l.pressure_max_pa,
             t_s);
    if (any_) ++report_.violated_periods;
    return any_;
}

}  // namespace hil
