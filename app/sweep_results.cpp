#include "sweep_results.h"

#include "csv_reader.h"
#include "exit_status.h"
#include "input_file.h"
#include "json_strict.h"

namespace hil::app {

QString csv_field(const QString& text) {
    QString field = text;
    // The reader refuses control characters; a message may carry one (a newline, a tab).
    for (qsizetype at; (at = control_character_at(field)) >= 0;) field[at] = ' ';
    if (!field.contains(',') && !field.contains('"')) return field;
    field.replace('"', "\"\"");
    return '"' + field + '"';
}

QString csv_line(const QStringList& fields) {
    QStringList out;
    out.reserve(fields.size());
    for (const QString& f : fields) out.append(csv_field(f));
    return out.join(',');
}

namespace {

// The table a results file's CSV holds: its comment lines, the header, the rows.
std::optional<ResultsTable> results_from(const std::optional<CsvText>& csv, const QString& path,
                                         QString* error) {
    if (!csv) return std::nullopt;
    ResultsTable table;
    for (const QString& body : csv->comments) {
        if (body.startsWith("spec_hash:")) table.spec_hash = body.mid(10).trimmed();
        if (body.startsWith("shard:")) table.shard = body.mid(6).trimmed();
        if (body.startsWith("grid:")) {
            table.grid = body.mid(5).trimmed().split(',', Qt::SkipEmptyParts);
            table.grid_known = true;
        }
        if (body.startsWith("points:")) {
            bool ok = false;
            table.points = body.mid(7).trimmed().toULongLong(&ok);
            if (!ok) {
                *error = path + ": \"# " + body + "\" is not a point count";
                return std::nullopt;
            }
        }
    }
    for (const CsvRow& row : csv->rows) {
        if (table.columns.isEmpty()) {
            table.columns = row.fields;
            continue;
        }
        if (row.fields.size() != table.columns.size()) {
            *error = QString("%1:%2: %3 fields, the header has %4")
                         .arg(path)
                         .arg(row.line)
                         .arg(row.fields.size())
                         .arg(table.columns.size());
            return std::nullopt;
        }
        table.rows.push_back(row.fields);
    }
    if (table.columns.isEmpty() || table.columns.first() != "index") {
        *error = path + ": not a sweep results file (no header starting with \"index\")";
        return std::nullopt;
    }
    return table;
}

}  // namespace

std::optional<ResultsTable> read_results(const QString& path, QString* error,
                                         const std::atomic<bool>* stop) {
    return results_from(read_csv_file(path, kMaxResultsBytes, error, stop), path, error);
}

std::optional<ResultsTable> parse_results(const QByteArray& bytes, const QString& path,
                                          QString* error, const std::atomic<bool>* stop) {
    return results_from(parse_csv(bytes, path, error, stop), path, error);
}

QString results_preamble(const ResultsTable& table) {
    QString text =
        "# spec_hash: " + table.spec_hash + "\n# points: " + QString::number(table.points) + "\n";
    if (table.grid_known) text += "# grid: " + table.grid.join(',') + "\n";
    if (!table.shard.isEmpty()) text += "# shard: " + table.shard + "\n";
    return text + csv_line(table.columns) + "\n";
}

int write_results(const ResultsTable& table, const QString& path, QString* error) {
    OutputFile file;
    if (file.open(path, OutputFile::Mode::Whole)) {
        file.write(results_preamble(table).toUtf8());
        for (const QStringList& row : table.rows) file.write((csv_line(row) + "\n").toUtf8());
        if (file.commit()) return kExitOk;
    }
    *error = file.error();
    return file.path_refused() ? kExitBadInput : kExitFailure;
}

bool ResultsWriter::open(const QString& path, const ResultsTable& preamble, QString* error) {
    if (!file_.open(path, OutputFile::Mode::Stream) ||
        !file_.write(results_preamble(preamble).toUtf8())) {
        *error = file_.error();
        return false;
    }
    file_.end_record();
    if (!file_.flush()) {
        *error = file_.error();
        return false;
    }
    return true;
}

void ResultsWriter::write(const QStringList& row) {
    const QByteArray text = (csv_line(row) + "\n").toUtf8();
    if (file_.write(text)) file_.end_record();
}

void ResultsWriter::add(std::size_t position, const QStringList& row) {
    const std::lock_guard lock(mutex_);
    waiting_.emplace(position, row);
    bool wrote = false;
    for (auto it = waiting_.begin(); it != waiting_.end() && it->first == next_;
         it = waiting_.erase(it), ++next_) {
        write(it->second);
        wrote = true;
    }
    if (wrote) file_.flush();
}

bool ResultsWriter::finish(QString* error) {
    const std::lock_guard lock(mutex_);
    for (const auto& [position, row] : waiting_) write(row);
    waiting_.clear();
    if (!file_.commit()) {
        *error = file_.error() + QString(", %1 whole rows").arg(rows_on_disk());
        return false;
    }
    return true;
}

}  // namespace hil::app
