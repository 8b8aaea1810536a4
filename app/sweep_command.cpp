// `hilbench sweep SPEC.json [--jobs N] [--shard I/N] [--out RESULTS.csv] [--progress] [--check]`
#include <unistd.h>

#include <QFileInfo>
#include <cstdio>
#include <mutex>

#include "cli_args.h"
#include "commands.h"
#include "config_json.h"
#include "rt_worker/monotonic_clock.h"
#include "stop_signals.h"
#include "sweep_args.h"
#include "sweep_pool.h"
#include "sweep_results.h"
#include "sweep_run.h"

namespace hil::app {

namespace {

// The points' outcomes so far, counted from the workers' on_result.
struct Counts {
    std::mutex mutex;
    std::size_t done = 0, ok = 0, non_finite = 0, other = 0;
    double loop_s = 0.0;

    void count(const PointResult& result) {
        const std::lock_guard lock(mutex);
        ++done;
        loop_s += result.loop_wall_s;
        if (result.status == "ok")
            ++ok;
        else if (result.status == "non_finite")
            ++non_finite;
        else
            ++other;
    }
    std::size_t done_so_far() {
        const std::lock_guard lock(mutex);
        return done;
    }
};

// --check: every point's config was checked; nothing runs. The rate is the check's own.
void print_check(const SweepSpec& spec, const SweepPlan& plan, const SweepCheck& check) {
    std::printf(
        "{\"status\":\"ok\",\"points\":%llu,\"shard_points\":%llu,\"checked\":%llu,"
        "\"check_time_s\":%.6g,\"points_per_s\":%.6g,\"spec_hash\":\"%s\"}\n",
        static_cast<unsigned long long>(spec.points()),
        static_cast<unsigned long long>(plan.size()),
        static_cast<unsigned long long>(check.checked), check.seconds,
        check.seconds > 0 ? double(check.checked) / check.seconds : 0.0, qPrintable(spec.hash));
}

// The results file's preamble: the spec it comes from, the grid and shard, and the columns
// (index, the varied keys, status, then the summary's metrics).
ResultsTable preamble(const SweepSpec& spec, const Shard& shard,
                      const std::vector<std::string>& metrics) {
    ResultsTable preamble;
    preamble.spec_hash = spec.hash;
    preamble.points = spec.points();
    for (const SweepAxis& axis : spec.grid) preamble.grid.append(axis.key);
    preamble.grid_known = true;
    if (!shard.whole()) preamble.shard = QString("%1/%2").arg(shard.index).arg(shard.count);
    preamble.columns = QStringList{"index"} + spec.varied_keys() + QStringList{"status"};
    for (const std::string& m : metrics) preamble.columns.append(QString::fromStdString(m));
    return preamble;
}

// The progress line on stderr while the points run (with --progress, or whenever stderr is a
// terminal): rewritten in place on a terminal, a line every 5 s into a log file.
struct ProgressLine {
    bool show = false;
    bool tty = false;
    double start = 0.0;
    std::size_t total = 0;
    double last_line = 0.0;

