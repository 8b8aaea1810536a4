#include "trajectory_file.h"

#include <algorithm>
#include <string>

#include "csv_reader.h"
#include "input_file.h"
#include "json_reader.h"

namespace hil::app {

bool parse_trajectory(const QByteArray& bytes, const QString& name, const TrajectoryUnits& units,
                      TableWave& out, QString* error) {
    const auto csv = parse_csv(bytes, name, error);  // the one CSV reader's rules first
    if (!csv) return false;
    TableWave table;
    double value_scale = units.scale;
    QString value_unit = units.unit;
    for (const CsvRow& row : csv->rows) {
        auto fail = [&](const QString& why) {
            *error = QString("%1:%2: %3").arg(name).arg(row.line).arg(why);
            return false;
        };
        const QStringList& fields = row.fields;
        double t = 0.0, v = 0.0;
        const bool numeric =
            fields.size() >= 2 && read_number(fields[0], t) && read_number(fields[1], v);
        if (!numeric && table.t_s.empty() && row.line == 1 && fields.size() == 2) {  // header
            if (fields[1].trimmed().endsWith("_rad")) {
                value_scale = 1.0;
                value_unit = "rad";
            }
            continue;
        }
        const QString shown = fields.join(',').left(80);
        if (fields.size() != 2) {
            return fail(QString("expected two columns \"t_s,value\", got %1 in \"%2\"")
                            .arg(fields.size())
                            .arg(shown));
        }
        if (!numeric) {
            return fail("expected two numbers \"t_s,theta\", got \"" + shown + "\"");
        }
        if (!(t >= 0.0 && t <= kDurationRange.max)) {
            return fail("t = " + number_text(t) + " s is outside " +
                        range_text({0.0, kDurationRange.max}, "s"));
        }
        const double lo = units.stored.min / value_scale, hi = units.stored.max / value_scale;
        if (!(v >= lo && v <= hi)) {
            return fail("value " + number_text(v) + " " + value_unit + " is outside " +
                        range_text({lo, hi}, value_unit));
        }
        if (!table.t_s.empty() && !(t >= table.t_s.back() + kMinTrajectoryStepS)) {
            return fail(QString("t = %1 s after t = %2 s: times must increase by at least %3 s")
                            .arg(number_text(t), number_text(table.t_s.back()),
                                 number_text(kMinTrajectoryStepS)));
        }
        table.t_s.push_back(t);
        table.value.push_back(v * value_scale);
    }
    std::string why;
    if (!make_waveform(table, &why)) {
        *error = name + ": " + QString::fromStdString(why);
        return false;
    }
    out = std::move(table);
    return true;
}

bool load_trajectory(const QString& path, const TrajectoryUnits& units, TableWave& out,
                     QString* error) {
    QString read_error;
    const auto bytes = read_input_file(path, kMaxTrajectoryBytes, &read_error);
    if (!bytes) {
        *error = "cannot read the trajectory file " + read_error;
        return false;
    }
    return parse_trajectory(*bytes, path, units, out, error);
}

}  // namespace hil::app
