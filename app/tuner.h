#pragma once

#include <QString>
#include <QStringList>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "app/run_config.h"
#include "core/controllers/controller_info.h"
#include "core/metrics.h"
#include "sweep_spec.h"

namespace hil::app {

enum class Objective { Ise, Itae, Rms, SsMax };
std::optional<Objective> objective_from_name(const QString& name);  // ise, itae, rms, ss_max
const char* objective_name(Objective objective);
const char* objective_metric(Objective objective);  // the summary field: ise_deg2_s, ...
double objective_value(Objective objective, const RunMetrics& metrics);

struct TuneOptions {
    // The gains to tune: their keys in the controller's GainInfo rows (k_1, k_P) or their
    // `--set` key paths (controller.gains.k_1); empty: every gain of the controller.
    QStringList gains;
    Objective objective = Objective::Ise;
    int max_evals = 200;
    double max_clipped_s = -1.0;  // a bound on clipped_time_s; < 0: none
    bool robust_mean = false;     // --robust scores the worst point, or the mean with this
    double step = 0.5;            // the first simplex's size in ln(gain)
    int jobs = 1;                 // threads for the --robust points
};

// What one candidate scored. Constraints are penalties: a non-finite state, a failed run or a
// gain outside its range scores ≥ 1e9, an end-stop hit or clipping beyond the bound 1e6 more
// than the objective, so any feasible candidate beats every infeasible one.
struct Evaluation {
    double score = 0.0;
    bool feasible = false;
    QString why;         // the violated constraint, if any
    RunMetrics metrics;  // of the worst point (of the one point without --robust)
    QString status;      // the --batch status of that run ("invalid": not run)
};

struct TuneProgress {
    int iteration = 0;
    int evals = 0;
    double best_score = 0.0;
    double size = 0.0;  // the simplex's size in ln(gain)
    std::vector<double> best_gains;
};

struct TuneResult {
    std::vector<double> start_gains, final_gains;
    Evaluation start, final;
    int evals = 0;
    int iterations = 0;
    QString stopped;  // "converged", "max_evals", "cancelled" or "stuck"
    RunConfig tuned;  // the config with the final gains
};

// Tunes a controller's gains by GSL's Nelder-Mead (nmsimplex2) in ln(gain) space, from the
// config's own gains. A candidate is the config (with its --set lines) with the gains written
// into its ControllerGains through their GainInfo rows, run as `--batch` runs it (run_batch);
// with a robust SPEC, at every point of that SPEC (its "set", grid and Monte Carlo lines
// applied over CONFIG; the SPEC's base is not used), in parallel.
class Tuner {
  public:
    // Checks the gains (the controller's, positive to start from, not varied by the SPEC) and
    // builds every robust point's config once; nullptr with the problems in *errors.
    static std::unique_ptr<Tuner> create(const QString& config_path, const QStringList& set_lines,
                                         const std::optional<SweepSpec>& robust,
                                         const TuneOptions& options, QStringList* errors);
    // The same on a config already built and checked (the window's), without --robust.
    static std::unique_ptr<Tuner> create(const RunConfig& config, const TuneOptions& options,
                                         QStringList* errors);

    // The tuned gains' `--set` key paths (controller.gains.k_1, ...).
    QStringList gain_keys() const;
    const std::vector<double>& start_gains() const { return start_; }
    std::size_t points() const { return points_.size(); }
    Evaluation evaluate(const std::vector<double>& gains) const;
    // Runs to convergence (simplex size < 1e-3 in ln gain), until max_evals is reached (the
    // iteration under way finishes) or *cancel. `progress` is called after every iteration.
    TuneResult run(const std::atomic<bool>* cancel,
                   const std::function<void(const TuneProgress&)>& progress) const;
    // The config (without the robust lines) with these gains.
    RunConfig config_with(const std::vector<double>& gains) const;

  private:
    Tuner() = default;
    // The gains and their start values; `source` names the config in messages.
    static std::unique_ptr<Tuner> prepare(const RunConfig& config, const QString& source,
                                          const std::optional<SweepSpec>& robust,
                                          const TuneOptions& options, QStringList* errors);
    // *why is set when a gain is outside its range (nothing is written then).
    bool write_gains(RunConfig& config, const std::vector<double>& gains, QString* why) const;
    Evaluation score_run(const RunConfig& config) const;

    const ControllerInfo* info_ = nullptr;
    std::vector<const GainInfo*> gains_;
    RunConfig base_;
    std::vector<RunConfig> points_;  // each robust point's config; just base_ without
    TuneOptions options_;
    std::vector<double> start_;
};

}  // namespace hil::app
