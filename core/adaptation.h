#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string_view>

#include "range.h"

namespace hil {

// The estimates the adaptive design learns, in their slots (docs/model.md §4.7).
struct AdaptiveEstimate {
    enum : std::size_t { m, fn_mu_v, fn_mu_c, tau_d, beta_e, delta, count };
};
inline constexpr std::size_t kAdaptiveEstimates = AdaptiveEstimate::count;

// One estimate: its config key (controller.adaptation.KEY), what it is, and its default bounds
// (the parameter ranges of docs/model.md §1.4 where it is a parameter).
struct EstimateInfo {
    std::string_view key;
    std::string_view description;
    std::string_view unit;
    Range default_bounds;
};
std::span<const EstimateInfo> adaptive_estimates();

// Each estimate is kept inside [min, max] (controller.adaptation).
struct AdaptationBounds {
    std::array<Range, kAdaptiveEstimates> range;
};
AdaptationBounds default_adaptation_bounds();
// (Both defined with the controller, core/controllers/adaptive_backstepping.cpp.)

}  // namespace hil
