#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "integrator.h"
#include "parameters.h"
#include "plant_model.h"

namespace hil::ident {

// The measured channels a fit compares (docs/identify.md), in SI.
enum class Channel { Theta, ThetaDot, P1, P2, PL, Xv };
inline constexpr std::size_t kChannelCount = 6;

struct ChannelInfo {
    Channel channel;
    const char* column;        // the run CSV's column (theta_deg, ...)
    const char* key;           // offset.<key> in a parameter list
    const char* display_unit;  // the column's unit
    double display_scale;      // column value = SI value × display_scale
};
const ChannelInfo& channel_info(Channel channel);
std::array<Channel, kChannelCount> all_channels();

// A recording in SI: u per row, and each measured channel per row (empty: not measured).
struct Data {
    double dt_s = 1e-3;
    std::vector<double> u_a;
    std::array<std::vector<double>, kChannelCount> y;
    bool has(Channel c) const { return !y[static_cast<std::size_t>(c)].empty(); }
    const std::vector<double>& of(Channel c) const { return y[static_cast<std::size_t>(c)]; }
    std::size_t rows() const { return u_a.size(); }
};

// What a fit may estimate: a plant parameter (in log space) or a channel's constant offset.
struct Unknown {
    const ParameterInfo* parameter = nullptr;  // null: an offset
    Channel channel = Channel::Theta;          // an offset's channel
    double start = 0.0;                        // SI
    std::string name() const;                  // beta_e, offset.theta
};

// The plant parameters a fit can estimate (not the informative d_v, the command limit i_max,
// the end stops, g or p_t); empty when allowed, else why not.
std::string estimable(const ParameterInfo& info);

struct Options {
    PlantKind plant_kind = PlantKind::TwoChamber;
    PlantParameters base;
    IntegratorSettings integrator;
    double segment_s = 0.25;
    // Each channel's noise σ in SI; NaN: estimated from the recording (noise_sigma).
    std::array<double, kChannelCount> sigma;
    int max_iterations = 100;
    // Runs work(k) for k in [0, count) (the app's thread pool; default: in order, here).
    std::function<void(std::size_t count, const std::function<void(std::size_t)>& work)> parallel;
    // After each iteration: its number, the cost χ²/2 and the evaluations so far.
    std::function<void(int iteration, double cost, int evaluations)> progress;
    const std::atomic<bool>* stop = nullptr;
    Options() { sigma.fill(std::numeric_limits<double>::quiet_NaN()); }
};

struct Estimate {
    std::string name;
    double start = 0.0, value = 0.0, std_error = 0.0, low95 = 0.0, high95 = 0.0;  // SI
};

struct ChannelFit {
    Channel channel;
    double sigma = 0.0;              // the weight used, SI
    double nrmse_percent = 0.0;      // 100·(1 − ‖y − ŷ‖/‖y − ȳ‖)
    double whiteness_outside = 0.0;  // fraction of lags 1..25 of the residual's
                                     // autocorrelation outside ±1.96/√N
    std::size_t clipped = 0;         // samples at the sensor's rail, left out
    std::size_t samples = 0;         // samples used
    double residual_rms = 0.0;       // measured − simulated over the samples used, SI
};

struct Result {
    // "converged", "max_iterations", "cancelled", "out_of_range", "failed"
    std::string stopped;
    std::string message;  // why, in words, when not converged
    std::vector<Estimate> estimates;
    std::vector<std::vector<double>> correlation;
    int iterations = 0;
    int evaluations = 0;  // residual vectors computed (trial steps included)
    int jacobians = 0;    // Jacobians formed (each: one simulation per parameter and state)
    int simulations = 0;  // segment simulations in all
    double chi2 = 0.0;    // Σ r², r weighted by σ
    std::size_t residuals = 0, segments = 0;
    std::vector<ChannelFit> channels;
    std::array<std::vector<double>, kChannelCount> simulated;  // multiple shooting, per row
    std::vector<double> free_states;  // each segment's fitted initial θ, θ̇, pressures (SI)
    bool converged() const { return stopped == "converged"; }
};

// The samples a fit uses (1) and those it leaves out (0): a sensor driven past its range reads
// its rail, the same value row after row; the samples within 1 % of the range of a rail are
// left out, since at the rail a reading says only "at least this much", and just inside it the
// noise that would have crossed it is missing, which biases what is left.
std::vector<char> off_the_rails(const std::vector<double>& y);

// σ of a channel's noise from its high-frequency content: the median absolute second
// difference (robust to the signal's own curvature and to steps), over √6.
double noise_sigma(const std::vector<double>& y);

// Fits `unknowns` to `data` in two passes (the second weighs each channel whose σ was not
// given by the first pass's residual RMS) by multiple shooting (docs/identify.md): segments of
// segment_s, each started from its own free initial θ, θ̇ and pressures (the valve's states
// simulated from u), residuals weighted by σ, solved jointly with the parameters by GSL's
// trust-region Levenberg–Marquardt and finished by Gauss-Newton steps with the states
// eliminated, parameters in log space, Jacobian by finite differences. A long recording is
// fitted on its first 6 s first.
// Throws std::invalid_argument for data or unknowns it cannot fit (too short, no channel).
Result fit(const Data& data, const std::vector<Unknown>& unknowns, const Options& options);

// With the parameters fixed: the multiple-shooting fit per channel (free initial conditions
// per segment) and the free run from the first row (one initial condition, the whole record).
struct Validation {
    std::vector<ChannelFit> shooting, free_run;
    std::array<std::vector<double>, kChannelCount> shooting_simulated, free_simulated;
};
Validation validate(const Data& data, const PlantParameters& parameters,
                    const std::array<double, kChannelCount>& offsets, const Options& options);

// The estimates applied to a base parameter set.
PlantParameters apply(const PlantParameters& base, const std::vector<Estimate>& estimates);
std::array<double, kChannelCount> offsets_of(const std::vector<Estimate>& estimates);

}  // namespace hil::ident
