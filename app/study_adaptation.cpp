// `hilbench study adaptation`: fixed and adaptive backstepping side by side on the cases of
// docs/adaptive-backstepping.md, each case one preset and its --set lines (printed, so any cell
// reruns with --batch), and the estimates at the end of a 10 s heavy run against the plant's.
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <vector>

#include "batch_run.h"
#include "commands.h"
#include "config_json.h"
#include "core/controllers/adaptive_backstepping.h"
#include "csv_reader.h"
#include "input_file.h"
#include "sweep_pool.h"
#include "sweep_spec.h"

namespace hil::app {

namespace {

constexpr const char* kFixed = "controller.type=backstepping";
constexpr const char* kAdaptive = "controller.type=adaptive_backstepping";

// A heavy leg (m 16 kg) and a stiff cylinder (F_N 40 N); the controller keeps Table 3's model.
const QStringList kHeavy{"plant.parameters.m=16", "plant.parameters.F_N=40",
                         "controller.model_overrides.m=6.4", "controller.model_overrides.F_N=10"};
const QStringList kNoisyCards{"daq.ai_noise_V=0.001", R"(observer={"type":"ekf"})"};
const QString kPayload =
    R"(disturbance={"payload":{"type":"step","step_time_s":2.5,"initial_kg":0,"amplitude_kg":2}})";
constexpr double kPayloadAt = 2.5;
const QString kStep = R"(reference={"type":"step","amplitude_deg":10,"step_time_s":0.5})";

struct Outcome {
    bool ok = false;
    RunSummary summary;
    QString error;
};

Outcome run_case(const QString& preset, const QStringList& sets, const std::string& csv = {}) {
    Outcome o;
    QStringList errors;
    const auto config = load_config(preset, sets, &errors);
    if (!config) {
        o.error = errors.join("; ");
        return o;
    }
    o.summary = run_batch(*config, csv);
    o.ok = o.summary.outcome == RunOutcome::Completed;
    if (!o.ok) o.error = QString::fromStdString(o.summary.message);
    return o;
}

// After a step at t_step: how long |e| takes to come back for good within 1.1 × the largest
// |e| of the steady state before it ([t_ss, t_step)); NaN when it is still out at the end.
double recovery(const QString& csv_path, double t_ss, double t_step, QString* error) {
    const auto csv = read_csv_file(csv_path, kMaxRecordingBytes, error);
    if (!csv || csv->rows.empty()) return NAN;
    const QStringList& header = csv->rows.front().fields;
    const qsizetype t_col = header.indexOf("t_s"), e_col = header.indexOf("error_deg");
    // The rows are in time order: `before` is complete when the first row after the step comes.
    double before = 0.0, last_out = t_step, t_end = 0.0, t = 0.0, e = 0.0;
    for (std::size_t i = 1; i < csv->rows.size(); ++i) {
        const QStringList& f = csv->rows[i].fields;
        if (!read_number(f[t_col], t) || !read_number(f[e_col], e)) continue;
        t_end = t;
        if (t >= t_ss && t < t_step) before = std::max(before, std::abs(e));
        if (t >= t_step && std::abs(e) > 1.1 * before) last_out = t;
    }
    return last_out >= t_end ? NAN : last_out - t_step;
}

// The worst, median and 95th percentile of ss max over wearer_spread, both controllers.
struct Spread {
    std::vector<double> fixed, adaptive;
    QString error;
};

Spread run_spread() {
    Spread s;
    QStringList errors;
    const auto spec = read_sweep_spec(":/sweeps/wearer_spread.json", &errors);
    if (!spec) {
        s.error = errors.join("; ");
        return s;
    }
    const std::size_t n = spec->points();
    s.fixed.assign(n, NAN);
    s.adaptive.assign(n, NAN);
    std::mutex failed;
    run_pool(n, all_cores(), nullptr, [&](std::size_t k) {
        const QStringList lines = point_set_lines(*spec, k);
        for (auto [type, out] : {std::pair{kFixed, &s.fixed}, std::pair{kAdaptive, &s.adaptive}}) {
            const Outcome o = run_case(spec->base_path, lines + QStringList{type});
            if (o.ok) {
                (*out)[k] = o.summary.metrics().ss_max_error_deg;
            } else {
                const std::lock_guard lock(failed);
                s.error = QString("wearer %1: %2").arg(k).arg(o.error);
            }
        }
    });
    return s;
}

double quantile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v.empty() ? NAN : v[static_cast<std::size_t>(std::lround(q * double(v.size() - 1)))];
}

void print_row(const char* label, double fixed, double adaptive, const char* target) {
    std::printf("%-44s %10.5f %10.5f   %s\n", label, fixed, adaptive, target);
    std::fflush(stdout);
}

}  // namespace

