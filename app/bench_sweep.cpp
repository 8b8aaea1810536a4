// `hilbench bench --sweep [--runs N]`: the sweep engine's speed on 5 s Table 6 runs.
#include <sys/resource.h>

#include <QFile>
#include <algorithm>
#include <cstdio>
#include <mutex>

#include "cli_args.h"
#include "commands.h"
#include "config_json.h"
#include "core/simulation.h"
#include "rt_worker/monotonic_clock.h"
#include "summary_columns.h"
#include "sweep_pool.h"
#include "sweep_results.h"
#include "sweep_run.h"

namespace hil::app {

namespace {

double cpu_seconds() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
           1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

struct Timing {
    double wall_s = 0.0;
    double cpu_s = 0.0;
    double loop_s = 0.0;  // the engines' own wall time, summed
    std::size_t ok = 0;
};

// The sweep as the command runs it: the pool, run_point, rows through the ResultsWriter.
Timing time_sweep(const SweepSpec& spec, const SweepPlan& plan, int jobs) {
    ResultsTable preamble;
    preamble.spec_hash = spec.hash;
    preamble.points = spec.points();
    QStringList errors;
    const std::vector<std::string> metrics =
        summary_metric_names(*point_config(spec, plan.index(0), &errors));
    preamble.columns = QStringList{"index"} + spec.varied_keys() + QStringList{"status"};
    for (const std::string& m : metrics) preamble.columns.append(QString::fromStdString(m));
    ResultsWriter writer;
    QString error;
    writer.open("/dev/null", preamble, &error);
    Timing t;
    std::mutex mutex;
    SweepRunOptions options;
    options.jobs = jobs;
    options.on_result = [&](std::size_t k, const PointResult& r) {
        writer.add(k, result_row(plan.index(k), point_values(spec, plan.index(k)), r, metrics));
        const std::lock_guard lock(mutex);
        t.loop_s += r.loop_wall_s;
        if (r.status == "ok") ++t.ok;
    };
    const double cpu0 = cpu_seconds();
    const double start = rt::monotonic_seconds();
    run_sweep(plan, options);
    t.wall_s = rt::monotonic_seconds() - start;
    t.cpu_s = cpu_seconds() - cpu0;
    writer.finish(&error);
    return t;
}

// The bare loop of one run: Simulation::run_period for every period, no engine, no thread.
double bare_loop_seconds(const RunConfig& config) {
    double best = 1e300;
    for (int r = 0; r < 5; ++r) {
        Simulation simulation(make_setup(config));
        Sample sample;
        const double start = rt::monotonic_seconds();
        for (unsigned long long k = 0; k < period_count(config); ++k) simulation.run_period(sample);
        best = std::min(best, rt::monotonic_seconds() - start);
    }
    return best;
}

QString load_average() {
    QFile file("/proc/loadavg");
    if (!file.open(QIODevice::ReadOnly)) return "unknown";
    return QString::fromLatin1(file.readAll()).section(' ', 0, 2);
}

}  // namespace

int bench_sweep(const QStringList& args) {
    long runs = 1000;
    for (int i = 0; i < args.size(); ++i) {
        bool ok = false;
        if (args[i] == "--runs" && i + 1 < args.size()) runs = args[++i].toLong(&ok);
        if (!ok || runs < 2 || runs > 1000000) {
            std::fprintf(stderr,
                         "hilbench: bench --sweep takes --runs N with N in [2, 1000000]; got %s\n",
                         qPrintable(args.mid(i).join(' ')));
            return kExitBadInput;
        }
    }
    // N identical Table 6 runs of 5 s: the grid varies only the description.
    SweepSpec spec;
    spec.path = "bench";
    spec.base_path = preset_path("paper_backstepping_2");
    SweepAxis axis{"description", {}};
    for (long k = 0; k < runs; ++k) axis.values.append(QString("bench run %1").arg(k));
    spec.grid.append(axis);
    spec.grid_count = spec.point_count = static_cast<std::uint64_t>(runs);
    spec.hash = "bench";
    QStringList errors;
    auto base = ConfigTemplate::load(spec.base_path, &errors);
    if (base) spec.base = std::move(*base);
    const auto plan =
        base ? plan_sweep(spec, Shard{}, all_cores(), nullptr, &errors) : std::nullopt;
    if (!plan) {
        for (const QString& e : errors) error_line(e);
        return kExitFailure;
    }
    const int cores = all_cores();
    std::printf("Sweep engine, %ld Table 6 runs of 5 s (5000 periods each), %d CPUs, load %s\n\n",
                runs, cores, qPrintable(load_average()));
    std::printf("%-10s %10s %10s %10s %12s\n", "jobs", "wall s", "runs/s", "CPU s", "ok runs");
    const Timing one = time_sweep(spec, *plan, 1);
    std::printf("%-10d %10.2f %10.1f %10.2f %12zu\n", 1, one.wall_s, double(runs) / one.wall_s,
                one.cpu_s, one.ok);
    const Timing all = time_sweep(spec, *plan, cores);
    std::printf("%-10s %10.2f %10.1f %10.2f %12zu\n", qPrintable(QString("all (%1)").arg(cores)),
                all.wall_s, double(runs) / all.wall_s, all.cpu_s, all.ok);
    const double speedup = one.wall_s / all.wall_s;
    const double loop = one.loop_s / double(runs);
    const double per_run = one.wall_s / double(runs);
    const double bare = bare_loop_seconds(*point_config(spec, 0, &errors));
    std::printf("\nspeed-up jobs all / jobs 1: %.2fx (target >= 1.7x on 2 cores: %s)\n", speedup,
                cores < 2        ? "n/a, one CPU"
                : speedup >= 1.7 ? "met"
                                 : "NOT met");
    std::printf(
        "per run with --jobs 1: %.2f ms; the engine's own loop time %.2f ms: overhead %.1f%% "
        "(target <= 10%%: %s)\n",
        1e3 * per_run, 1e3 * loop, 100.0 * (per_run - loop) / loop,
        (per_run - loop) / loop <= 0.10 ? "met" : "NOT met");
    std::printf(
        "  against the bare Simulation::run_period loop (%.2f ms, best of 5, no engine thread): "
        "%.1f%%\n",
        1e3 * bare, 100.0 * (per_run - bare) / bare);
    const double thousand = all.wall_s * 1000.0 / double(runs);
    std::printf("1000 runs with --jobs all: %.1f s%s (target < 60 s: %s)\n", thousand,
                runs == 1000 ? "" : " (scaled)", thousand < 60.0 ? "met" : "NOT met");
    return kExitOk;
}

}  // namespace hil::app
