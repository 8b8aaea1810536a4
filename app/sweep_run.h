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

// The points of one shard: positions k = 0 .. size()-1 are the spec's points
// shard.index + k·shard.count. Their configs are built when a worker needs them (point_config),
// so a sweep holds one config per worker, not one per point.
struct SweepPlan {
    const SweepSpec* spec = nullptr;
    Shard shard;
    std::uint64_t size() const;
    std::uint64_t index(std::uint64_t k) const { return shard.index + k * shard.count; }
};

// What checking every point took: how many were checked, and the time, for --check's rate.
struct SweepCheck {
    std::uint64_t checked = 0;
    double seconds = 0.0;
    bool interrupted = false;  // *stop was set before every point was checked
};

// Checks the config of every point of the sweep, exactly as `--batch --set` would read it
// (every shard checks every point, so a bad point stops them all alike before any run), on
// `jobs` threads, one config per thread at a time: memory does not grow with the points.
// Stops at 20 problems (one bad axis value repeats at many points) or once *stop is set.
// On a problem returns nullopt with errors naming the spec, the point and the key.
std::optional<SweepPlan> plan_sweep(const SweepSpec& spec, Shard shard, int jobs,
                                    const std::atomic<bool>* stop, QStringList* errors,
                                    SweepCheck* check = nullptr);

// One point's outcome: the `--batch` summary's fields; status "failed" (with a message) if
// the run could not even start.
struct PointResult {
    std::string status;
    std::vector<Field> fields;
    double loop_wall_s = 0.0;  // the engine's own wall time for the run
};

// Runs one config the way `--batch` does (run_batch, free-running, no CSV). Never throws.
PointResult run_point(const RunConfig& config);
// Runs position k of the plan: its config built, then run_point. Never throws.
PointResult run_plan_point(const SweepPlan& plan, std::uint64_t k);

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
