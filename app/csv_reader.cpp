#include "csv_reader.h"

#include <QStringDecoder>
#include <charconv>

#include "input_file.h"
#include "json_strict.h"

namespace hil::app {

namespace {

// One line's fields; nullopt (with *why) if a quote is left open or text follows a quote.
std::optional<QStringList> split_fields(const QString& line, QString* why) {
    QStringList fields;
    QString field;
    bool quoted = false, was_quoted = false;
    for (qsizetype i = 0; i < line.size(); ++i) {
        const QChar c = line[i];
        if (quoted) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
                field += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
                was_quoted = true;
            } else {
                field += c;
            }
        } else if (c == ',') {
            fields.append(field);
            field.clear();
            was_quoted = false;
        } else if (was_quoted) {
            *why = QString("text after the closing quote of field %1").arg(fields.size() + 1);
            return std::nullopt;
        } else if (c == '"' && field.isEmpty()) {
            quoted = true;
        } else {
            field += c;
        }
    }
    if (quoted) {
        *why = QString("the quoted field %1 is not closed on its line").arg(fields.size() + 1);
        return std::nullopt;
    }
    fields.append(field);
    return fields;
}

}  // namespace

bool scan_csv(const QByteArray& bytes, const QString& name,
              const std::function<bool(const CsvRow&)>& on_row, QStringList* comments,
              QString* error, const std::atomic<bool>* stop) {
    QStringDecoder utf8(QStringDecoder::Utf8, QStringDecoder::Flag::Stateless);
    CsvRow row;
    for (QByteArrayView rest(bytes); !rest.isEmpty();) {
        const qsizetype newline = rest.indexOf('\n');
        QByteArrayView raw = newline < 0 ? rest : rest.first(newline);
        rest = newline < 0 ? QByteArrayView() : rest.sliced(newline + 1);
        ++row.line;
        if (stop && row.line % 4096 == 0 && stop->load(std::memory_order_relaxed)) {
            *error = name + ": interrupted";
            return false;
        }
        if (raw.endsWith('\r')) raw.chop(1);
        auto fail = [&](const QString& why) {
            *error = QString("%1:%2: %3").arg(name).arg(row.line).arg(why);
            return false;
        };
        const QString line = utf8.decode(raw);
        if (utf8.hasError()) return fail("not UTF-8 text");
        if (const qsizetype at = control_character_at(line); at >= 0)
            return fail("the line holds " + control_character_problem(line, at));
        const QString trimmed = line.trimmed();
        if (trimmed.isEmpty()) continue;
        if (trimmed.startsWith('#')) {
            if (comments) comments->append(trimmed.mid(1).trimmed());
            continue;
        }
        QString why;
        auto fields = split_fields(line, &why);
        if (!fields) return fail(why);
        row.fields = std::move(*fields);
        if (!on_row(row)) return false;
    }
    return true;
}

std::optional<CsvText> parse_csv(const QByteArray& bytes, const QString& name, QString* error,
                                 const std::atomic<bool>* stop) {
    CsvText out;
    const bool ok = scan_csv(
        bytes, name,
        [&](const CsvRow& row) {
            out.rows.push_back(row);
            return true;
        },
        &out.comments, error, stop);
    if (!ok) return std::nullopt;
    return out;
}

std::optional<CsvText> read_csv_file(const QString& path, qint64 max_bytes, QString* error,
                                     const std::atomic<bool>* stop) {
    QString read_error;
    const auto bytes = read_input_file(path, max_bytes, &read_error);
    if (!bytes) {
        *error = "cannot read " + read_error;
        return std::nullopt;
    }
    return parse_csv(*bytes, path, error, stop);
}

bool read_number(const QString& field, double& value) {
    const QByteArray text = field.trimmed().toLatin1();
    const char* end = text.data() + text.size();
    const auto [ptr, status] = std::from_chars(text.data(), end, value);
    return !text.isEmpty() && status == std::errc() && ptr == end;
}

}  // namespace hil::app
