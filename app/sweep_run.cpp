#include "sweep_run.h"

#include <algorithm>
#include <exception>
#include <map>
#include <mutex>

#include "batch_run.h"
#include "config_json.h"
#include "rt_worker/monotonic_clock.h"
#include "sweep_pool.h"

namespace hil::app {

std::uint64_t SweepPlan::size() const {
    const std::uint64_t total = spec->points();
    return shard.index < total ? (total - shard.index + shard.count - 1) / shard.count : 0;
}

std::optional<SweepPlan> plan_sweep(const SweepSpec& spec, Shard shard, int jobs,
                                    const std::atomic<bool>* stop, QStringList* errors,
                                    SweepCheck* check) {
    constexpr qsizetype kMaxProblems = 20;
    const std::uint64_t total = spec.points();
    std::mutex mutex;
    std::map<std::uint64_t, QStringList> problems;  // by point, so the lowest come first
    std::atomic<bool> enough{false};
    std::atomic<std::uint64_t> checked{0};
    // A worker takes blocks of points: one atomic step per block, not per point.
    constexpr std::uint64_t kBlock = 256;
    const std::uint64_t blocks = (total + kBlock - 1) / kBlock;
    const double start = rt::monotonic_seconds();
    run_pool(blocks, jobs, nullptr, [&](std::size_t block) {
        for (std::uint64_t i = block * kBlock; i < std::min(total, (block + 1) * kBlock); ++i) {
            if (enough.load(std::memory_order_relaxed) ||
                (stop && stop->load(std::memory_order_relaxed)))
                return;
            QStringList point_errors;
            if (!point_config(spec, i, &point_errors)) {
                const std::lock_guard lock(mutex);
                problems[i] = point_errors;
                qsizetype count = 0;
                for (const auto& [point, lines] : problems) count += lines.size();
                if (count >= kMaxProblems) enough = true;
            }
            checked.fetch_add(1, std::memory_order_relaxed);
        }
    });
    if (check) {
        check->checked = checked.load();
        check->seconds = rt::monotonic_seconds() - start;
        check->interrupted = !enough && checked.load() < total;
    }
    for (const auto& [point, lines] : problems) {
        for (const QString& line : lines)
            errors->append(spec.path + ": point " + QString::number(point) + ": " + line);
    }
    if (errors->size() > kMaxProblems) errors->erase(errors->begin() + kMaxProblems, errors->end());
    if (!errors->isEmpty() || checked.load() < total) return std::nullopt;
    return SweepPlan{&spec, shard};
}

PointResult run_point(const RunConfig& config) {
    PointResult result;
    try {
        const RunSummary summary = run_batch(config, {});
        result.fields = summary_columns(config, summary);
        result.loop_wall_s = summary.engine.wall_time_s;
        for (const Field& f : result.fields) {
            if (f.first == "status") result.status = f.second;
        }
    } catch (const std::exception& error) {
        result.status = "failed";
        result.fields = {{"status", "failed"}, {"message", error.what()}};
    } catch (...) {
        result.status = "failed";
        result.fields = {{"status", "failed"}, {"message", "unknown exception"}};
    }
    return result;
}

PointResult run_plan_point(const SweepPlan& plan, std::uint64_t k) {
    QStringList errors;
    const auto config = point_config(*plan.spec, plan.index(k), &errors);
    if (!config) {  // checked by plan_sweep: only a file changed since could do this
        PointResult result;
        result.status = "failed";
        result.fields = {{"status", "failed"}, {"message", errors.join("; ").toStdString()}};
        return result;
    }
    return run_point(*config);
}

std::size_t run_sweep(const SweepPlan& plan, const SweepRunOptions& options) {
    return run_pool(
        plan.size(), options.jobs, options.stop,
        [&](std::size_t k) {
            const PointResult result = run_plan_point(plan, k);
            if (options.on_result) options.on_result(k, result);
        },
        options.monitor);
}

QStringList result_row(std::uint64_t index, const QList<KeyValue>& values,
                       const PointResult& result, const std::vector<std::string>& metrics) {
    QStringList row{QString::number(index)};
    for (const KeyValue& kv : values) row.append(set_text(kv.second));
    row.append(QString::fromStdString(result.status));
    for (const std::string& name : metrics) {
        QString text;
        for (const Field& f : result.fields) {
            if (f.first == name) text = QString::fromStdString(f.second);
        }
        row.append(text);
    }
    return row;
}

}  // namespace hil::app
