#include "ui/run_trace.h"

#include <QFileInfo>
#include <cmath>
#include <limits>

#include "app/csv_reader.h"
#include "app/input_file.h"
#include "core/units.h"

namespace hil::ui {

const QVector<double>* RunTrace::values(const QString& name) const {
    const int c = column(name);
    return c < 0 ? nullptr : &data[c];
}

RunMetrics RunTrace::metrics(double t_ss_s) const {
    const QVector<double>& t = *values("t_s");
    const QVector<double>& theta = *values("theta_deg");
    const QVector<double>& ref = *values("theta_ref_deg");
    const QVector<double>* error = values("error_deg");
    const double period = rows() > 1 ? t[1] - t[0] : 0.001;
    MetricsAccumulator accumulator(period, t_ss_s);
    for (qsizetype i = 0; i < rows(); ++i) {
        Sample s{};
        s.t_s = t[i];
        s.theta_rad = theta[i] * kRadPerDeg;
        s.theta_ref_rad = ref[i] * kRadPerDeg;
        s.error_rad = error ? (*error)[i] * kRadPerDeg : s.theta_rad - s.theta_ref_rad;
        s.theta_measured_rad = s.theta_rad;
        accumulator.add(s);
    }
    return accumulator.result();
}

StepResponse RunTrace::step_response() const {
    const QVector<double>& t = *values("t_s");
    const QVector<double>& theta = *values("theta_deg");
    const QVector<double>& ref = *values("theta_ref_deg");
    // A step or square reference holds θ_d between its jumps (the summary's step_metrics are
    // only for those); a CSV does not say which reference it ran, so one whose θ_d changes in
    // more than one row in ten (a sine, a chirp) has no step figures.
    qsizetype jumps = 0;
    for (qsizetype i = 1; i < rows(); ++i) jumps += ref[i] != ref[i - 1];
    if (jumps * 10 > rows()) return {};
    StepResponseAccumulator accumulator;
    for (qsizetype i = 0; i < rows(); ++i) {
        Sample s{};
        s.t_s = t[i];
        s.theta_rad = theta[i] * kRadPerDeg;
        s.theta_ref_rad = ref[i] * kRadPerDeg;
        accumulator.add(s);
    }
    return accumulator.result();
}

std::optional<RunTrace> read_run_trace(const QString& path, const QString& label, QString* error) {
    QString read_error;
    const auto bytes = app::read_input_file(path, app::kMaxRecordingBytes, &read_error);
    if (!bytes) {
        *error = "cannot read " + read_error;
        return std::nullopt;
    }
    RunTrace trace;
    trace.path = path;
    trace.label = label.isEmpty() ? QFileInfo(path).fileName() : label;
    // The one CSV reader's rules, a row at a time (a long recording is millions of cells).
    const bool ok = app::scan_csv(
        *bytes, path,
        [&](const app::CsvRow& row) {
            const QStringList& cells = row.fields;
            if (trace.columns.isEmpty()) {
                trace.columns = cells;
                trace.data.resize(trace.columns.size());
                for (const char* needed : {"t_s", "theta_deg", "theta_ref_deg"}) {
                    if (trace.column(needed) < 0) {
                        *error = path + ": no column " + needed +
                                 " (not a run's CSV as hilbench --batch --csv writes it)";
                        return false;
                    }
                }
                return true;
            }
            if (cells.size() != trace.columns.size()) {
                *error = QString("%1 line %2: %3 cells, the header has %4")
                             .arg(path)
                             .arg(row.line)
                             .arg(cells.size())
                             .arg(trace.columns.size());
                return false;
            }
            for (qsizetype c = 0; c < cells.size(); ++c) {
                bool number = true;
                const double v = cells[c].isEmpty() ? std::numeric_limits<double>::quiet_NaN()
                                                    : cells[c].toDouble(&number);
                if (!number) {
                    *error = QString("%1 line %2: %3 = \"%4\" is not a number")
                                 .arg(path)
                                 .arg(row.line)
                                 .arg(trace.columns[c], cells[c]);
                    return false;
                }
                trace.data[c].append(v);
            }
            return true;
        },
        nullptr, error);
    if (!ok) return std::nullopt;
    if (trace.columns.isEmpty()) {
        *error = path + ": empty (no header)";
        return std::nullopt;
    }
    return trace;
}

}  // namespace hil::ui
