#pragma once

#include <QString>
#include <QStringList>
#include <atomic>
#include <optional>
#include <vector>

namespace hil::app {

// One column a reader asks for: the name it knows it by, and how the file may call it.
struct RecordingColumn {
    QString name;          // the project's CSV name, e.g. "theta_deg"
    bool required = true;  // false: absent is fine (its values then stay empty)
};

// A foreign logger's names and units: `--column NAME=THEIR_COLUMN[:SCALE]` (value = theirs ×
// SCALE).
struct ColumnMapping {
    QString name, theirs;
    double scale = 1.0;
};
// Parses "NAME=THEIR_COLUMN[:SCALE]"; nullopt with *error on a malformed text.
std::optional<ColumnMapping> parse_column_mapping(const QString& text, QString* error);

// A recording read from a run CSV (docs/csv.md) or a logger's: its t_s column checked, the asked
// columns' values in the project's units.
struct Recording {
    QString name;       // the file, for messages
    double dt_s = 0.0;  // the sample interval, (t_last − t_first)/(rows − 1)
    std::vector<double> t_s;
    std::vector<int> lines;  // each row's line in the file
    QStringList comments;
    // Per asked column, in the order asked: its values (empty when an optional column is absent).
    std::vector<std::vector<double>> values;
    std::size_t rows() const { return t_s.size(); }
};

// Reads `path` (at most kMaxRecordingBytes): a header naming the columns, then rows. t_s must be
// finite, increasing and uniform (every step within 0.1 % of the first); every asked column present
// (unless optional) and finite in every row (an optional column with an empty field is taken as
// absent only if it is empty in every row: the reduced model's p1/p2). Errors name the file, the
// line and the column; nullopt then.
std::optional<Recording> read_recording(const QString& path,
                                        const std::vector<RecordingColumn>& columns,
                                        const std::vector<ColumnMapping>& mappings, QString* error,
                                        const std::atomic<bool>* stop = nullptr);

// The first row of values[column] beyond the plant's rated current ±i_max, in words naming the
// file, the line, the column `name` and `where` i_max comes from; empty when none is.
QString current_beyond(const Recording& rec, std::size_t column, const QString& name, double i_max,
                       const QString& where);

}  // namespace hil::app
