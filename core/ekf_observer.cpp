#include "ekf_observer.h"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace hil {

namespace {

// Scaled units: rad, rad/s, MPa, mm, m/s; the state's order follows the model.
EkfObserver::Vector state_scale(PlantKind kind) {
    EkfObserver::Vector s;
    if (kind == PlantKind::Reduced)
        s << 1.0, 1.0, 1e6, 1e-3, 1.0, 1.0;
    else
        s << 1.0, 1.0, 1e6, 1e6, 1e-3, 1.0;
    return s;
}

// The spread (σ, scaled units) of the initial guess for a state no sensor gives: 0.01 rad,
// 0.1 rad/s, 1 MPa, 0.01 mm, 0.01 m/s.
EkfObserver::Vector initial_spread(PlantKind kind) {
    EkfObserver::Vector s;
    if (kind == PlantKind::Reduced)
        s << 1e-2, 1e-1, 1.0, 1e-2, 1e-2, 0.0;
    else
        s << 1e-2, 1e-1, 1.0, 1.0, 1e-2, 1e-2;
    return s;
}

// F = exp(M) by scaling and squaring with a degree-8 Taylor series: always finite where the
// model is stiff (near p_s or p_t the orifice's ∂Q/∂p grows without bound and M's diagonal
// with it; the exponential then goes to 0 where a Runge-Kutta polynomial would blow up).
EkfObserver::Matrix transition(const EkfObserver::Matrix& M) noexcept {
    using Matrix = EkfObserver::Matrix;
    double norm = M.cwiseAbs().rowwise().sum().maxCoeff();
    int squarings = 0;
    while (norm > 0.5 && squarings < 64) {
        norm *= 0.5;
        ++squarings;
    }
    const Matrix A = M * std::ldexp(1.0, -squarings);
    Matrix F = Matrix::Identity();
    for (int k = 8; k >= 1; --k) F = (Matrix::Identity() + A * F / k).eval();  // Horner
    for (int i = 0; i < squarings; ++i) F = (F * F).eval();
    return F;
}

}  // namespace

EkfObserver::EkfObserver(PlantKind kind, const PlantParameters& model, double period_s,
                         const ObserverConfig& config)
    : model_(make_plant(kind, model)),
      integrator_(make_integrator({IntegratorKind::Rk4, config.substeps, 1e-8},
                                  make_plant(kind, model)->dimension())),
      period_s_(period_s),
      n_(model_->dimension()),
      substeps_(std::max(1, config.substeps)),
      scale_(state_scale(kind)),
      spread_(initial_spread(kind)) {
    q_.setZero();
    for (int i = 0; i < n_; ++i) {
        const double q = config.process_noise[static_cast<std::size_t>(i)] / scale_[i];
        q_[i] = q * q;
    }
    state_of_.fill(-1);
    const auto names = model_->state_names();
    for (int s = 0; s < kSensorCount; ++s) {
        const auto sensor = static_cast<Sensor>(s);
        if (!config.senses(sensor)) continue;
        for (int i = 0; i < n_; ++i) {
            if (names[static_cast<std::size_t>(i)] != to_string(sensor)) continue;
            state_of_[static_cast<std::size_t>(s)] = i;
            const double r = config.measurement_noise[static_cast<std::size_t>(s)] / scale_[i];
            r_[static_cast<std::size_t>(s)] = r * r;
        }
    }
    x_.setZero();
    P_.setZero();
}

PlantState EkfObserver::estimate() const noexcept {
    PlantState x = x_.cwiseProduct(scale_);
    for (int i = n_; i < 6; ++i) x[i] = 0.0;
    return x;
}

EkfObserver::Matrix EkfObserver::covariance() const noexcept {
    return scale_.asDiagonal() * P_ * scale_.asDiagonal();
}

void EkfObserver::start(const Measurement& y) noexcept {
    const PlantState initial = model_->initial_state();
    P_.setZero();
    for (int i = 0; i < n_; ++i) {
        x_[i] = initial[i] / scale_[i];
        P_(i, i) = spread_[i] * spread_[i];
    }
    for (int s = 0; s < kSensorCount; ++s) {
        const int i = state_of_[static_cast<std::size_t>(s)];
        const double value = sensor_value(y, static_cast<Sensor>(s));
        if (i < 0 || !std::isfinite(value)) continue;
        x_[i] = value / scale_[i];
        P_(i, i) = std::max(r_[static_cast<std::size_t>(s)], 1e-30);
    }
}

