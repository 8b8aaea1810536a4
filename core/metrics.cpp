#include "metrics.h"

#include <algorithm>
#include <cmath>

#include "units.h"

namespace hil {

void MetricsAccumulator::add_estimate(const Sample& s) {
    // The true state in the observer's order; the reduced model's p1 is NaN, its p_L a state.
    const bool reduced = std::isnan(s.p1_pa);
    const std::array<double, 6> truth =
        reduced ? std::array<double, 6>{s.theta_rad, s.theta_dot_rad_s, s.p_L_pa,
                                        s.x_v_m,     s.x_v_dot_m_s,     0.0}
                : std::array<double, 6>{s.theta_rad, s.theta_dot_rad_s, s.p1_pa,
                                        s.p2_pa,     s.x_v_m,           s.x_v_dot_m_s};
    for (std::size_t i = 0; i < truth.size(); ++i) {
        const double e = (s.estimate[i] - truth[i]) * (i == 0 ? 180.0 / kPi : 1.0);
        estimate_sum_squared_[i] += e * e;
    }
    nees_sum_ += s.estimate_nees;
    ++estimated_samples_;
}

void MetricsAccumulator::add(const Sample& sample) {
    // This arithmetic rather than * kDegPerRad: the summaries keep their last digit.
    const double error_deg = std::abs(sample.error_rad) * 180.0 / kPi;
    const double measured_deg =
        std::abs(sample.theta_measured_rad - sample.theta_ref_rad) * 180.0 / kPi;
    sum_squared_deg_ += error_deg * error_deg;
    measured_sum_squared_deg_ += measured_deg * measured_deg;
    // Rectangle rule over the samples, one period each (as clipped_time_s).
    metrics_.ise_deg2_s += error_deg * error_deg * period_s_;
    metrics_.itae_deg_s2 += sample.t_s * error_deg * period_s_;
    metrics_.max_error_deg = std::max(metrics_.max_error_deg, error_deg);
    // Half a period of slack so t_ss = 2 s includes the sample at 2 s despite rounding.
    if (sample.t_s >= t_ss_s_ - 0.5 * period_s_) {
        metrics_.ss_max_error_deg = std::max(metrics_.ss_max_error_deg, error_deg);
        metrics_.measured_ss_max_error_deg =
            std::max(metrics_.measured_ss_max_error_deg, measured_deg);
    }
    if (sample.estimated) add_estimate(sample);
    if (sample.endstop_hit) ++metrics_.endstop_hits;
    if (sample.command_clipped) metrics_.clipped_time_s += period_s_;
    metrics_.peak_abs_u_a = std::max(metrics_.peak_abs_u_a, std::abs(sample.u_a));
    ++metrics_.samples;
}

RunMetrics MetricsAccumulator::result() const {
    RunMetrics out = metrics_;
    out.rms_error_deg = out.samples ? std::sqrt(sum_squared_deg_ / out.samples) : 0.0;
    out.measured_rms_error_deg =
        out.samples ? std::sqrt(measured_sum_squared_deg_ / out.samples) : 0.0;
    if (estimated_samples_ > 0) {
        const auto n = static_cast<double>(estimated_samples_);
        out.estimated = true;
        for (std::size_t i = 0; i < out.estimate_rms.size(); ++i)
            out.estimate_rms[i] = std::sqrt(estimate_sum_squared_[i] / n);
        out.nees_mean = nees_sum_ / n;
    }
    return out;
}

}  // namespace hil
