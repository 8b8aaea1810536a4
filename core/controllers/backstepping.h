#pragma once

#include "core/command_filtered_backstepping.h"
#include "core/controllers/controller_info.h"
#include "core/units.h"

namespace hil {

// The backstepping gains' slots in GainValues (the rows of its gain table).
struct BacksteppingGain {
    enum : std::size_t { k_1, k_2, k_3, k_4, k_5 };
};
inline constexpr GainValues kTable5Gains{200.0, 80.0, 100.0, 280.0, 80.0};
inline constexpr GainValues kTable6Gains{200.0, 200.0, 400.0, 400.0, 40.0};  // the good set

// Its gain rows and internal signals (e_1..e_5), which adaptive backstepping starts from.
inline constexpr std::array<GainInfo, 5> kBacksteppingGains{{
    {"k_1", "k_1", "1/s", kGainRange, BacksteppingGain::k_1, kTable6Gains[BacksteppingGain::k_1]},
    {"k_2", "k_2", "1/s", kGainRange, BacksteppingGain::k_2, kTable6Gains[BacksteppingGain::k_2]},
    {"k_3", "k_3", "1/s", kGainRange, BacksteppingGain::k_3, kTable6Gains[BacksteppingGain::k_3]},
    {"k_4", "k_4", "1/s", kGainRange, BacksteppingGain::k_4, kTable6Gains[BacksteppingGain::k_4]},
    {"k_5", "k_5", "1/s", kGainRange, BacksteppingGain::k_5, kTable6Gains[BacksteppingGain::k_5]},
}};
inline constexpr std::array<SignalInfo, 5> kBacksteppingSignals{{
    {"e1_rad", "e_1", "deg", kDegPerRad, false},  // θ − θ_d: the error plot already shows it
    {"e2_rad_s", "e_2", "deg/s", kDegPerRad, true},
    {"e3_Pa", "e_3", "MPa", 1e-6, true},
    {"e4_m", "e_4", "mm", 1e3, true},
    {"e5_m_s", "e_5", "mm/s", 1e3, true},
}};

// docs/model.md §4.3: the five-step backstepping design of the paper's section 2.3, using its own
// model parameters; ẋ_3d, ẋ_4d, ẋ_5d by backward differences over T (0 at the first sample), or,
// with controller.derivatives = command_filter, through command filters with Farrell's compensating
// signals (CommandFilteredBackstepping; docs/model.md §4.5).
// Internal signals: the errors e_1..e_5 of the last update (command filter: e_1, ẽ_2..ẽ_5).
class BacksteppingController final : public Controller {
  public:
    BacksteppingController(const GainValues& gains, const PlantParameters& model, double period_s,
                           const DerivativeOptions& derivatives = {});
    ControllerKind kind() const override { return ControllerKind::Backstepping; }
    double update(const Measurement& y, const ReferenceSample& reference, double t_s) override;
    void reset() override;
    void apply(const ControllerSettings& settings) override;
    // The adaptive design's estimates (adaptive_backstepping.h): a model with the estimated
    // m, friction and β_e, and its derived values, plus the additive terms; kept until the next
    // call or apply(). Allocates nothing.
    void set_estimates(const PlantParameters& model, const DerivedParameters& derived,
                       const BacksteppingOffsets& offsets) noexcept;
    // What the last update's adaptation regresses on.
    const BacksteppingTerms& terms() const {
        return command_filter_ ? filtered_.last_signals().terms : terms_;
    }
    std::span<const double> internal() const override { return errors_; }
    const std::array<double, 5>& errors() const { return errors_; }
    // The command-filtered design's signals (filters, ξ, v) when it runs, else null.
    const CommandFilteredBackstepping::Signals* command_filtered() const {
        return command_filter_ ? &filtered_.last_signals() : nullptr;
    }

  private:
    GainValues gains_;
    PlantParameters model_;
    DerivedParameters derived_;
    double period_s_;
    double previous_x3d_ = 0.0, previous_x4d_ = 0.0, previous_x5d_ = 0.0;
    bool first_ = true;
    std::array<double, 5> errors_{};
    BacksteppingOffsets offsets_;
    BacksteppingTerms terms_;
    bool command_filter_;
    CommandFilteredBackstepping filtered_;
};

const ControllerInfo& backstepping_controller();

}  // namespace hil
