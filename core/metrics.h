#pragma once

#include <array>
#include <cstdint>

#include "sample.h"

namespace hil {

struct RunMetrics {
    double rms_error_deg = 0.0;
    double max_error_deg = 0.0;
    double ss_max_error_deg = 0.0;  // max |e| over t ≥ t_ss
    double ise_deg2_s = 0.0;        // ∫ e² dt over the run (the tuner's objectives)
    double itae_deg_s2 = 0.0;       // ∫ t·|e| dt over the run
    std::uint64_t endstop_hits = 0;
    double clipped_time_s = 0.0;
    double peak_abs_u_a = 0.0;  // the largest |u| sent to the valve (after clipping), A
    std::uint64_t samples = 0;
    // The same figures from the θ the controller measured (docs/model.md §6.6: reported beside the
    // true ones when a sensor fault is on, never in their place).
    double measured_rms_error_deg = 0.0;
    double measured_ss_max_error_deg = 0.0;
    // With an observer: the rms of its estimation error per state against the true state
    // (two-chamber θ, θ̇, p1, p2, x_v, ẋ_v; reduced θ, θ̇, p_L, x_v, ẋ_v; SI, θ in degrees) and
    // the mean NEES over the run (the state's dimension for a consistent filter).
    bool estimated = false;
    std::array<double, 6> estimate_rms{};
    double nees_mean = 0.0;
};

// Accumulates docs/model.md §5.4's figures one sample at a time (no allocation).
class MetricsAccumulator {
  public:
    MetricsAccumulator(double period_s, double t_ss_s) : period_s_(period_s), t_ss_s_(t_ss_s) {}
    void add(const Sample& sample);
    RunMetrics result() const;

  private:
    void add_estimate(const Sample& sample);

    double period_s_;
    double t_ss_s_;
    double sum_squared_deg_ = 0.0;
    double measured_sum_squared_deg_ = 0.0;
    std::array<double, 6> estimate_sum_squared_{};
    double nees_sum_ = 0.0;
    std::uint64_t estimated_samples_ = 0;
    RunMetrics metrics_;
};

}  // namespace hil
