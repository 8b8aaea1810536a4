// `hilbench merge OUT.csv SHARD.csv...`: the shards of one sweep into one file in index order.
#include <QRegularExpression>
#include <cstdio>
#include <optional>
#include <vector>

#include "cli_args.h"
#include "commands.h"
#include "stop_signals.h"
#include "sweep_results.h"

namespace hil::app {

namespace {

QString first_few(const std::vector<std::uint64_t>& indexes) {
    QStringList shown;
    for (std::size_t k = 0; k < indexes.size() && k < 10; ++k)
        shown.append(QString::number(indexes[k]));
    return shown.join(", ") + (indexes.size() > 10 ? ", ..." : "");
}

// Merge takes no option and needs OUT.csv and a shard at least; false after saying which.
bool check_args(const QStringList& args) {
    for (const QString& arg : args) {
        if (arg.startsWith('-')) {
            error_line("unknown option " + arg + " for merge (usage: merge OUT.csv SHARD.csv...)");
            return false;
        }
    }
    if (args.size() < 2) {
        error_line("merge needs OUT.csv and at least one SHARD.csv");
        return false;
    }
    return true;
}

// The shards, read in the order given, or nullopt after saying why: a file that is no sweep's
// results, or one whose spec hash, columns or point count differ from the first's.
std::optional<std::vector<ResultsTable>> read_shards(const QStringList& paths) {
    std::vector<ResultsTable> shards;
    for (const QString& path : paths) {
        QString error;
        auto table = read_results(path, &error, &stop_signal_received());
        if (!table) {
            error_line(error);
            return std::nullopt;
        }
        if (table->spec_hash.isEmpty()) {
            error_line(path + ": no \"# spec_hash:\" line; not written by hilbench sweep");
            return std::nullopt;
        }
        if (!shards.empty()) {
            const ResultsTable& first = shards.front();
            if (table->spec_hash != first.spec_hash) {
                error_line(path + ": spec_hash " + table->spec_hash + " differs from " +
                           paths.first() + "'s " + first.spec_hash +
                           ": the shards come from different "
                           "SPECs (or base configs)");
                return std::nullopt;
            }
            if (table->columns != first.columns || table->points != first.points) {
                error_line(path + ": its columns or point count differ from " + paths.first() +
                           "'s");
                return std::nullopt;
            }
        }
        shards.push_back(std::move(*table));
    }
    return shards;
}

// What the merged file says of the sweep: the first shard's spec hash, points, grid, columns
// (no shard line: the merge is the whole sweep).
ResultsTable merged_preamble(const ResultsTable& first) {
    return {.spec_hash = first.spec_hash,
            .points = first.points,
            .shard = {},
            .grid = first.grid,
            .grid_known = first.grid_known,
            .columns = first.columns,
            .rows = {}};
}

// Every index's row from the shards (paths[s] is shards[s]'s file), and what is wrong with
// them: an index out of [0, points), one in two places, indexes no shard has.
struct RowsByIndex {
    std::vector<const QStringList*> rows;  // points of them, null where no shard has the index
    QStringList problems;
};

RowsByIndex rows_by_index(const std::vector<ResultsTable>& shards, const QStringList& paths,
                          std::uint64_t points) {
    static const QRegularExpression digits(QRegularExpression::anchoredPattern("[0-9]{1,12}"));
    RowsByIndex by_index;
    by_index.rows.assign(points, nullptr);
    std::vector<QString> source(points, QString());  // the file each index's row came from
    for (std::size_t s = 0; s < shards.size(); ++s) {
        const QString& path = paths[static_cast<qsizetype>(s)];
        for (const QStringList& row : shards[s].rows) {
            const bool ok = digits.match(row[0]).hasMatch();
            const std::uint64_t i = ok ? row[0].toULongLong() : 0;
            if (!ok || i >= points) {
                by_index.problems.append(path + ": index \"" + row[0] + "\" is not in [0, " +
                                         QString::number(points) + ")");
            } else if (by_index.rows[i]) {
                by_index.problems.append(path + ": index " + row[0] + " is also in " + source[i]);
            } else {
                by_index.rows[i] = &row;
                source[i] = path;
            }
        }
    }
    std::vector<std::uint64_t> missing;
    for (std::uint64_t i = 0; i < points; ++i) {
        if (!by_index.rows[i]) missing.push_back(i);
    }
    if (!missing.empty()) {
        by_index.problems.append(
            QString("%1 of %2 indexes missing: %3 (a shard not given, or cut short)")
                .arg(missing.size())
                .arg(points)
                .arg(first_few(missing)));
    }
    return by_index;
}

// The first 20 problems, then that the output was not written.
void say_problems(const QStringList& problems, const QString& out_path) {
    for (qsizetype k = 0; k < problems.size() && k < 20; ++k) error_line(problems[k]);
    error_line("nothing written to " + out_path);
}

}  // namespace

int merge_command(const QStringList& args) {
    install_stop_signals();  // a SIGTERM while reading large shards ends it with nothing written
    if (!check_args(args)) return kExitBadInput;
    const QString out_path = args.first();
    const QStringList paths = args.mid(1);
    const auto shards = read_shards(paths);
    if (stop_signal_received()) {
        error_line("interrupted while reading the shards: nothing written to " + out_path);
        return kExitFailure;
    }
    if (!shards) return kExitBadInput;
    ResultsTable merged = merged_preamble(shards->front());
    const RowsByIndex by_index = rows_by_index(*shards, paths, merged.points);
    if (!by_index.problems.isEmpty()) {
        say_problems(by_index.problems, out_path);
        return kExitBadInput;
    }
    merged.rows.reserve(merged.points);
    for (const QStringList* row : by_index.rows) merged.rows.push_back(*row);
    QString error;
    if (const int status = write_results(merged, out_path, &error); status != kExitOk) {
        error_line(error + ": the merged results were not written");
        return status;
    }
    std::printf("{\"status\":\"ok\",\"rows\":%llu,\"shards\":%zu,\"out\":\"%s\"}\n",
                static_cast<unsigned long long>(merged.points), shards->size(),
                qPrintable(out_path));
    return kExitOk;
}

}  // namespace hil::app
