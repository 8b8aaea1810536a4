#include "recording_file.h"

#include <cmath>
#include <limits>

#include "csv_reader.h"
#include "input_file.h"
#include "json_reader.h"

namespace hil::app {

std::optional<ColumnMapping> parse_column_mapping(const QString& text, QString* error) {
    const qsizetype eq = text.indexOf('=');
    ColumnMapping m;
    if (eq > 0) {
        m.name = text.left(eq).trimmed();
        QString rest = text.mid(eq + 1);
        const qsizetype colon = rest.lastIndexOf(':');
        if (colon >= 0) {
            if (!read_number(rest.mid(colon + 1), m.scale) || !std::isfinite(m.scale) ||
                m.scale == 0.0) {
                *error =
                    "--column " + text + ": the scale after ':' must be a finite non-zero number";
                return std::nullopt;
            }
            rest = rest.left(colon);
        }
        m.theirs = rest.trimmed();
    }
    if (m.name.isEmpty() || m.theirs.isEmpty()) {
        *error = "--column " + text +
                 ": expected NAME=THEIR_COLUMN[:SCALE], e.g. theta_deg=angle:57.2958";
        return std::nullopt;
    }
    return m;
}

std::optional<Recording> read_recording(const QString& path,
                                        const std::vector<RecordingColumn>& columns,
                                        const std::vector<ColumnMapping>& mappings, QString* error,
                                        const std::atomic<bool>* stop) {
    const auto csv = read_csv_file(path, kMaxRecordingBytes, error, stop);
    if (!csv) return std::nullopt;
    Recording rec;
    rec.name = path;
    rec.comments = csv->comments;
    if (csv->rows.empty()) {
        *error = path + ": no header and no rows (expected a header naming t_s and the columns)";
        return std::nullopt;
    }
    const QStringList& header = csv->rows.front().fields;
    auto index_of = [&](const QString& name, double& scale) -> int {
        QString theirs = name;
        scale = 1.0;
        for (const ColumnMapping& m : mappings) {
            if (m.name == name) {
                theirs = m.theirs;
                scale = m.scale;
            }
        }
        for (int i = 0; i < header.size(); ++i)
            if (header[i].trimmed() == theirs) return i;
        return -1;
    };
    double t_scale = 1.0;
    const int t_column = index_of("t_s", t_scale);
    std::vector<int> index(columns.size());
    std::vector<double> scale(columns.size());
    QStringList missing;
    if (t_column < 0) missing << "t_s";
    for (std::size_t c = 0; c < columns.size(); ++c) {
        index[c] = index_of(columns[c].name, scale[c]);
        if (index[c] < 0 && columns[c].required) missing << columns[c].name;
    }
    if (!missing.isEmpty()) {
        *error = QString(
                     "%1:%2: no column %3 (the header has: %4; --column NAME=THEIRS maps "
                     "another name)")
                     .arg(path)
                     .arg(csv->rows.front().line)
                     .arg(missing.join(", "), header.join(", ").left(300));
        return std::nullopt;
    }
    rec.values.resize(columns.size());
    std::vector<bool> empty_seen(columns.size(), false), number_seen(columns.size(), false);
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t r = 1; r < csv->rows.size(); ++r) {
        const CsvRow& row = csv->rows[r];
        auto fail = [&](const QString& why) {
            *error = QString("%1:%2: %3").arg(path).arg(row.line).arg(why);
            return std::nullopt;
        };
        auto field = [&](int i) { return i < row.fields.size() ? row.fields[i] : QString(); };
        double t = 0.0;
        if (!read_number(field(t_column), t) || !std::isfinite(t))
            return fail("t_s \"" + field(t_column).left(40) + "\" is not a finite number");
        t *= t_scale;
        if (!rec.t_s.empty() && !(t > rec.t_s.back()))
            return fail(QString("t_s = %1 s does not increase (the row before: %2 s)")
                            .arg(number_text(t), number_text(rec.t_s.back())));
        rec.t_s.push_back(t);
        rec.lines.push_back(row.line);
        for (std::size_t c = 0; c < columns.size(); ++c) {
            if (index[c] < 0) continue;
            const QString text = field(index[c]);
            double v = kNaN;
            if (text.trimmed().isEmpty()) {
                empty_seen[c] = true;
            } else if (!read_number(text, v) || !std::isfinite(v)) {
                return fail(QString("%1 \"%2\" is not a finite number")
                                .arg(columns[c].name, text.left(40)));
            } else {
                number_seen[c] = true;
            }
            rec.values[c].push_back(v * scale[c]);
            if (empty_seen[c] && number_seen[c])
                return fail(columns[c].name + " is empty in some rows and not in others");
        }
    }
    for (std::size_t c = 0; c < columns.size(); ++c) {
        if (!empty_seen[c]) continue;
        if (columns[c].required) {
            *error = QString("%1: %2 is empty in every row").arg(path, columns[c].name);
            return std::nullopt;
        }
        rec.values[c].clear();  // the reduced model's p1/p2: absent
    }
    if (rec.rows() < 2) {
        *error = path + ": fewer than two rows: no sample interval";
        return std::nullopt;
    }
    // The first step sets the interval: the first row off it is named.
    const double first = rec.t_s[1] - rec.t_s[0];
    for (std::size_t i = 2; i < rec.rows(); ++i) {
        const double step = rec.t_s[i] - rec.t_s[i - 1];
        if (std::abs(step - first) > 1e-3 * first) {
            *error = QString(
                         "%1:%2: t_s is not uniform: a step of %3 s after steps of %4 s "
                         "(every step within 0.1 % of the first)")
                         .arg(path)
                         .arg(rec.lines[i])
                         .arg(number_text(step), number_text(first));
            return std::nullopt;
        }
    }
    rec.dt_s = (rec.t_s.back() - rec.t_s.front()) / static_cast<double>(rec.rows() - 1);
    return rec;
}

QString current_beyond(const Recording& rec, std::size_t column, const QString& name, double i_max,
                       const QString& where) {
    const std::vector<double>& u = rec.values[column];
    for (std::size_t i = 0; i < u.size(); ++i) {
        if (std::abs(u[i]) > i_max)
            return QString("%1:%2: %3 = %4 A is beyond the plant's rated current ±%5 A (%6)")
                .arg(rec.name)
                .arg(rec.lines[i])
                .arg(name, number_text(u[i]), number_text(i_max), where);
    }
    return {};
}

}  // namespace hil::app
