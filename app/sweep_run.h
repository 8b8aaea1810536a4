#pragma once

#include <QStringList>
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "app/run_config.h"
#include "summary_columns.h"
#include "sweep_spec.h"

namespace hil::app {

// Points i with i ≡ index (mod count).
struct Shard {
    std::uint64_t index = 0;
    std::uint64_t count = 1;
    bool whole() const { return count == 1; }
};

// The points of one shard with their validated configs, built before the first run.
struct SweepPlan {
    std::vector<std::uint64_t> indexes;
    std::vector<RunConfig> configs;
    std::vector<QList<KeyValue>> values;  // the varied keys' values of each point
};

// Builds the config of every point of the sweep through load_config, exactly as `--batch
// --set` would (every shard checks every point, so a bad point stops them all alike before
// any run), and keeps the ones of `shard`. Errors name the spec, the point and the key.
std::optional<SweepPlan> plan_sweep(const SweepSpec& spec, Shard shard, QStringList* errors);

// One point's outcome: the `--batch` summary's fields; status "failed" (with a message) if
// the run could not even start.
struct PointResult {
    std::string status;
    std::vector<Field> fields;
    double loop_wall_s = 0.0;  // the engine's own wall time for the run
};

// Runs one config the way `--batch` does (run_batch, free-running, no CSV). Never throws.
PointResult run_point(const RunConfig& config);

struct SweepRunOptions {
    int jobs = 1;
    const std::atomic<bool>* stop = nullptr;  // no new run starts once set
    // Called from the worker thread that ran position k of the plan.
    std::function<void(std::size_t k, const PointResult& result)> on_result;
    std::function<void()> monitor;  // about four times a second, on the calling thread
};

// Runs the plan on a thread pool, each run on its own engine. Returns how many ran.
std::size_t run_sweep(const SweepPlan& plan, const SweepRunOptions& options);

// The CSV row of a point: index, the varied values, status, the metrics by name.
QStringList result_row(std::uint64_t index, const QList<KeyValue>& values,
                       const PointResult& result, const std::vector<std::string>& metrics);

}  // namespace hil::app
