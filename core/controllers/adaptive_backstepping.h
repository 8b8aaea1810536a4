#pragma once

#include <array>
#include <span>

#include "core/adaptation.h"
#include "core/controllers/backstepping.h"

namespace hil {

// The five steps of backstepping (docs/model.md §4.3, either derivative option) computed with
// on-line estimates of the parameters that enter them linearly, as in Yao, Bu, Reedy and Chiu
// (IEEE/ASME Trans. Mechatronics 5(1), 2000): m (through J and τ_g), F_N·μ_v, F_N·μ_c, a
// constant torque τ_d, β_e and a lumped pressure-rate error Δ. Each estimate moves by its
// gradient law with gain Γ_i and the discontinuous projection keeps it in its bounds; all start
// from the controller's model (τ_d and Δ at 0). Internal signals: e_1..e_5, then the six
// estimates. No allocation per period.
class AdaptiveBacksteppingController final : public Controller {
  public:
    using Estimates = std::array<double, kAdaptiveEstimates>;

    AdaptiveBacksteppingController(const GainValues& gains, const PlantParameters& model,
                                   double period_s, const DerivativeOptions& derivatives,
                                   const AdaptationBounds& bounds);
    ControllerKind kind() const override { return ControllerKind::AdaptiveBackstepping; }
    double update(const Measurement& y, const ReferenceSample& reference, double t_s) override;
    void reset() override;
    // New gains and model keep the estimates learnt so far (the model's other values apply).
    void apply(const ControllerSettings& settings) override;
    std::span<const double> internal() const override { return signals_; }
    const Estimates& estimates() const { return estimates_; }
    // The estimates the controller starts from: its model's values, τ_d = Δ = 0.
    static Estimates initial_estimates(const PlantParameters& model);

  private:
    // Hands the law its model and offsets with the estimates in.
    void use_estimates(const ReferenceSample& r);

    GainValues gains_;
    PlantParameters model_;
    DerivedParameters derived_;
    double period_s_;
    AdaptationBounds bounds_;
    BacksteppingController law_;
    Estimates estimates_{};
    bool first_ = true;
    std::array<double, 5 + kAdaptiveEstimates> signals_{};
};

const ControllerInfo& adaptive_backstepping_controller();

}  // namespace hil