    void update(Counts& counts) {
        if (!show) return;
        const double t = rt::monotonic_seconds() - start;
        if (!tty && t - last_line < 5.0) return;  // a log file gets a line every 5 s
        last_line = t;
        const std::size_t done = counts.done_so_far();
        const double rate = t > 0 ? double(done) / t : 0.0;
        const double eta = rate > 0 ? double(total - done) / rate : 0.0;
        std::fprintf(stderr, "%s  %zu/%zu runs  %.1f runs/s  ETA %.0f s%s", tty ? "\r" : "", done,
                     total, rate, eta, tty ? "   " : "\n");
    }
    // A terminal's line ends once the sweep has.
    void end() const {
        if (show && tty) std::fprintf(stderr, "\n");
    }
};

// Runs the plan's points on --jobs workers until done or stopped by a signal: each result a
// row of writer, counted in counts, the progress shown as it goes.
void run_points(const SweepPlan& plan, const SweepArgs& options,
                const std::vector<std::string>& metrics, ResultsWriter& writer, Counts& counts,
                double start) {
    const bool tty = isatty(STDERR_FILENO);
    ProgressLine progress{options.progress || tty, tty, start, plan.size()};
    SweepRunOptions run;
    run.jobs = options.jobs;
    run.stop = &stop_signal_received();
    run.on_result = [&](std::size_t k, const PointResult& result) {
        const std::uint64_t index = plan.index(k);
        writer.add(k, result_row(index, point_values(*plan.spec, index), result, metrics));
        counts.count(result);
    };
    run.monitor = [&] { progress.update(counts); };
    run_sweep(plan, run);
    progress.end();
}

// The sweep's JSON summary line: on stdout when the rows go to --out, else on stderr.
void print_summary(const SweepArgs& options, const SweepSpec& spec, std::size_t total,
                   const Counts& counts, double wall, bool interrupted, bool written,
                   std::uint64_t rows_on_disk) {
    std::FILE* summary_out = options.out.isEmpty() ? stderr : stdout;
    std::fprintf(
        summary_out,
        "{\"status\":\"%s\",\"points\":%llu,\"shard\":\"%llu/%llu\",\"shard_points\":%zu,"
        "\"done\":%zu,\"ok\":%zu,\"non_finite\":%zu,\"failed\":%zu,\"jobs\":%d,"
        "\"rows_written\":%llu,\"wall_time_s\":%.6g,\"runs_per_s\":%.6g,\"loop_time_s\":%.6g}\n",
        interrupted ? "interrupted"
        : written   ? "ok"
                    : "write_failed",
        static_cast<unsigned long long>(spec.points()),
        static_cast<unsigned long long>(options.shard.index),
        static_cast<unsigned long long>(options.shard.count), total, counts.done, counts.ok,
        counts.non_finite, counts.other, options.jobs,
        static_cast<unsigned long long>(rows_on_disk), wall,
        wall > 0 ? double(counts.done) / wall : 0.0, counts.loop_s);
    std::fflush(summary_out);
}

// The exit status of a sweep that has ended, and why it failed where it did: the results
// could not be written (error), or a signal stopped it before every point ran.
int ending(const SweepArgs& options, std::size_t total, const Counts& counts, bool interrupted,
           bool written, const QString& error) {
    if (!written) {
        error_line(error);
        return kExitFailure;
    }
    if (interrupted) {
        error_line(QString("interrupted: %1 of %2 points ran; their rows are kept in %3")
                       .arg(counts.done)
                       .arg(total)
                       .arg(options.out.isEmpty() ? QString("the output") : options.out));
        return kExitFailure;
    }
    return kExitOk;
}

// The metrics' columns: those of the shard's first point's config (every point has the same
// controller table, so the same columns).
std::vector<std::string> metric_columns(const SweepPlan& plan) {
    QStringList errors;
    const auto first =
        plan.size() ? point_config(*plan.spec, plan.index(0), &errors) : std::nullopt;
    return summary_metric_names(first ? *first : RunConfig{});
}

}  // namespace

int sweep_command(const QStringList& args) {
    install_stop_signals();  // a long check stops on SIGINT/SIGTERM too
    const auto options = parse_sweep_args(args);
    if (!options) return kExitBadInput;
    QStringList errors;
    const auto spec = read_sweep_spec(options->spec_path, &errors);
    SweepCheck check;
    const auto plan = spec ? plan_sweep(*spec, options->shard, options->jobs,
                                        &stop_signal_received(), &errors, &check)
                           : std::nullopt;
    if (check.interrupted) {
        error_line(QString("interrupted while checking: %1 of %2 points checked, nothing run")
                       .arg(check.checked)
                       .arg(spec->points()));
        return kExitFailure;
    }
    if (!plan) {
        for (const QString& line : errors) error_line(line);
        return kExitBadInput;
    }
    if (options->check) {
        print_check(*spec, *plan, check);
        return kExitOk;
    }
    const std::vector<std::string> metrics = metric_columns(*plan);
    QString error;
    ResultsWriter writer;
    if (!writer.open(options->out, preamble(*spec, options->shard, metrics), &error)) {
        error_line("--out " + error);
        return writer.path_refused() ? kExitBadInput : kExitFailure;
    }
    Counts counts;
    const std::size_t total = plan->size();
    const double start = rt::monotonic_seconds();
    run_points(*plan, *options, metrics, writer, counts, start);
    const bool written = writer.finish(&error);
    const double wall = rt::monotonic_seconds() - start;
    const bool interrupted = counts.done < total;
    print_summary(*options, *spec, total, counts, wall, interrupted, written,
                  writer.rows_on_disk());
    return ending(*options, total, counts, interrupted, written, error);
}

}  // namespace hil::app
