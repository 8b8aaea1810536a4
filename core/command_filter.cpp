#include "command_filter.h"

#include <Eigen/Core>
#include <cmath>

namespace hil {

namespace {

// exp(M) by scaling and squaring with a 16-term Taylor series (3×3, config time only).
Eigen::Matrix3d expm(const Eigen::Matrix3d& M) {
    int squarings = 0;
    double norm = M.cwiseAbs().rowwise().sum().maxCoeff();
    while (norm > 0.25) {
        norm /= 2.0;
        ++squarings;
    }
    const Eigen::Matrix3d A = M / std::ldexp(1.0, squarings);
    Eigen::Matrix3d term = Eigen::Matrix3d::Identity(), sum = term;
    for (int k = 1; k <= 16; ++k) {
        term = (term * A / k).eval();
        sum += term;
    }
    for (int i = 0; i < squarings; ++i) sum = (sum * sum).eval();
    return sum;
}

}  // namespace

CommandFilter::CommandFilter(double omega_rad_s, double zeta, double period_s)
    : omega_(omega_rad_s) {
    // [q̇; 0] = [[A, B], [0, 0]] [q; x⁰]: the top rows of its exponential are [Φ, Γ].
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    M(0, 1) = omega_rad_s;
    M(1, 0) = -omega_rad_s;
    M(1, 1) = -2.0 * zeta * omega_rad_s;
    M(1, 2) = omega_rad_s;
    const Eigen::Matrix3d E = expm(M * period_s);
    for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) phi_[i][j] = E(i, j);
        gamma_[i] = E(i, 2);
    }
}

CommandFilter::Output CommandFilter::update(double raw) noexcept {
    if (!started_) {
        q1_ = raw;
        q2_ = 0.0;
        started_ = true;
        return {q1_, 0.0};
    }
    const double q1 = phi_[0][0] * q1_ + phi_[0][1] * q2_ + gamma_[0] * raw;
    const double q2 = phi_[1][0] * q1_ + phi_[1][1] * q2_ + gamma_[1] * raw;
    q1_ = q1;
    q2_ = q2;
    return {q1_, omega_ * q2_};
}

}  // namespace hil
