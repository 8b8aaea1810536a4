#include "lowpass_filter.h"

#include <cmath>
#include <numbers>

namespace hil {

LowPassFilter::LowPassFilter(LowPassKind kind, double cutoff_hz, double period_s) : kind_(kind) {
    // K = Ω T / 2 with the pre-warped Ω; s = (2/T)(1 − z⁻¹)/(1 + z⁻¹).
    const double K = std::tan(std::numbers::pi * cutoff_hz * period_s);
    if (kind == LowPassKind::FirstOrder) {
        b0_ = b1_ = K / (1.0 + K);
        a1_ = (K - 1.0) / (K + 1.0);
    } else if (kind == LowPassKind::SecondOrder) {
        const double n = 1.0 / (1.0 + std::numbers::sqrt2 * K + K * K);
        b0_ = K * K * n;
        b1_ = 2.0 * b0_;
        b2_ = b0_;
        a1_ = 2.0 * (K * K - 1.0) * n;
        a2_ = (1.0 - std::numbers::sqrt2 * K + K * K) * n;
    }
}

double LowPassFilter::filter(double x) noexcept {
    if (kind_ == LowPassKind::None) return x;
    if (!started_) {  // at rest at x: y = x (unit DC gain), and the states that hold it there
        s1_ = x - b0_ * x;
        s2_ = b2_ * x - a2_ * x;
        started_ = true;
    }
    const double y = b0_ * x + s1_;
    s1_ = b1_ * x - a1_ * y + s2_;
    s2_ = b2_ * x - a2_ * y;
    return y;
}

}  // namespace hil