EkfObserver::Matrix EkfObserver::jacobian(const PlantState& x, double u_a) const noexcept {
    // A = ∂f/∂x by central differences, in scaled units: A_z(i, j) = A(i, j) s_j / s_i.
    Matrix A = Matrix::Zero();
    double plus[6], minus[6];
    for (int j = 0; j < n_; ++j) {
        const double step = 1e-6 * std::max(std::abs(x[j]), scale_[j]);
        PlantState xp = x, xm = x;
        xp[j] += step;
        xm[j] -= step;
        std::fill(plus, plus + 6, 0.0);
        std::fill(minus, minus + 6, 0.0);
        model_->derivatives(xp.data(), u_a, plus);
        model_->derivatives(xm.data(), u_a, minus);
        for (int i = 0; i < n_; ++i)
            A(i, j) = (plus[i] - minus[i]) / (2.0 * step) * scale_[j] / scale_[i];
    }
    return A;
}

int EkfObserver::observable_rank() const {
    const Matrix M = jacobian(model_->initial_state(), 0.0) * period_s_;
    Eigen::MatrixXd O(6 * kSensorCount, n_);
    O.setZero();
    Eigen::MatrixXd power = Eigen::MatrixXd::Identity(n_, n_);
    int rows = 0;
    for (int k = 0; k < n_; ++k) {
        for (int s = 0; s < kSensorCount; ++s) {
            const int i = state_of_[static_cast<std::size_t>(s)];
            if (i >= 0) O.row(rows++) = power.row(i);
        }
        power = (power * M.topLeftCorner(n_, n_)).eval();
    }
    // Rows normalised to unit length (the rank stays; the scales of the chain do not hide it).
    Eigen::MatrixXd rows_used = O.topRows(rows);
    for (int r = 0; r < rows; ++r) {
        const double norm = rows_used.row(r).norm();
        if (norm > 0.0) rows_used.row(r) /= norm;
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(rows_used);
    svd.setThreshold(1e-9);
    return static_cast<int>(svd.rank());
}

void EkfObserver::predict(double u_a) noexcept {
    PlantState x = estimate();
    const Matrix A = jacobian(x, u_a);
    const Matrix F = transition(A * period_s_);

    integrator_->advance(*model_, x, u_a, period_s_);
    for (int i = 0; i < n_; ++i) x_[i] = x[i] / scale_[i];
    P_ = (F * P_ * F.transpose()).eval();
    P_.diagonal() += q_;
}

void EkfObserver::correct(const Measurement& y) noexcept {
    for (int s = 0; s < kSensorCount; ++s) {
        const int i = state_of_[static_cast<std::size_t>(s)];
        if (i < 0) continue;
        const double z = sensor_value(y, static_cast<Sensor>(s)) / scale_[i];
        const double innovation = z - x_[i];
        const double S = P_(i, i) + r_[static_cast<std::size_t>(s)];
        if (!std::isfinite(innovation) || !(S > 0.0)) continue;  // a dropped-out channel
        const Vector K = P_.col(i) / S;
        const Eigen::Matrix<double, 1, 6> row = P_.row(i);
        x_ += K * innovation;
        P_.noalias() -= K * row;
    }
    P_ = (0.5 * (P_ + P_.transpose())).eval();
}

Measurement EkfObserver::update(const Measurement& y, double u_prev_a) noexcept {
    if (!started_) {
        start(y);
        started_ = true;
    } else {
        predict(u_prev_a);
    }
    correct(y);
    return model_->measure(estimate());
}

double EkfObserver::nees(const PlantState& truth) const noexcept {
    Vector e = Vector::Zero();
    Matrix P = P_;
    for (int i = 0; i < 6; ++i) {
        if (i < n_) {
            e[i] = x_[i] - truth[i] / scale_[i];
        } else {  // the reduced model's unused slot: no error, unit variance
            P.row(i).setZero();
            P.col(i).setZero();
            P(i, i) = 1.0;
        }
    }
    const Eigen::LDLT<Matrix> ldlt(P);
    return e.dot(ldlt.solve(e));
}

}  // namespace hil
