#pragma once

#include <array>

#include "backstepping_terms.h"
#include "command_filter.h"
#include "derivative_options.h"
#include "measurement.h"
#include "parameters.h"

namespace hil {

// The five steps of docs/model.md §4.3 with x_3d, x_4d, x_5d through command filters instead of
// backward differences, and Farrell et al.'s (IEEE TAC 54(6), 2009) compensating signals ξ_i,
// so the compensated errors v_i = ẽ_i − ξ_i obey v̇_i = −k_i v_i + g_i v_{i+1}, v̇_5 = −k_5 v_5
// whatever the filters' lag (docs/model.md §4.5 writes out every equation).
// No allocation.
class CommandFilteredBackstepping {
  public:
    // What one update computed, for the CSV's internal signals and for tests.
    struct Signals {
        std::array<double, 3> raw{};          // x⁰_3c, x⁰_4c, x⁰_5c (the unfiltered commands)
        std::array<double, 3> filtered{};     // x_3c, x_4c, x_5c
        std::array<double, 3> derivative{};   // ẋ_3c, ẋ_4c, ẋ_5c (filter states)
        std::array<double, 5> errors{};       // e_1, ẽ_2 .. ẽ_5 (ẽ_i = x_i − x_ic)
        std::array<double, 5> xi{};           // ξ_1 (≡ 0) .. ξ_5 before this update's step
        std::array<double, 5> compensated{};  // v_i = ẽ_i − ξ_i
        BacksteppingTerms terms;              // for the adaptive design's regressors
    };

    CommandFilteredBackstepping(const CommandFilterConfig& config, double period_s);

    // The command u (A, before the loop's clip) for the gains k_1..k_5. The last compensating
    // signal sees u clipped to the model's ±i_max (Farrell's treatment of a magnitude limit).
    double update(const Measurement& y, const ReferenceSample& r, const std::array<double, 5>& k,
                  const PlantParameters& p, const DerivedParameters& q,
                  const BacksteppingOffsets& offsets = {}) noexcept;
    void reset() noexcept;
    const Signals& last_signals() const noexcept { return signals_; }

  private:
    double period_s_;
    bool compensation_;
    std::array<CommandFilter, 3> filters_;
    std::array<double, 5> xi_{};
    Signals signals_;
};

}  // namespace hil
