#include "core/controllers/adaptive_backstepping.h"

#include <algorithm>
#include <cmath>

#include "core/kinematics.h"
#include "core/units.h"

namespace hil {

namespace {

using E = AdaptiveEstimate;

// Above this |e_1| the loop is in a transient (a start, a saturation just left): its errors are
// the valve's and the pressures' lag, not the parameters', and learning from them winds the
// estimates to their bounds (seen: m̂ at 200 kg within 0.75 s of a start).
constexpr double kLearnBelowRad = 0.05 * kRadPerDeg;

// The gains' slots: k_1..k_5 as backstepping's, then Γ per estimate.
constexpr std::size_t kGammaSlot = 5;

constexpr EstimateInfo kEstimates[] = {
    {"m", "arm mass (through J = I_z + m L²/4 and τ_g = ½ m g L cos θ)", "kg", {0.01, 200.0}},
    {"fn_mu_v", "F_N·μ_v, the tanh friction term", "N·m", {0.0, 1e5}},
    {"fn_mu_c", "F_N·μ_c, the linear friction term", "N·m·s/rad", {0.0, 1e5}},
    {"tau_d", "a constant torque on the joint, positive raises θ", "N·m", {-1e4, 1e4}},
    {"beta_e", "effective bulk modulus", "Pa", {1e7, 2e9}},
    {"delta", "lumped error of the load-pressure rate (leakage, volumes)", "Pa/s", {-1e10, 1e10}},
};

}  // namespace

std::span<const EstimateInfo> adaptive_estimates() { return kEstimates; }

AdaptationBounds default_adaptation_bounds() {
    AdaptationBounds b;
    for (std::size_t i = 0; i < kAdaptiveEstimates; ++i) b.range[i] = kEstimates[i].default_bounds;
    return b;
}

AdaptiveBacksteppingController::Estimates AdaptiveBacksteppingController::initial_estimates(
    const PlantParameters& p) {
    Estimates e{};
    e[E::m] = p.m;
    e[E::fn_mu_v] = p.F_N * p.mu_v;
    e[E::fn_mu_c] = p.F_N * p.mu_c;
    e[E::tau_d] = 0.0;
    e[E::beta_e] = p.beta_e;
    e[E::delta] = 0.0;
    return e;
}

AdaptiveBacksteppingController::AdaptiveBacksteppingController(const GainValues& gains,
                                                               const PlantParameters& model,
                                                               double period_s,
                                                               const DerivativeOptions& derivatives,
                                                               const AdaptationBounds& bounds)
    : gains_(gains),
      model_(model),
      derived_(derive(model)),
      period_s_(period_s),
      bounds_(bounds),
      law_(gains, model, period_s, derivatives) {
    reset();
}

void AdaptiveBacksteppingController::reset() {
    law_.reset();
    estimates_ = initial_estimates(model_);
    // A model outside the bounds starts at the nearest bound (the projection's set).
    for (std::size_t i = 0; i < kAdaptiveEstimates; ++i)
        estimates_[i] = std::clamp(estimates_[i], bounds_.range[i].min, bounds_.range[i].max);
    signals_ = {};
    first_ = true;
}

void AdaptiveBacksteppingController::apply(const ControllerSettings& settings) {
    gains_ = settings.gains;
    model_ = settings.model;
    derived_ = derive(settings.model);
    law_.apply(settings);
}

void AdaptiveBacksteppingController::use_estimates(const ReferenceSample& r) {
    // The mechanical estimates' departures from the model enter as Yao's desired compensation
    // (DCAL, Yao 1997): evaluated on the reference, (m̂ − m) L²/4 θ̈_d + (F̂_v − F_N μ_v)
    // tanh(k θ̇_d) + (F̂_c − F_N μ_c) θ̇_d − τ̂_d, so the regressors carry neither the sensors'
    // noise nor the feedback's transients, and with the estimates at the model the law is
    // backstepping's to the bit. J and gravity stay the model's: m̂ is the inertia's alone, as
    // ½ m g L cos θ barely changes over a swing and an m̂ in it would drift with τ̂_d, collinear.
    // β̂_e replaces β_e in φ_3 and ψ_3 (proportional to it, docs/model.md §1.3).
    const PlantParameters& p = model_;
    const double departure =
        (estimates_[E::m] - p.m) * p.L * p.L / 4.0 * r.theta_ddot_rad_s2 +
        (estimates_[E::fn_mu_v] - p.F_N * p.mu_v) * std::tanh(p.k * r.theta_dot_rad_s) +
        (estimates_[E::fn_mu_c] - p.F_N * p.mu_c) * r.theta_dot_rad_s - estimates_[E::tau_d];
    const double torque_offset = -departure;  // the law subtracts its offset from the load
    PlantParameters with_beta = p;
    DerivedParameters q = derived_;
    with_beta.beta_e = estimates_[E::beta_e];
    const double beta_ratio = with_beta.beta_e / p.beta_e;
    q.phi_3 = derived_.phi_3 * beta_ratio;
    q.psi_3 = derived_.psi_3 * beta_ratio;
    law_.set_estimates(with_beta, q, {torque_offset, estimates_[E::delta]});
}

double AdaptiveBacksteppingController::update(const Measurement& y, const ReferenceSample& r,
                                              double t_s) {
    use_estimates(r);
    const double u = law_.update(y, r, t_s);
    const std::array<double, 5>& e = law_.errors();
    const BacksteppingTerms& terms = law_.terms();

    // Gradient laws from V = ½ J e_2² + ½ e_3² + ½ Σ θ̃_i²/Γ_i, with θ̃ = θ̂ − θ:
    // J ė_2 = −J k_2 e_2 + A_1 h e_3 + φ_d·θ̃ + (terms that vanish as θ → θ_d) with
    // φ_d = (L²/4 θ̈_d, tanh k θ̇_d, θ̇_d, −1), and ė_3 = −k_3 e_3 + ψ_3 g e_4 − s θ̃_β − θ̃_Δ
    // (docs/model.md §4.7).
    const PlantParameters& p = model_;
    std::array<double, kAdaptiveEstimates> rate{};
    rate[E::m] = -p.L * p.L / 4.0 * r.theta_ddot_rad_s2 * e[1];
    rate[E::fn_mu_v] = -std::tanh(p.k * r.theta_dot_rad_s) * e[1];
    rate[E::fn_mu_c] = -r.theta_dot_rad_s * e[1];
    rate[E::tau_d] = e[1];
    rate[E::beta_e] = terms.flow_term * e[2];
    rate[E::delta] = e[2];
    // While the valve is saturated the loop does not get the u the laws assume: the errors then
    // say nothing about the parameters, and learning from them winds the estimates up.
    // The first sample has no derivatives yet (docs/model.md §4.4): its errors are no evidence.
    const bool paused = std::abs(u) > p.i_max || first_ || std::abs(e[0]) > kLearnBelowRad;
    first_ = false;
    // Discontinuous projection (Yao 2000): a step that would leave [min, max] stops at the bound.
    for (std::size_t i = 0; i < kAdaptiveEstimates && !paused; ++i) {
        const double next = estimates_[i] + period_s_ * gains_[kGammaSlot + i] * rate[i];
        if (std::isfinite(next))
            estimates_[i] = std::clamp(next, bounds_.range[i].min, bounds_.range[i].max);
    }
    std::copy(e.begin(), e.end(), signals_.begin());
    std::copy(estimates_.begin(), estimates_.end(), signals_.begin() + 5);
    return u;
}

namespace {

// Γ's defaults, chosen on the study's cases (docs/adaptive-backstepping.md): β_e and Δ help little
// there (a Γ_β large enough to learn loses the heavy case), so they start off.
constexpr double kDefaultGamma[kAdaptiveEstimates] = {3000.0, 300.0, 3000.0, 3000.0, 0.0, 0.0};
constexpr Range kGammaRange{0.0, 1e12};

// Backstepping's k_1..k_5, then Γ per estimate.
constexpr auto kGains = joined(
    kBacksteppingGains,
    std::array<GainInfo, kAdaptiveEstimates>{{
        {"gamma_m", "Γ_m", "kg²/(N·m)", kGammaRange, kGammaSlot + E::m, kDefaultGamma[E::m]},
        {"gamma_fn_mu_v", "Γ_Fμv", "N·m/rad", kGammaRange, kGammaSlot + E::fn_mu_v,
         kDefaultGamma[E::fn_mu_v]},
        {"gamma_fn_mu_c", "Γ_Fμc", "N·m·s/rad³", kGammaRange, kGammaSlot + E::fn_mu_c,
         kDefaultGamma[E::fn_mu_c]},
        {"gamma_tau_d", "Γ_τd", "N·m/rad", kGammaRange, kGammaSlot + E::tau_d,
         kDefaultGamma[E::tau_d]},
        {"gamma_beta_e", "Γ_β", "-", kGammaRange, kGammaSlot + E::beta_e, kDefaultGamma[E::beta_e]},
        {"gamma_delta", "Γ_Δ", "1/s²", kGammaRange, kGammaSlot + E::delta, kDefaultGamma[E::delta]},
    }});

// Backstepping's e_1..e_5, then the estimates.
constexpr auto kSignals = joined(
    kBacksteppingSignals, std::array<SignalInfo, kAdaptiveEstimates>{{
                              {"m_hat_kg", "m est", "kg", 1.0, true, true},
                              {"fn_mu_v_hat_Nm", "F_N·μ_v est", "N·m", 1.0, true, true},
                              {"fn_mu_c_hat_Nm_s", "F_N·μ_c est", "N·m·s/rad", 1.0, true, true},
                              {"tau_d_hat_Nm", "τ_d est", "N·m", 1.0, true, true},
                              {"beta_e_hat_Pa", "β_e est", "MPa", 1e-6, true, true},
                              {"delta_hat_Pa_s", "Δ est", "MPa/s", 1e-6, true, true},
                          }});

constexpr GainPreset kPresets[] = {
    {"Adaptive",
     "adaptive backstepping: Table 6's 200, 200, 400, 400, 40 with the default Γ",
     {200.0, 200.0, 400.0, 400.0, 40.0, kDefaultGamma[0], kDefaultGamma[1], kDefaultGamma[2],
      kDefaultGamma[3], kDefaultGamma[4], kDefaultGamma[5]}},
};

std::unique_ptr<Controller> make(ControllerSetup s) {
    return std::make_unique<AdaptiveBacksteppingController>(s.gains, s.model, s.period_s,
                                                            s.derivatives, s.adaptation);
}

}  // namespace

const ControllerInfo& adaptive_backstepping_controller() {
    static const ControllerInfo info{ControllerKind::AdaptiveBackstepping,
                                     "adaptive_backstepping",
                                     "Adaptive backstepping",
                                     kGains,
                                     kSignals,
                                     make,
                                     kPresets,
                                     /*uses_model=*/true,
                                     /*uses_stimulus=*/false,
                                     /*uses_derivatives=*/true,
                                     /*uses_replay=*/false,
                                     /*uses_adaptation=*/true};
    return info;
}

}  // namespace hil
