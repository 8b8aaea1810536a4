#include "live_reference.h"

namespace hil {

namespace {

bool periodic(WaveKind kind) { return kind == WaveKind::Sine || kind == WaveKind::Square; }

}  // namespace

double LiveReference::local_time(double t_s) const {
    return periodic(shape_.kind) ? t_s - shift_s_ : t_s;
}

void LiveReference::set(const WaveShape& shape, double t_s) {
    const WaveSample before = at(t_s);  // what θ_d is now, any fade included
    if (periodic(shape.kind) && shape.kind == shape_.kind && shape.frequency_hz > 0.0) {
        // Same point of the cycle: f_new (t − shift_new) = f_old (t − shift_old) at t_s.
        shift_s_ = t_s - shape_.frequency_hz * (t_s - shift_s_) / shape.frequency_hz;
    } else {
        shift_s_ = 0.0;
    }
    shape_ = shape;
    if (shape_.kind == WaveKind::Table) {  // the samples do not change live
        fading_ = false;
        return;
    }
    const WaveSample after = evaluate(shape_, local_time(t_s));
    gap_ = before.value - after.value;
    gap_slope_ = before.first_derivative - after.first_derivative;
    fade_from_s_ = t_s;
    fading_ = gap_ != 0.0 || gap_slope_ != 0.0;
}

void LiveReference::reset() {
    shift_s_ = 0.0;
    fading_ = false;
}

WaveSample LiveReference::at(double t_s) const {
    WaveSample w = evaluate(shape_, local_time(t_s));
    if (!fading_) return w;
    const double dt = t_s - fade_from_s_;
    if (dt < 0.0 || dt >= kRampS) return w;
    // gap(t) = (g + g'·dt)·s(τ), s = 1 − 3τ² + 2τ³ (1 → 0 with zero slope at both ends).
    const double tau = dt / kRampS;
    const double s = 1.0 - tau * tau * (3.0 - 2.0 * tau);
    const double s1 = 6.0 * tau * (tau - 1.0) / kRampS;
    const double s2 = (12.0 * tau - 6.0) / (kRampS * kRampS);
    const double p = gap_ + gap_slope_ * dt;
    w.value += p * s;
    w.first_derivative += gap_slope_ * s + p * s1;
    w.second_derivative += 2.0 * gap_slope_ * s1 + p * s2;
    return w;
}

}  // namespace hil
