#pragma once

#include <cmath>
#include <string_view>

#include "core/sample.h"
#include "ui/plot_panel.h"
#include "ui/units.h"

namespace hil::ui {

// Which sample field (live) and which CSV column (an overlay read from disk) go to which series
// of the fixed plots, in display units. The controller's internal signals follow its table row
// (SignalInfo: column, display_scale).
struct PlotChannel {
    PlotPanel::PlotIndex plot;
    int series;
    double (*value)(const Sample&);
    const char* column;  // CsvWriter's header name
    double csv_scale;    // display value = CSV value × csv_scale
};

inline const PlotChannel kPlotChannels[] = {
    {PlotPanel::kTheta, 0, [](const Sample& s) { return s.theta_rad * kDegPerRad; }, "theta_deg",
     1.0},
    {PlotPanel::kTheta, 1, [](const Sample& s) { return s.theta_ref_rad * kDegPerRad; },
     "theta_ref_deg", 1.0},
    {PlotPanel::kTheta, PlotPanel::kMeasuredThetaSeries,
     [](const Sample& s) { return s.theta_measured_rad * kDegPerRad; }, "theta_measured_deg", 1.0},
    {PlotPanel::kPressure, 0, [](const Sample& s) { return s.p_L_pa * kMpaPerPa; }, "p_L_Pa",
     kMpaPerPa},
    {PlotPanel::kPressure, 1, [](const Sample& s) { return s.p1_pa * kMpaPerPa; }, "p1_Pa",
     kMpaPerPa},
    {PlotPanel::kPressure, 2, [](const Sample& s) { return s.p2_pa * kMpaPerPa; }, "p2_Pa",
     kMpaPerPa},
    {PlotPanel::kValve, 0, [](const Sample& s) { return s.x_v_m * kMmPerM; }, "x_v_m", kMmPerM},
    {PlotPanel::kValve, 1, [](const Sample& s) { return s.u_a * kMaPerA; }, "u_A", kMaPerA},
    {PlotPanel::kError, 0, [](const Sample& s) { return s.error_rad * kDegPerRad; }, "error_deg",
     1.0},
    // The observer's estimates (NaN without one). The estimate vector is the model's state:
    // x_v is its fifth entry with two chambers, its fourth in the reduced model (no p1, p2).
    {PlotPanel::kTheta, PlotPanel::kEstimatedThetaSeries,
     [](const Sample& s) { return s.estimated ? s.estimate[0] * kDegPerRad : NAN; },
     "theta_hat_deg", 1.0},
    {PlotPanel::kValve, PlotPanel::kEstimatedXvSeries,
     [](const Sample& s) {
         return s.estimated ? s.estimate[std::isnan(s.p1_pa) ? 3 : 4] * kMmPerM : NAN;
     },
     "x_v_hat_m", kMmPerM},
};

inline bool is_estimate_channel(std::size_t channel) {
    const std::string_view column = kPlotChannels[channel].column;
    return column == "theta_hat_deg" || column == "x_v_hat_m";
}

}  // namespace hil::ui
