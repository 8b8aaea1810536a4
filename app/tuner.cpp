#include "tuner.h"

#include <gsl/gsl_multimin.h>

#include <algorithm>
#include <cmath>
#include <exception>

#include "batch_run.h"
#include "config_json.h"
#include "json_reader.h"
#include "sweep_pool.h"

namespace hil::app {

namespace {

constexpr double kFailed = 1e9;     // non-finite, not runnable, a gain outside its range
constexpr double kViolation = 1e6;  // end stop hit, clipping beyond the bound
const QString kGainPrefix = "controller.gains.";

constexpr Objective kObjectives[] = {Objective::Ise, Objective::Itae, Objective::Rms,
                                     Objective::SsMax};

struct Minimizer {
    const Tuner* tuner;
    std::vector<double> start;  // the gains as given; the simplex works on their logs
    const std::atomic<bool>* cancel = nullptr;
    int evals = 0;
    Evaluation first;  // the start's
    Evaluation best;
    std::vector<double> best_gains;
};

double simplex_f(const gsl_vector* x, void* params) {
    auto& m = *static_cast<Minimizer*>(params);
    // Cancelled: the rest of GSL's iteration (a shrink evaluates every vertex) runs nothing,
    // so a signal stops the tuner within a run, not within an iteration.
    if (m.cancel && m.cancel->load(std::memory_order_relaxed)) return kFailed * 10.0;
    std::vector<double> gains(x->size);
    // exp(log(g)) is not always g to the last digit: a coordinate still at the start's log is
    // the start's gain exactly, so the start is evaluated (and reported) as --batch runs it.
    for (std::size_t j = 0; j < x->size; ++j) {
        const double v = gsl_vector_get(x, j);
        gains[j] = v == std::log(m.start[j]) ? m.start[j] : std::exp(v);
    }
    Evaluation e = m.tuner->evaluate(gains);
    if (m.evals++ == 0) m.first = e;
    const double score = e.score;
    if (score < m.best.score) {
        m.best = std::move(e);
        m.best_gains = gains;
    }
    return score;
}

QStringList gain_keys_of(const ControllerInfo& info) {
    QStringList keys;
    for (const GainInfo& gain : info.gains) keys.append(qt_text(gain.key));
    return keys;
}

// The controllers that have gains, for a message.
QStringList tunable_controllers() {
    QStringList names;
    for (const ControllerInfo& row : controller_table()) {
        if (!row.gains.empty()) names.append(qt_text(row.json_name));
    }
    return names;
}

// Whether a `--set` line or a varied key of the SPEC sets this gain.
bool spec_sets(const SweepSpec& spec, const QString& key) {
    for (const QString& line : spec.fixed) {
        if (line.section('=', 0, 0).trimmed() == key) return true;
    }
    return spec.varied_keys().contains(key);
}

}  // namespace

std::optional<Objective> objective_from_name(const QString& name) {
    for (Objective o : kObjectives) {
        if (name == objective_name(o)) return o;
    }
    return std::nullopt;
}

const char* objective_name(Objective objective) {
    switch (objective) {
        case Objective::Ise:
            return "ise";
        case Objective::Itae:
            return "itae";
        case Objective::Rms:
            return "rms";
        case Objective::SsMax:
            break;
    }
    return "ss_max";
}

const char* objective_metric(Objective objective) {
    switch (objective) {
        case Objective::Ise:
            return "ise_deg2_s";
        case Objective::Itae:
            return "itae_deg_s2";
        case Objective::Rms:
            return "rms_error_deg";
        case Objective::SsMax:
            break;
    }
    return "ss_max_error_deg";
}

double objective_value(Objective objective, const RunMetrics& m) {
    switch (objective) {
        case Objective::Ise:
            return m.ise_deg2_s;
        case Objective::Itae:
            return m.itae_deg_s2;
        case Objective::Rms:
            return m.rms_error_deg;
        case Objective::SsMax:
            break;
    }
    return m.ss_max_error_deg;
}

std::unique_ptr<Tuner> Tuner::create(const RunConfig& config, const TuneOptions& options,
                                     QStringList* errors) {
    auto tuner = prepare(config, "the config", std::nullopt, options, errors);
    if (tuner) tuner->points_.push_back(tuner->base_);
    return tuner;
}

std::unique_ptr<Tuner> Tuner::prepare(const RunConfig& config_in, const QString& source,
                                      const std::optional<SweepSpec>& robust,
                                      const TuneOptions& options, QStringList* errors) {
    const RunConfig* config = &config_in;
    std::unique_ptr<Tuner> tuner(new Tuner);
    tuner->base_ = *config;
    tuner->options_ = options;
    tuner->info_ = &controller_info(config->controller);
    const ControllerInfo& info = *tuner->info_;
    const QString controller = qt_text(info.json_name);
    if (config->daq.backend == daq::Backend::Comedi) {
        errors->append(source +
                       ": daq.backend \"comedi\": tune runs many evaluations at once and a board "
                       "carries one run (tune on the model, then try the gains on the board with "
                       "--batch)");
        return nullptr;
    }
    if (info.gains.empty()) {
        errors->append(source + ": controller.type " + controller +
                       " has no gains to tune (allowed: " + tunable_controllers().join(", ") + ")");
        return nullptr;
    }
    QStringList names = options.gains;
    if (names.isEmpty()) names = gain_keys_of(info);
    const GainValues values = config->gains.get(config->controller);
    for (const QString& name : names) {
        const QString key = name.startsWith(kGainPrefix) ? name.mid(kGainPrefix.size()) : name;
        const GainInfo* gain = find_gain(info, key.toStdString());
        if (!gain) {
            errors->append("--gains " + name + ": not a gain of the " + controller +
                           " controller (allowed: " + gain_keys_of(info).join(", ") +
                           ", or as key paths " + kGainPrefix + "K)");
            continue;
        }
        if (std::find(tuner->gains_.begin(), tuner->gains_.end(), gain) != tuner->gains_.end()) {
            errors->append("--gains " + name + ": given twice");
            continue;
        }
        const double v = values[gain->member];
        if (!(v > 0)) {
            errors->append("--gains " + name + ": starts at " + number_text(v) +
                           "; tuning in ln(gain) needs a positive start (--set " + kGainPrefix +
                           key + "=...)");
        }
        if (robust && spec_sets(*robust, kGainPrefix + key)) {
            errors->append("--robust " + robust->path + ": sets " + kGainPrefix + key +
                           ", which --gains tunes");
        }
        tuner->gains_.push_back(gain);
        tuner->start_.push_back(v);
    }
    if (!errors->isEmpty()) return nullptr;
    return tuner;
}

std::unique_ptr<Tuner> Tuner::create(const QString& config_path, const QStringList& set_lines,
                                     const std::optional<SweepSpec>& robust,
                                     const TuneOptions& options, QStringList* errors) {
    const auto base = ConfigTemplate::load(config_path, errors);
    const auto config = base ? base->with(set_lines, errors) : std::nullopt;
    if (!config) return nullptr;
    auto tuner = prepare(*config, config_path, robust, options, errors);
    if (!tuner) return nullptr;
    const QString controller = qt_text(tuner->info_->json_name);
    if (!robust) {
        tuner->points_.push_back(tuner->base_);
        return tuner;
    }
    // Every point must be a valid config with the same controller, before the first run.
    for (std::uint64_t i = 0; i < robust->points(); ++i) {
        QStringList point_errors;
        auto point = base->with(set_lines + point_set_lines(*robust, i), &point_errors);
        if (point && point->controller != config->controller) {
            point_errors.append("controller.type: the SPEC changes it to " +
                                qt_name(point->controller) + "; it must stay " + controller);
        }
        for (const QString& line : point_errors)
            errors->append("--robust " + robust->path + ": point " + QString::number(i) + ": " +
                           line);
        if (errors->size() >= 20) break;  // one bad axis value repeats at many points
        if (point) tuner->points_.push_back(*point);
    }
    if (!errors->isEmpty()) return nullptr;
    return tuner;
}

QStringList Tuner::gain_keys() const {
    QStringList keys;
    for (const GainInfo* gain : gains_) keys.append(kGainPrefix + qt_text(gain->key));
    return keys;
}

bool Tuner::write_gains(RunConfig& config, const std::vector<double>& gains, QString* why) const {
    for (std::size_t j = 0; j < gains_.size(); ++j) {
        if (!gains_[j]->range.contains(gains[j])) {
            *why = kGainPrefix + qt_text(gains_[j]->key) + " = " + number_text(gains[j]) +
                   " is outside [" + number_text(gains_[j]->range.min) + ", " +
                   number_text(gains_[j]->range.max) + "]";
            return false;
        }
    }
    GainValues& values = config.gains.edit(config.controller);
    for (std::size_t j = 0; j < gains_.size(); ++j) values[gains_[j]->member] = gains[j];
    return true;
}

RunConfig Tuner::config_with(const std::vector<double>& gains) const {
    RunConfig config = base_;
    QString why;
    write_gains(config, gains, &why);  // the gains the minimizer kept were all in range
    return config;
}

Evaluation Tuner::score_run(const RunConfig& config) const {
    Evaluation e;
    RunSummary summary;
    try {
        summary = run_batch(config, {});
    } catch (const std::exception& error) {
        e.score = kFailed;
        e.why = QString("failed: ") + error.what();
        e.status = "failed";
        return e;
    }
    const RunMetrics& m = summary.metrics();
    e.metrics = m;
    e.status = qt_text(status_name(summary.outcome));
    const double j = objective_value(options_.objective, m);
    if (summary.outcome != RunOutcome::Completed || !std::isfinite(j)) {
        e.score = kFailed;
        e.why = e.status + ": " + QString::fromStdString(summary.message);
    } else if (m.endstop_hits > 0) {
        e.score = kViolation * (1.0 + double(m.endstop_hits) / double(m.samples)) + j;
        e.why = QString("%1 end-stop hits").arg(m.endstop_hits);
    } else if (options_.max_clipped_s >= 0 && m.clipped_time_s > options_.max_clipped_s) {
        e.score = kViolation * (1.0 + m.clipped_time_s - options_.max_clipped_s) + j;
        e.why = "clipped " + number_text(m.clipped_time_s) + " s > " +
                number_text(options_.max_clipped_s) + " s";
    } else {
        e.score = j;
        e.feasible = true;
    }
    return e;
}

Evaluation Tuner::evaluate(const std::vector<double>& gains) const {
    std::vector<RunConfig> configs = points_;
    for (RunConfig& config : configs) {
        Evaluation out;
        if (!write_gains(config, gains, &out.why)) {
            // Further out scores worse, so the simplex turns back towards the range.
            double beyond = 0.0;
            for (std::size_t j = 0; j < gains.size(); ++j)
                beyond = std::max(beyond, std::log(gains[j] / gains_[j]->range.max));
            out.score = kFailed * (1.0 + beyond);
            out.status = "invalid";
            return out;
        }
    }
    std::vector<Evaluation> results(configs.size());
    run_pool(configs.size(), options_.jobs, nullptr,
             [&](std::size_t k) { results[k] = score_run(configs[k]); });
    double sum = 0.0;
    Evaluation worst = results.front();
    for (const Evaluation& e : results) {
        sum += e.score;
        if (e.score > worst.score) worst = e;
    }
    if (options_.robust_mean) worst.score = sum / double(results.size());
    worst.feasible =
        std::all_of(results.begin(), results.end(), [](const Evaluation& e) { return e.feasible; });
    return worst;
}

TuneResult Tuner::run(const std::atomic<bool>* cancel,
                      const std::function<void(const TuneProgress&)>& progress) const {
    TuneResult result;
    result.start_gains = start_;
    const std::size_t n = start_.size();
    Minimizer m{this, start_, cancel, 0, {}, {}, start_};
    m.best.score = HUGE_VAL;
    gsl_vector* x = gsl_vector_alloc(n);
    gsl_vector* step = gsl_vector_alloc(n);
    for (std::size_t j = 0; j < n; ++j) {
        gsl_vector_set(x, j, std::log(start_[j]));
        gsl_vector_set(step, j, options_.step);
    }
    gsl_multimin_function f{&simplex_f, n, &m};
    gsl_multimin_fminimizer* s =
        gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, n);
    // The first evaluation is the start itself (set evaluates x, then x + step_j).
    gsl_multimin_fminimizer_set(s, &f, x, step);
    result.start = m.first;
    result.stopped = "max_evals";
    while (m.evals < options_.max_evals) {
        if (cancel && cancel->load()) {
            result.stopped = "cancelled";
            break;
        }
        if (gsl_multimin_fminimizer_iterate(s) != GSL_SUCCESS) {
            result.stopped = "stuck";  // GSL could not shrink the simplex any further
            break;
        }
        ++result.iterations;
        const double size = gsl_multimin_fminimizer_size(s);
        if (progress) progress({result.iterations, m.evals, m.best.score, size, m.best_gains});
        if (gsl_multimin_test_size(size, 1e-3) == GSL_SUCCESS) {
            result.stopped = "converged";
            break;
        }
    }
    gsl_multimin_fminimizer_free(s);
    gsl_vector_free(step);
    gsl_vector_free(x);
    result.evals = m.evals;
    result.final_gains = m.best_gains;
    result.final = m.best;
    result.tuned = config_with(m.best_gains);
    return result;
}

}  // namespace hil::app
