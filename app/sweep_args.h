#pragma once

#include <QString>
#include <QStringList>
#include <optional>

#include "sweep_run.h"

namespace hil::app {

struct SweepArgs {
    QString spec_path;
    int jobs = 1;
    Shard shard;
    QString out;  // empty: stdout
    bool progress = false;
    bool check = false;  // validate every point, run nothing
};

// `sweep`'s options. Without --shard, SLURM_ARRAY_TASK_ID / SLURM_ARRAY_TASK_COUNT (offset by
// SLURM_ARRAY_TASK_MIN) pick the shard when set; --jobs defaults to SLURM_CPUS_PER_TASK under
// Slurm, else to every core this process may run on. Prints each problem (naming the option
// or variable, the value and what is allowed) to stderr and returns nullopt.
std::optional<SweepArgs> parse_sweep_args(const QStringList& args);

// "all" or a whole number in [1, 1024].
std::optional<int> parse_jobs(const QString& text);
// The same for the value of a --jobs option: nullopt after saying what is wrong.
std::optional<int> jobs_arg(const QString& text);
// "I/N" with 0 <= I < N <= 1000000.
std::optional<Shard> parse_shard(const QString& text);

}  // namespace hil::app
