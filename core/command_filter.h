#pragma once

namespace hil {

// One second-order command filter of command filtered backstepping (Farrell, Polycarpou,
// Sharma, Dong, IEEE TAC 54(6), 2009, their eq. 5):
//   q̇_1 = ω_n q_2,   q̇_2 = −2ζ ω_n q_2 − ω_n (q_1 − x⁰)   ⇒   x_c = q_1,  ẋ_c = ω_n q_2,
// so x_c follows the raw command x⁰ through ω_n²/(s² + 2ζω_n s + ω_n²) and its derivative is a
// state, not a difference. Discretised exactly for the input a ramp from one sample to the next
// (first-order hold: q_k = Φ q_{k−1} + Γ_0 x⁰_{k−1} + Γ_r (x⁰_k − x⁰_{k−1})/T, from the matrix
// exponential): a staircase input (zero-order hold) would kick ẋ_c once a period and let it
// decay before the sample, so for ω_n T near 1 the sampled ẋ_c would fall short of the slope.
// The first sample starts at rest at x⁰ (ẋ_c = 0, as the backward difference's first sample).
// No allocation.
class CommandFilter {
  public:
    struct Output {
        double value = 0.0;       // x_c
        double derivative = 0.0;  // ẋ_c
    };

    CommandFilter() = default;
    CommandFilter(double omega_rad_s, double zeta, double period_s);

    Output update(double raw) noexcept;
    void reset() noexcept { started_ = false; }
    double omega() const noexcept { return omega_; }

  private:
    double omega_ = 0.0;
    double phi_[2][2] = {{1.0, 0.0}, {0.0, 1.0}};
    double gamma_[2] = {0.0, 0.0};
    double gamma_ramp_[2] = {0.0, 0.0};
    double period_s_ = 1.0;
    double q1_ = 0.0, q2_ = 0.0, previous_ = 0.0;
    bool started_ = false;
};

}  // namespace hil
