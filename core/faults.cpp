#include "faults.h"

#include <gsl/gsl_randist.h>

#include <algorithm>

namespace hil {

namespace {

// The measurement channel a sensor target reads.
double Measurement::*channel(FaultTarget target) {
    switch (target) {
        case FaultTarget::Theta:
            return &Measurement::theta_rad;
        case FaultTarget::ThetaDot:
            return &Measurement::theta_dot_rad_s;
        case FaultTarget::P1:
            return &Measurement::p1_pa;
        case FaultTarget::P2:
            return &Measurement::p2_pa;
        case FaultTarget::PL:
            return &Measurement::p_L_pa;
        case FaultTarget::Xv:
            return &Measurement::x_v_m;
        case FaultTarget::XvDot:
            return &Measurement::x_v_dot_m_s;
        case FaultTarget::Valve:
        case FaultTarget::Supply:
            break;
    }
    return nullptr;
}

}  // namespace

bool is_sensor(FaultTarget target) {
    return target != FaultTarget::Valve && target != FaultTarget::Supply;
}

bool fits(FaultTarget target, FaultKind kind) {
    switch (kind) {
        case FaultKind::StuckSpool:
        case FaultKind::Blockage:
            return target == FaultTarget::Valve;
        case FaultKind::Loss:
            return target == FaultTarget::Supply;
        default:
            return is_sensor(target);
    }
}

FaultInjector::FaultInjector(const FaultList& faults, std::uint64_t seed, double period_s,
                             double alpha, bool two_chamber)
    : list_(faults),
      rng_(gsl_rng_alloc(gsl_rng_mt19937)),
      seed_(seed),
      half_period_s_(0.5 * period_s),
      alpha_(alpha),
      two_chamber_(two_chamber) {
    gsl_rng_set(rng_, static_cast<unsigned long>(seed_));
}

FaultInjector::~FaultInjector() { gsl_rng_free(rng_); }

void FaultInjector::reset() {
    times_ = {};
    held_ = {};
    active_ = 0;
    k_q_scale_ = 1.0;
    spool_stuck_ = spool_stuck_began_ = false;
    gsl_rng_set(rng_, static_cast<unsigned long>(seed_));
}

void FaultInjector::begin_period(double t_s, const Measurement& truth) {
    const bool was_stuck = spool_stuck_;
    k_q_scale_ = 1.0;
    spool_stuck_ = false;
    for (std::size_t i = 0; i < list_.count; ++i) {
        const FaultSpec& f = list_.items[i];
        const std::uint32_t bit = 1u << i;
        const bool on = t_s >= f.at_s - half_period_s_ && t_s < f.until_s - half_period_s_;
        if (on && !(active_ & bit)) {
            if (times_[i].effective_s < 0) times_[i].effective_s = t_s;
            if (f.kind == FaultKind::Stuck) held_[i] = truth.*channel(f.target);
        } else if (!on && (active_ & bit)) {
            times_[i].cleared_s = t_s;
        }
        active_ = on ? active_ | bit : active_ & ~bit;
        if (!on) continue;
        if (f.kind == FaultKind::Blockage) k_q_scale_ *= f.value;
        if (f.kind == FaultKind::StuckSpool) spool_stuck_ = true;
    }
    spool_stuck_began_ = spool_stuck_ && !was_stuck;
}

double FaultInjector::apply(std::size_t i, double y, double t_s) {
    const FaultSpec& f = list_.items[i];
    switch (f.kind) {
        case FaultKind::Offset:
            return y + f.value;
        case FaultKind::Gain:
            return (1.0 + f.value) * y;
        case FaultKind::Drift:
            return y + f.value * (t_s - f.at_s);
        case FaultKind::Noise:
            return y + gsl_ran_gaussian(rng_, f.value);
        case FaultKind::Stuck:
            return held_[i];
        case FaultKind::Dropout:
            return 0.0;
        default:
            return y;
    }
}

Measurement FaultInjector::sense(const Measurement& truth, double t_s) {
    Measurement m = truth;
    bool chambers = false;
    for (std::size_t i = 0; i < list_.count; ++i) {
        const FaultSpec& f = list_.items[i];
        if (!(active_ & (1u << i)) || !is_sensor(f.target)) continue;
        double Measurement::*member = channel(f.target);
        m.*member = apply(i, m.*member, t_s);
        chambers |= f.target == FaultTarget::P1 || f.target == FaultTarget::P2;
    }
    // As the controller would: the load pressure from the chamber sensors it reads.
    if (chambers && two_chamber_) m.p_L_pa = m.p1_pa - alpha_ * m.p2_pa;
    return m;
}

double FaultInjector::supply_pa(double nominal_pa, double p_t_pa, double t_s) const {
    double p = nominal_pa;
    for (std::size_t i = 0; i < list_.count; ++i) {
        const FaultSpec& f = list_.items[i];
        if (!(active_ & (1u << i)) || f.kind != FaultKind::Loss) continue;
        const double fraction = f.value > 0 ? std::clamp((t_s - f.at_s) / f.value, 0.0, 1.0) : 1.0;
        p += (p_t_pa - p) * fraction;
    }
    return p;
}

FaultReport FaultInjector::report() const { return {list_, times_}; }

}  // namespace hil
