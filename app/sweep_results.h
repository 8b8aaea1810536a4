#pragma once

#include <QString>
#include <QStringList>
#include <atomic>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <vector>

#include "output_file.h"

namespace hil::app {

// A sweep's RESULTS.csv: comment lines "# spec_hash: H", "# points: N" (the whole sweep's
// point count), "# grid: KEY,..." (the grid axes among the varied keys, for `plot`) and, for
// one shard, "# shard: I/N"; the header `index, KEY..., status,
// METRIC...`; one row per point in index order. Fields are quoted (RFC 4180) when they hold a
// comma or a quote.
struct ResultsTable {
    QString spec_hash;
    std::uint64_t points = 0;
    QString shard;            // "I/N", empty for a whole sweep or a merge
    QStringList grid;         // the grid axes' keys; the other varied keys are Monte Carlo's
    bool grid_known = false;  // a "# grid:" line is there (if not, plot: varied keys but daq.seed)
    QStringList columns;
    std::vector<QStringList> rows;  // each as many fields as columns

    int column(const QString& name) const { return static_cast<int>(columns.indexOf(name)); }
};

QString csv_field(const QString& text);
QString csv_line(const QStringList& fields);

// Reads a results file through the one CSV reader (csv_reader.h); on a problem returns nullopt
// with *error naming the file and line. `stop`: as parse_csv.
std::optional<ResultsTable> read_results(const QString& path, QString* error,
                                         const std::atomic<bool>* stop = nullptr);
// The same on a file's bytes already read; `path` names it in messages.
std::optional<ResultsTable> parse_results(const QByteArray& bytes, const QString& path,
                                          QString* error, const std::atomic<bool>* stop = nullptr);
// The comment lines and the header of a table (its rows not included), each ending in '\n'.
QString results_preamble(const ResultsTable& table);
// Writes a whole table at once (through a temporary file renamed into place). Returns the exit
// status: 0, 1 (writing failed) or 2 (the path is refused), with *error in words.
int write_results(const ResultsTable& table, const QString& path, QString* error);

// Streams rows as points finish (from any thread) in index order: a row is written as soon as
// every row before it is, so a file cut short holds a prefix; finish() writes the rest (rows
// after a point that never ran, e.g. after SIGINT) still in index order.
class ResultsWriter {
  public:
    // path empty: stdout. False (with *error) if the file cannot be created or the preamble
    // cannot be written.
    bool open(const QString& path, const ResultsTable& preamble, QString* error);
    void add(std::size_t position, const QStringList& row);  // position in the shard's order
    bool finish(QString* error);
    // Rows whose bytes the kernel took (after finish(): all of them, unless it failed).
    std::uint64_t rows_on_disk() const {
        const std::uint64_t records = file_.records_on_disk();  // the preamble is the first
        return records > 0 ? records - 1 : 0;
    }
    bool path_refused() const { return file_.path_refused(); }

  private:
    void write(const QStringList& row);

    std::mutex mutex_;
    OutputFile file_;
    std::size_t next_ = 0;
    std::map<std::size_t, QStringList> waiting_;
};

}  // namespace hil::app
