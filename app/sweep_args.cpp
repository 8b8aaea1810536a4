#include "sweep_args.h"

#include <QRegularExpression>
#include <cstdio>

#include "cli_args.h"
#include "sweep_pool.h"

namespace hil::app {

namespace {

std::optional<std::uint64_t> whole(const QString& text, std::uint64_t max) {
    static const QRegularExpression digits(QRegularExpression::anchoredPattern("[0-9]{1,9}"));
    if (!digits.match(text).hasMatch()) return std::nullopt;
    const std::uint64_t v = text.toULongLong();
    if (v > max) return std::nullopt;
    return v;
}

// The shard Slurm's array job gives this task, if any.
std::optional<Shard> slurm_shard(bool* bad) {
    const QByteArray id = qgetenv("SLURM_ARRAY_TASK_ID");
    const QByteArray count = qgetenv("SLURM_ARRAY_TASK_COUNT");
    if (id.isEmpty() && count.isEmpty()) return std::nullopt;
    if (id.isEmpty() != count.isEmpty()) {  // half an array job: which shard is this?
        error_line(QString("SLURM_ARRAY_TASK_ID=%1, SLURM_ARRAY_TASK_COUNT=%2: both or neither "
                           "must be set (Slurm sets both for an array job; else give --shard I/N)")
                       .arg(QString::fromLatin1(id.isEmpty() ? "unset" : id),
                            QString::fromLatin1(count.isEmpty() ? "unset" : count)));
        *bad = true;
        return std::nullopt;
    }
    const QByteArray min_text = qgetenv("SLURM_ARRAY_TASK_MIN");
    const auto i = whole(QString::fromLatin1(id), 1000000);
    const auto n = whole(QString::fromLatin1(count), 1000000);
    const auto min = min_text.isEmpty() ? std::optional<std::uint64_t>(0)
                                        : whole(QString::fromLatin1(min_text), 1000000);
    if (!i || !n || !min || *n == 0 || *i < *min || *i - *min >= *n) {
        error_line(QString("SLURM_ARRAY_TASK_ID=%1, SLURM_ARRAY_TASK_COUNT=%2, "
                           "SLURM_ARRAY_TASK_MIN=%3: expected MIN <= ID < MIN + COUNT, COUNT >= 1 "
                           "(use --array=0-N-1 and no step)")
                       .arg(QString::fromLatin1(id), QString::fromLatin1(count),
                            QString::fromLatin1(min_text.isEmpty() ? "unset" : min_text)));
        *bad = true;
        return std::nullopt;
    }
    return Shard{*i - *min, *n};
}

}  // namespace

std::optional<int> parse_jobs(const QString& text) {
    if (text == "all") return all_cores();
    const auto v = whole(text, 1024);
    if (!v || *v < 1) return std::nullopt;
    return static_cast<int>(*v);
}

std::optional<int> jobs_arg(const QString& text) {
    const auto jobs = parse_jobs(text);
    if (!jobs) error_line("--jobs " + text + ": expected a whole number in [1, 1024] or all");
    return jobs;
}

std::optional<Shard> parse_shard(const QString& text) {
    const QStringList parts = text.split('/');
    if (parts.size() != 2) return std::nullopt;
    const auto i = whole(parts[0], 1000000);
    const auto n = whole(parts[1], 1000000);
    if (!i || !n || *n < 1 || *i >= *n) return std::nullopt;
    return Shard{*i, *n};
}

std::optional<SweepArgs> parse_sweep_args(const QStringList& args) {
    SweepArgs out;
    std::optional<int> jobs;
    std::optional<Shard> shard;
    for (int i = 0; i < args.size(); ++i) {
        const QString& arg = args[i];
        auto value = [&](const char* option) -> std::optional<QString> {
            if (i + 1 >= args.size()) {
                error_line(QString("%1 needs a value").arg(option));
                return std::nullopt;
            }
            return args[++i];
        };
        if (arg == "--jobs") {
            const auto text = value("--jobs");
            if (!text) return std::nullopt;
            jobs = jobs_arg(*text);
            if (!jobs) return std::nullopt;
        } else if (arg == "--shard") {
            const auto text = value("--shard");
            if (!text) return std::nullopt;
            shard = parse_shard(*text);
            if (!shard) {
                error_line("--shard " + *text +
                           ": expected I/N with whole numbers 0 <= I < N <= 1000000");
                return std::nullopt;
            }
        } else if (arg == "--out") {
            const auto text = value("--out");
            if (!text) return std::nullopt;
            if (text->isEmpty()) {
                error_line("--out needs a file name, got an empty one");
                return std::nullopt;
            }
            out.out = *text;
        } else if (arg == "--progress") {
            out.progress = true;
        } else if (arg == "--check") {
            out.check = true;
        } else if (arg.startsWith('-')) {
            error_line(
                "unknown option " + arg +
                " for sweep (allowed: --jobs N|all, --shard I/N, --out FILE, --progress, --check)");
            return std::nullopt;
        } else if (out.spec_path.isEmpty()) {
            out.spec_path = arg;
        } else {
            error_line("only one SPEC file may be given; got " + out.spec_path + " and " + arg);
            return std::nullopt;
        }
    }
    if (out.spec_path.isEmpty()) {
        error_line("sweep needs a SPEC.json (see resources/sweeps/)");
        return std::nullopt;
    }
    if (!shard) {
        bool bad = false;
        shard = slurm_shard(&bad);
        if (bad) return std::nullopt;
    }
    out.shard = shard.value_or(Shard{});
    if (!jobs && qEnvironmentVariableIsSet("SLURM_CPUS_PER_TASK")) {
        const QString cpus = qEnvironmentVariable("SLURM_CPUS_PER_TASK");
        const auto v = whole(cpus, 1024);
        if (!v || *v < 1) {
            error_line("SLURM_CPUS_PER_TASK=" + cpus +
                       ": expected a whole number in [1, 1024] (or give --jobs N)");
            return std::nullopt;
        }
        jobs = static_cast<int>(*v);
    }
    out.jobs = jobs.value_or(all_cores());
    return out;
}

}  // namespace hil::app
