#pragma once

#include <QString>
#include <QStringList>
#include <vector>

class QCustomPlot;

namespace hil::ui {

// "key [unit]": the unit of a `--set` key path (from the parameter and gain tables, else from
// its suffix, e.g. daq.ai_noise_V) or of a summary metric (rms_error_deg, ise_deg2_s, ...).
QString axis_label(const QString& key);

// What a figure shows, for the command's JSON line and its tests.
struct FigureSummary {
    int series = 0;    // lines (groups), or 1
    double min = 0.0;  // the smallest and largest value drawn on the value axis or colour
    double max = 0.0;  // scale (means over the rows at one point)
};

// One line of the mean of y at each x per group value (no groups: one line); with several rows
// at one x (Monte Carlo samples) error bars span their min..max. `connect` false: every row is
// a point of its own (a Monte Carlo key on x), nothing averaged.
FigureSummary draw_lines(QCustomPlot& plot, const QString& x_key, const QString& y_key,
                         const QString& group_key, const std::vector<double>& x,
                         const std::vector<double>& y, const std::vector<double>& group,
                         bool connect, bool log_y);

// A run's CSV (one row a period): each y column a line against x, a legend entry each; empty
// fields (NaN) are left out.
FigureSummary draw_series(QCustomPlot& plot, const QString& x_key, const QStringList& y_keys,
                          const std::vector<double>& x, const std::vector<std::vector<double>>& y);

// A cell per (x, y) grid point coloured by the mean of z there, its value written in it; the
// cells sit on an index grid labelled with the values, so uneven steps stay readable.
FigureSummary draw_heat_map(QCustomPlot& plot, const QString& x_key, const QString& y_key,
                            const QString& z_key, const std::vector<double>& x,
                            const std::vector<double>& y, const std::vector<double>& z, bool log_z);

// The distribution of `values` in `bins` equal bins between their min and max.
FigureSummary draw_histogram(QCustomPlot& plot, const QString& key,
                             const std::vector<double>& values, int bins);

}  // namespace hil::ui