int study_adaptation(const QStringList& extra) {
    const QString table6 = preset_path("paper_backstepping_2");
    const QString push = preset_path("wearer_push");
    const QString cards = preset_path("paper_backstepping_2_usb_daq");
    std::printf(
        "Adaptation study: Table 6's k_1..k_5, fixed and adaptive (default Gamma, bounds "
        "docs/adaptive-backstepping.md);\nss max |theta - theta_d| in degrees, t >= t_ss (2 s of a "
        "5 s 1 Hz 10 deg sine), against the true angle.\n\n");
    std::printf("%-44s %10s %10s   %s\n", "case", "fixed", "adaptive", "target (adaptive)");
    struct Row {
        const char* label;
        QString preset;
        QStringList sets;
        const char* target;
    };
    const Row rows[] = {
        {"Table 3 plant, nominal model", table6, {}, "<= 0.003 (no worse)"},
        {"m 16 kg, F_N 40 N, nominal model", table6, kHeavy, "<= 0.005"},
        {"wearer_push (+5 N.m at 2.5 s)", push, {}, "<= 0.0028"},
        {"16-bit cards, 1 mV AI noise, EKF", cards, kNoisyCards, "<= 0.01, estimates bounded"},
    };
    for (const Row& row : rows) {
        const Outcome f = run_case(row.preset, row.sets + extra + QStringList{kFixed});
        const Outcome a = run_case(row.preset, row.sets + extra + QStringList{kAdaptive});
        if (!f.ok || !a.ok) {
            std::fprintf(stderr, "hilbench: study adaptation: %s: %s\n", row.label,
                         qPrintable(f.ok ? a.error : f.error));
            return kExitFailure;
        }
        print_row(row.label, f.summary.metrics().ss_max_error_deg,
                  a.summary.metrics().ss_max_error_deg, row.target);
    }

    std::fprintf(stderr, "wearer_spread: 200 wearers, each with both controllers ...\n");
    const Spread spread = run_spread();
    if (!spread.error.isEmpty()) {
        std::fprintf(stderr, "hilbench: study adaptation: %s\n", qPrintable(spread.error));
        return kExitFailure;
    }
    print_row("wearer_spread (200 wearers): worst", quantile(spread.fixed, 1.0),
              quantile(spread.adaptive, 1.0), "<= 0.006");
    print_row("                             p95", quantile(spread.fixed, 0.95),
              quantile(spread.adaptive, 0.95), "");
    print_row("                             median", quantile(spread.fixed, 0.5),
              quantile(spread.adaptive, 0.5), "");

    // The payload: how long the error takes to return to its level before the step.
    QTemporaryDir dir;
    double recovered[2] = {NAN, NAN};
    int i = 0;
    for (const char* type : {kFixed, kAdaptive}) {
        const std::string csv = dir.filePath(QString("payload%1.csv").arg(i)).toStdString();
        const Outcome o = run_case(table6, QStringList{kPayload} + extra + QStringList{type}, csv);
        QString error;
        if (o.ok) recovered[i] = recovery(QString::fromStdString(csv), 2.0, kPayloadAt, &error);
        if (!o.ok || !error.isEmpty()) {
            std::fprintf(stderr, "hilbench: study adaptation: payload: %s\n",
                         qPrintable(o.ok ? error : o.error));
            return kExitFailure;
        }
        ++i;
    }
    auto seconds = [](double s) {
        return std::isnan(s) ? QString("not by the end") : QString::asprintf("%.3f s", s);
    };
    std::printf("%-44s %10s %10s   %s\n", "2 kg payload at 2.5 s: back within 1.1x",
                qPrintable(seconds(recovered[0])), qPrintable(seconds(recovered[1])),
                "recovers within 1 s");

    // Excitation: a step reference leaves θ̇_d = θ̈_d = 0 but at the step, so the estimates whose
    // regressors they are cannot learn; the summary says which did not move.
    const Outcome step = run_case(table6, kHeavy + extra + QStringList{kAdaptive, kStep});
    if (!step.ok || !step.summary.adaptation) {
        std::fprintf(stderr, "hilbench: study adaptation: step: %s\n", qPrintable(step.error));
        return kExitFailure;
    }
    QStringList still;
    const QJsonObject moved =
        QJsonDocument::fromJson(QByteArray::fromStdString(*step.summary.adaptation)).object();
    for (auto it = moved.begin(); it != moved.end(); ++it)
        if (!it.value().toObject()["moved"].toBool()) still << it.key();
    std::printf("%-44s %s\n", "heavy case, 10 deg step at 0.5 s: not excited",
                qPrintable(still.join(", ")));

    // What the estimates learnt: 10 s of the heavy case, against the plant's values.
    const Outcome heavy =
        run_case(table6, kHeavy + extra + QStringList{kAdaptive, "simulation.duration_s=10"});
    if (!heavy.ok) {
        std::fprintf(stderr, "hilbench: study adaptation: heavy 10 s: %s\n",
                     qPrintable(heavy.error));
        return kExitFailure;
    }
    std::printf(
        "\nEstimates after 10 s of the heavy case (plant: m 16 kg, F_N mu_v 20 N.m, F_N "
        "mu_c 40 N.m.s/rad,\nthe gravity torque's error -21.9 N.m; controller model m 6.4, "
        "F_N 10):\n%s\n",
        heavy.summary.adaptation ? heavy.summary.adaptation->c_str() : "(none)");
    std::printf("\nCases (--set lines, then %s or %s):\n", kFixed, kAdaptive);
    for (const Row& row : rows)
        std::printf("  %-40s %s %s\n", row.label, qPrintable(row.preset),
                    qPrintable(row.sets.join("  ")));
    std::printf("  %-40s :/sweeps/wearer_spread.json (hilbench sweep)\n", "wearer_spread");
    std::printf("  %-40s %s %s\n", "payload", qPrintable(table6), qPrintable(kPayload));
    std::printf("  %-40s %s %s  %s\n", "step", qPrintable(table6), qPrintable(kHeavy.join("  ")),
                qPrintable(kStep));
    std::fflush(stdout);
    return kExitOk;
}

}  // namespace hil::app
