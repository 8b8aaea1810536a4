// `hilbench tune CONFIG [--gains k_1,...] --objective ise|itae|rms|ss_max [--robust SPEC.json]
//  [--aggregate worst|mean] [--max-evals N] [--max-clipped S] [--step S] [--jobs N]
//  [--out TUNED.json] [--set key=value]...`
#include <QFileInfo>
#include <cmath>
#include <cstdio>

#include "cli_args.h"
#include "commands.h"
#include "config_json.h"
#include "json_fields.h"
#include "json_reader.h"
#include "stop_signals.h"
#include "sweep_args.h"
#include "sweep_pool.h"
#include "tuner.h"

namespace hil::app {

namespace {

std::string gains_text(const QStringList& keys, const std::vector<double>& gains) {
    std::string text;
    for (qsizetype j = 0; j < keys.size(); ++j)
        text += (j ? " " : "") + keys[j].section('.', -1).toStdString() + "=" +
                QString::number(gains[j], 'g', 6).toStdString();  // the JSON has every digit
    return text;
}

std::string evaluation_json(const QStringList& keys, const std::vector<double>& gains,
                            const Evaluation& e) {
    JsonFields g;
    for (qsizetype j = 0; j < keys.size(); ++j) g.number(keys[j].toStdString(), gains[j]);
    JsonFields j;
    j.raw("gains", g.object())
        .number("score", e.score)
        .flag("feasible", e.feasible)
        .text("status", e.status.toStdString())
        .text("violation", e.why.toStdString())
        .number("rms_error_deg", e.metrics.rms_error_deg)
        .number("max_error_deg", e.metrics.max_error_deg)
        .number("ss_max_error_deg", e.metrics.ss_max_error_deg)
        .number("ise_deg2_s", e.metrics.ise_deg2_s)
        .number("itae_deg_s2", e.metrics.itae_deg_s2)
        .count("endstop_hits", e.metrics.endstop_hits)
        .number("clipped_time_s", e.metrics.clipped_time_s)
        .number("peak_abs_u_A", e.metrics.peak_abs_u_a);
    return j.object();
}

bool number_arg(const QString& option, const QString& text, double min, double max, double* out) {
    bool ok = false;
    const double v = text.toDouble(&ok);
    if (!ok || !(v >= min && v <= max)) {
        error_line(
            QString("%1 %2: expected a number in [%3, %4]")
                .arg(option, text, QString::number(min, 'g', 10), QString::number(max, 'g', 10)));
        return false;
    }
    *out = v;
    return true;
}

struct TuneArgs {
    QString config, robust, out;
    QStringList sets;
    TuneOptions options;
};

// The options, or nullopt after printing what is wrong (the option, the value, what is allowed).
std::optional<TuneArgs> parse_tune_args(const QStringList& args) {
    TuneArgs a;
    a.options.jobs = all_cores();
    bool have_objective = false;
    for (int i = 0; i < args.size(); ++i) {
        const QString& arg = args[i];
        if (!arg.startsWith('-')) {
            if (!a.config.isEmpty()) {
                error_line("only one CONFIG may be given; got " + a.config + " and " + arg);
                return std::nullopt;
            }
            // A file, or a built-in preset by name.
            a.config = config_argument(arg);
            continue;
        }
        if (i + 1 >= args.size()) {
            error_line(arg + " needs a value (or is not an option of tune)");
            return std::nullopt;
        }
        const QString value = args[++i];
        double number = 0;
        if (arg == "--gains") {
            a.options.gains = value.split(',');
            if (a.options.gains.contains(QString())) {
                error_line("--gains \"" + value +
                           "\": expected gain names separated by commas, e.g. k_3,k_4 (an "
                           "empty name is not one)");
                return std::nullopt;
            }
        } else if (arg == "--objective") {
            const auto o = objective_from_name(value);
            if (!o) {
                error_line("--objective " + value + ": expected ise, itae, rms or ss_max");
                return std::nullopt;
            }
            a.options.objective = *o;
            have_objective = true;
        } else if (arg == "--robust") {
            a.robust = value;
        } else if (arg == "--aggregate") {
            if (value != "worst" && value != "mean") {
                error_line("--aggregate " + value + ": expected worst or mean");
                return std::nullopt;
            }
            a.options.robust_mean = value == "mean";
        } else if (arg == "--max-evals") {
            if (!number_arg(arg, value, 1, 100000, &number)) return std::nullopt;
            if (number != std::floor(number)) {
                error_line("--max-evals " + value + ": expected a whole number in [1, 100000]");
                return std::nullopt;
            }
            a.options.max_evals = static_cast<int>(number);
        } else if (arg == "--max-clipped") {
            if (!number_arg(arg, value, 0, 86400, &a.options.max_clipped_s)) return std::nullopt;
        } else if (arg == "--step") {
            if (!number_arg(arg, value, 0.01, 5, &a.options.step)) return std::nullopt;
        } else if (arg == "--jobs") {
            const auto jobs = jobs_arg(value);
            if (!jobs) return std::nullopt;
            a.options.jobs = *jobs;
        } else if (arg == "--out") {
            if (value.isEmpty() || QFileInfo(value).isDir()) {
                error_line("--out \"" + value + "\": expected a file name" +
                           (value.isEmpty() ? QString() : QString(", got a directory")));
                return std::nullopt;
            }
            a.out = value;
        } else if (arg == "--set") {
            a.sets.append(value);
        } else {
            error_line("unknown option " + arg +
                       " for tune (allowed: --gains, --objective, --robust, --aggregate, "
                       "--max-evals, --max-clipped, --step, --jobs, --out, --set)");
            return std::nullopt;
        }
    }
    if (a.config.isEmpty() || !have_objective) {
        error_line("tune needs CONFIG and --objective ise|itae|rms|ss_max");
        return std::nullopt;
    }
    return a;
}

}  // namespace

int tune_command(const QStringList& args) {
    install_stop_signals();
    const auto a = parse_tune_args(args);
    if (!a) return kExitBadInput;
    QStringList errors;
    std::optional<SweepSpec> robust;
    if (!a->robust.isEmpty()) {
        robust = read_sweep_spec(a->robust, &errors);
        if (!robust) {
            for (const QString& e : errors) error_line("--robust " + e);
            return kExitBadInput;
        }
    }
    const auto tuner = Tuner::create(a->config, a->sets, robust, a->options, &errors);
    if (!tuner) {
        for (const QString& e : errors) error_line(e);
        return kExitBadInput;
    }
    const QStringList keys = tuner->gain_keys();
    const TuneResult result = tuner->run(&stop_signal_received(), [&keys](const TuneProgress& p) {
        std::fprintf(stderr, "iteration %3d  evals %4d  best %.6g  size %.3g  %s\n", p.iteration,
                     p.evals, p.best_score, p.size, gains_text(keys, p.best_gains).c_str());
    });
    RunConfig tuned = result.tuned;
    tuned.description = "hilbench tune --objective " +
                        std::string(objective_name(a->options.objective)) + " from " +
                        a->config.toStdString() +
                        (tuned.description.empty() ? "" : ": " + tuned.description);
    QString error;
    int write_status = kExitOk;
    if (!a->out.isEmpty() && !save_config(tuned, a->out, &error, &write_status))
        error_line("--out " + error +
                   ": the tuned config was not written (its gains are in "
                   "the summary's \"final\")");
    JsonFields summary;
    summary.text("status", result.final.feasible ? "ok" : "infeasible")
        .text("controller", name_of(result.tuned.controller))
        .text("objective", objective_name(a->options.objective))
        .text("metric", objective_metric(a->options.objective))
        .text("aggregate", robust ? (a->options.robust_mean ? "mean" : "worst") : "single")
        .count("points", tuner->points())
        .count("evals", static_cast<std::uint64_t>(result.evals))
        .count("iterations", static_cast<std::uint64_t>(result.iterations))
        .text("stopped", result.stopped.toStdString())
        .raw("start", evaluation_json(keys, result.start_gains, result.start))
        .raw("final", evaluation_json(keys, result.final_gains, result.final))
        .text("out", a->out.toStdString())
        .flag("out_written", !a->out.isEmpty() && write_status == kExitOk);
    std::printf("%s\n", summary.object().c_str());
    if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
        error_line("stdout: writing the summary failed");
        return kExitFailure;
    }
    if (write_status != kExitOk) return write_status;
    return result.final.feasible ? kExitOk : kExitFailure;
}

}  // namespace hil::app
