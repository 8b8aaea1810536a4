#pragma once

#include <QString>
#include <QStringList>
#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/run_config.h"
#include "core/identification.h"
#include "recording_file.h"

namespace hil::app {

// What `hilbench identify` and the window's Identify dialog ask for (docs/identify.md).
struct IdentifyRequest {
    QString recording;  // the CSV to fit
    QString validate;   // optional: a second recording to check the fit on
    RunConfig base;     // initial values, plant model, integrator
    QString base_name;  // for the fitted config's description
    QStringList params = {"beta_e", "F_N", "mu_c", "c_li", "k_v"};
    std::vector<ColumnMapping> columns;
    double segment_s = 0.25;
    std::array<double, ident::kChannelCount> sigma;  // SI; NaN: estimated
    int max_iterations = 100;
    int jobs = 1;
    IdentifyRequest() { sigma.fill(std::numeric_limits<double>::quiet_NaN()); }
};

inline constexpr Range kSegmentRange{0.005, 60.0};  // s
inline constexpr int kMaxDelayScan = 100;           // periods

// The --params list parsed: the unknowns, and the delays to scan (0 only without `delay`).
struct IdentifyPlan {
    std::vector<ident::Unknown> unknowns;
    std::vector<std::string> units;  // per unknown: its unit in the report
    int max_delay = 0;
    QStringList notes;  // e.g. a parameter started off zero
};
std::optional<IdentifyPlan> plan_identify(const IdentifyRequest& request, QStringList* errors);

// A recording read for a fit: t_s, u_A and theta_deg required, the other channels if there.
std::optional<ident::Data> read_identify_data(const QString& path,
                                              const std::vector<ColumnMapping>& columns,
                                              double i_max, QString* error);

struct IdentifyOutcome {
    ident::Result fit;
    std::optional<ident::Validation> validation;
    std::optional<ident::Data> validation_data;
    ident::Data data;  // the fitted recording, shifted by the delay found
    int delay_periods = 0;
    struct DelayFit {
        int periods = 0;
        double chi2_per_residual = 0.0;
        // Σ n_c ln(rms_c) / Σ n_c over the channels: the fits' σ are their own residuals, so
        // χ² per residual is about 1 at every delay; this compares them (the Gaussian
        // likelihood with each channel's σ estimated).
        double mean_log_rms = 0.0;
    };
    std::vector<DelayFit> delay_scan;
    RunConfig fitted;
    std::string report_json;  // the report (docs/identify.md)
    double seconds = 0.0;
};

struct IdentifyProgress {
    int delay = 0, iteration = 0, evaluations = 0;
    double cost = 0.0;
};

// Runs the fit (and the validation); nullopt with *errors for bad input (exit 2).
std::optional<IdentifyOutcome> identify(
    const IdentifyRequest& request, const std::function<void(const IdentifyProgress&)>& progress,
    const std::atomic<bool>* stop, QStringList* errors);

// Pairs whose correlation exceeds this are flagged as not separately identifiable.
inline constexpr double kCorrelationFlag = 0.95;

}  // namespace hil::app
