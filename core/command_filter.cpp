#include "command_filter.h"

#include <Eigen/Core>
#include <cmath>

namespace hil {

namespace {

// exp(M) by scaling and squaring with a 16-term Taylor series (4×4, config time only).
Eigen::Matrix4d expm(const Eigen::Matrix4d& M) {
    int squarings = 0;
    double norm = M.cwiseAbs().rowwise().sum().maxCoeff();
    while (norm > 0.25) {
        norm /= 2.0;
        ++squarings;
    }
    const Eigen::Matrix4d A = M / std::ldexp(1.0, squarings);
    Eigen::Matrix4d term = Eigen::Matrix4d::Identity(), sum = term;
    for (int k = 1; k <= 16; ++k) {
        term = (term * A / k).eval();
        sum += term;
    }
    for (int i = 0; i < squarings; ++i) sum = (sum * sum).eval();
    return sum;
}

}  // namespace

CommandFilter::CommandFilter(double omega_rad_s, double zeta, double period_s)
    : omega_(omega_rad_s), period_s_(period_s) {
    // [q̇; ẋ⁰; r] = [[A, B, 0], [0, 0, 1], [0, 0, 0]] [q; x⁰; r], the input a ramp of slope r
    // between two samples: the top rows of the exponential are [Φ, Γ_0, Γ_r].
    Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
    M(0, 1) = omega_rad_s;
    M(1, 0) = -omega_rad_s;
    M(1, 1) = -2.0 * zeta * omega_rad_s;
    M(1, 2) = omega_rad_s;
    M(2, 3) = 1.0;
    const Eigen::Matrix4d E = expm(M * period_s);
    for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) phi_[i][j] = E(i, j);
        gamma_[i] = E(i, 2);
        gamma_ramp_[i] = E(i, 3);
    }
}

CommandFilter::Output CommandFilter::update(double raw) noexcept {
    if (!started_) {
        q1_ = raw;
        q2_ = 0.0;
        previous_ = raw;
        started_ = true;
        return {q1_, 0.0};
    }
    const double slope = (raw - previous_) / period_s_;
    const double q1 =
        phi_[0][0] * q1_ + phi_[0][1] * q2_ + gamma_[0] * previous_ + gamma_ramp_[0] * slope;
    const double q2 =
        phi_[1][0] * q1_ + phi_[1][1] * q2_ + gamma_[1] * previous_ + gamma_ramp_[1] * slope;
    q1_ = q1;
    q2_ = q2;
    previous_ = raw;
    return {q1_, omega_ * q2_};
}

}  // namespace hil
