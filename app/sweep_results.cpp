#include "sweep_results.h"

#include <QFile>
#include <QSaveFile>
#include <cerrno>
#include <cstring>

namespace hil::app {

QString csv_field(const QString& text) {
    if (!text.contains(',') && !text.contains('"') && !text.contains('\n')) return text;
    QString quoted = text;
    quoted.replace('"', "\"\"");
    quoted.replace('\n', ' ');
    return '"' + quoted + '"';
}

QString csv_line(const QStringList& fields) {
    QStringList out;
    out.reserve(fields.size());
    for (const QString& f : fields) out.append(csv_field(f));
    return out.join(',');
}

std::optional<QStringList> split_csv_line(const QString& line) {
    QStringList fields;
    QString field;
    bool quoted = false;
    for (qsizetype i = 0; i < line.size(); ++i) {
        const QChar c = line[i];
        if (quoted) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
                field += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                field += c;
            }
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            fields.append(field);
            field.clear();
        } else {
            field += c;
        }
    }
    if (quoted) return std::nullopt;
    fields.append(field);
    return fields;
}

std::optional<ResultsTable> read_results(const QString& path, QString* error) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
        *error = path + ": cannot read: " + file.errorString();
        return std::nullopt;
    }
    ResultsTable table;
    int line_number = 0;
    while (!file.atEnd()) {
        const QString line = QString::fromUtf8(file.readLine()).trimmed();
        ++line_number;
        if (line.isEmpty()) continue;
        const QString where = path + ":" + QString::number(line_number) + ": ";
        if (line.startsWith('#')) {
            const QString body = line.mid(1).trimmed();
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
                    *error = where + "\"" + line + "\" is not a point count";
                    return std::nullopt;
                }
            }
            continue;
        }
        const auto fields = split_csv_line(line);
        if (!fields) {
            *error = where + "a quoted field is not closed";
            return std::nullopt;
        }
        if (table.columns.isEmpty()) {
            table.columns = *fields;
            continue;
        }
        if (fields->size() != table.columns.size()) {
            *error = where + QString("%1 fields, the header has %2")
                                 .arg(fields->size())
                                 .arg(table.columns.size());
            return std::nullopt;
        }
        table.rows.push_back(*fields);
    }
    if (table.columns.isEmpty() || table.columns.first() != "index") {
        *error = path + ": not a sweep results file (no header starting with \"index\")";
        return std::nullopt;
    }
    return table;
}

QString results_preamble(const ResultsTable& table) {
    QString text =
        "# spec_hash: " + table.spec_hash + "\n# points: " + QString::number(table.points) + "\n";
    if (table.grid_known) text += "# grid: " + table.grid.join(',') + "\n";
    if (!table.shard.isEmpty()) text += "# shard: " + table.shard + "\n";
    return text + csv_line(table.columns) + "\n";
}

bool write_results(const ResultsTable& table, const QString& path, QString* error) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        *error = path + ": cannot write: " + file.errorString();
        return false;
    }
    file.write(results_preamble(table).toUtf8());
    for (const QStringList& row : table.rows) file.write((csv_line(row) + "\n").toUtf8());
    if (!file.commit()) {
        *error = path + ": writing failed: " + file.errorString();
        return false;
    }
    return true;
}

ResultsWriter::~ResultsWriter() {
    if (owns_file_ && file_) std::fclose(file_);
}

bool ResultsWriter::open(const QString& path, const ResultsTable& preamble, QString* error) {
    path_ = path.isEmpty() ? QString("stdout") : path;
    file_ = path.isEmpty() ? stdout : std::fopen(QFile::encodeName(path).constData(), "w");
    owns_file_ = !path.isEmpty();
    if (!file_) {
        *error = path + ": cannot write: " + QString::fromLocal8Bit(std::strerror(errno));
        return false;
    }
    const QByteArray text = results_preamble(preamble).toUtf8();
    failed_ = std::fwrite(text.constData(), 1, text.size(), file_) != size_t(text.size()) ||
              std::fflush(file_) != 0;
    return true;
}

void ResultsWriter::write(const QStringList& row) {
    const QByteArray text = (csv_line(row) + "\n").toUtf8();
    if (std::fwrite(text.constData(), 1, text.size(), file_) != size_t(text.size())) failed_ = true;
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
    if (wrote && std::fflush(file_) != 0) failed_ = true;
}

bool ResultsWriter::finish(QString* error) {
    const std::lock_guard lock(mutex_);
    for (const auto& [position, row] : waiting_) write(row);
    waiting_.clear();
    if (std::fflush(file_) != 0) failed_ = true;
    if (owns_file_ && std::fclose(file_) != 0) failed_ = true;
    file_ = nullptr;
    if (failed_) *error = path_ + ": writing the results failed (disk full?)";
    return !failed_;
}

}  // namespace hil::app
