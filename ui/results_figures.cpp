#include "results_figures.h"

#include <qcustomplot.h>

#include <QMap>
#include <algorithm>
#include <cmath>

#include "core/controllers/controller_info.h"
#include "core/parameters.h"

namespace hil::ui {

namespace {

QString text_of(std::string_view s) { return QString::fromUtf8(s.data(), qsizetype(s.size())); }

QString unit_of(const QString& key) {
    for (const QString prefix : {"plant.parameters.", "controller.model_overrides."}) {
        if (!key.startsWith(prefix)) continue;
        if (const ParameterInfo* p = find_parameter(key.mid(prefix.size()).toStdString()))
            return text_of(p->unit);
    }
    if (key.startsWith("controller.gains.")) {
        const std::string name = key.mid(17).toStdString();
        for (const ControllerInfo& row : controller_table()) {
            if (const GainInfo* gain = find_gain(row, name)) return text_of(gain->unit);
        }
    }
    // Summary metrics and the other keys carry their unit in their name.
    static const QMap<QString, QString> exact{
        {"endstop_hits", "periods"}, {"periods", "periods"}, {"ring_overruns", "rows"}};
    if (exact.contains(key)) return exact.value(key);
    static const QList<QPair<QString, QString>> suffixes{{"_Nm_s", "N·m·s/rad"},
                                                         {"_Pa_s", "Pa/s"},
                                                         {"_Nm", "N·m"},
                                                         {"_kg", "kg"},
                                                         {"_deg2_s", "deg²·s"},
                                                         {"_deg_s2", "deg·s²"},
                                                         {"_rad_s", "rad/s"},
                                                         {"_deg", "deg"},
                                                         {"_periods", "periods"},
                                                         {"_V", "V"},
                                                         {"_Pa", "Pa"},
                                                         {"_hz", "Hz"},
                                                         {"_A", "A"},
                                                         {"_s", "s"}};
    for (const auto& [suffix, unit] : suffixes) {
        if (key.endsWith(suffix)) return unit;
    }
    return {};
}

QString number(double v) { return QString::number(v, 'g', 4); }

const QList<QColor>& palette() {
    static const QList<QColor> colors{
        QColor(31, 119, 180), QColor(214, 39, 40),  QColor(44, 160, 44), QColor(148, 103, 189),
        QColor(255, 127, 14), QColor(23, 190, 207), QColor(140, 86, 75), QColor(127, 127, 127)};
    return colors;
}

std::vector<double> distinct(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return v;
}

int position(const std::vector<double>& sorted, double v) {
    return int(std::lower_bound(sorted.begin(), sorted.end(), v) - sorted.begin());
}

void log_axis(QCPAxis* axis) {
    axis->setScaleType(QCPAxis::stLogarithmic);
    axis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
}

struct Stats {
    double sum = 0.0, min = HUGE_VAL, max = -HUGE_VAL;
    int count = 0;
    void add(double v) {
        sum += v;
        min = std::min(min, v);
        max = std::max(max, v);
        ++count;
    }
    double mean() const { return sum / count; }
};

// The legend in a row of its own under the axes, so it never hides a point.
void legend_below(QCustomPlot& plot) {
    plot.legend->setVisible(true);
    plot.axisRect()->insetLayout()->take(plot.legend);
    plot.plotLayout()->addElement(1, 0, plot.legend);
    plot.plotLayout()->setRowStretchFactor(1, 0.001);
    plot.legend->setFillOrder(QCPLegend::foColumnsFirst);
    plot.legend->setBorderPen(Qt::NoPen);
}

}  // namespace

QString axis_label(const QString& key) {
    const QString unit = unit_of(key);
    return unit.isEmpty() ? key : key + " [" + unit + "]";
}

FigureSummary draw_lines(QCustomPlot& plot, const QString& x_key, const QString& y_key,
                         const QString& group_key, const std::vector<double>& x,
                         const std::vector<double>& y, const std::vector<double>& group,
                         bool connect, bool log_y) {
    const std::vector<double> groups = group.empty() ? std::vector<double>{0.0} : distinct(group);
    FigureSummary out;
    out.min = HUGE_VAL;
    out.max = -HUGE_VAL;
    Stats extent;  // everything drawn on the value axis, bars included
    for (std::size_t g = 0; g < groups.size(); ++g) {
        QVector<double> xs, ys, below, above;
        QMap<double, Stats> at;  // the rows at each x: Monte Carlo samples
        for (std::size_t k = 0; k < x.size(); ++k) {
            if (!group.empty() && group[k] != groups[g]) continue;
            if (connect) {
                at[x[k]].add(y[k]);
            } else {
                xs.append(x[k]);
                ys.append(y[k]);
            }
        }
        bool spread = false;
        for (auto it = at.cbegin(); it != at.cend(); ++it) {
            xs.append(it.key());
            ys.append(it.value().mean());
            below.append(it.value().mean() - it.value().min);
            above.append(it.value().max - it.value().mean());
            spread = spread || it.value().count > 1;
            extent.add(it.value().min);
            extent.add(it.value().max);
        }
        for (double v : ys) extent.add(v);
        for (double v : ys) out.min = std::min(out.min, v), out.max = std::max(out.max, v);
        const QColor color = palette()[int(g) % palette().size()];
        QCPGraph* graph = plot.addGraph();
        graph->setData(xs, ys, connect);  // the map gave sorted x; rows are not
        graph->setPen(QPen(color, 2));
        if (!connect) graph->setLineStyle(QCPGraph::lsNone);
        graph->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, color, connect ? 6 : 4));
        graph->setName(group.empty()
                           ? (connect && spread ? y_key + " (mean, bars: min–max)" : y_key)
                           : group_key + " = " + number(groups[g]));
        if (spread) {
            auto* bars = new QCPErrorBars(plot.xAxis, plot.yAxis);
            bars->removeFromLegend();
            bars->setDataPlottable(graph);
            bars->setData(below, above);
            bars->setPen(QPen(color, 1));
        }
        ++out.series;
    }
    legend_below(plot);
    plot.xAxis->setLabel(axis_label(x_key));
    plot.yAxis->setLabel(axis_label(y_key));
    plot.rescaleAxes();
    // A margin around the data, so the end points and bars are not on the frame.
    plot.xAxis->scaleRange(1.08, plot.xAxis->range().center());
    if (log_y) {
        log_axis(plot.yAxis);
        const double lo = extent.min > 0 ? extent.min : out.min;
        plot.yAxis->setRange(lo / 1.3, extent.max * 1.3);
    } else {
        const double pad = std::max(extent.max - extent.min, std::abs(extent.max) * 0.1) * 0.06;
        plot.yAxis->setRange(extent.min - pad, extent.max + pad);
    }
    return out;
}

FigureSummary draw_series(QCustomPlot& plot, const QString& x_key, const QStringList& y_keys,
                          const std::vector<double>& x, const std::vector<std::vector<double>>& y) {
    FigureSummary out;
    out.min = HUGE_VAL;
    out.max = -HUGE_VAL;
    for (std::size_t c = 0; c < y.size(); ++c) {
        QVector<double> xs, ys;
        for (std::size_t k = 0; k < x.size(); ++k) {
            if (!std::isfinite(y[c][k])) continue;  // an empty field: not that run's column
            xs.append(x[k]);
            ys.append(y[c][k]);
            out.min = std::min(out.min, y[c][k]);
            out.max = std::max(out.max, y[c][k]);
        }
        QCPGraph* graph = plot.addGraph();
        graph->setData(xs, ys, true);
        graph->setPen(QPen(palette()[int(c) % palette().size()], 2));
        graph->setName(axis_label(y_keys[qsizetype(c)]));
        ++out.series;
    }
    legend_below(plot);
    plot.xAxis->setLabel(axis_label(x_key));
    plot.yAxis->setLabel(y_keys.size() == 1 ? axis_label(y_keys[0])
                                            : QString("each in its unit (legend)"));
    plot.rescaleAxes();
    const double pad = std::max(out.max - out.min, std::abs(out.max) * 0.1) * 0.06;
    plot.yAxis->setRange(out.min - pad, out.max + pad);
    return out;
}

FigureSummary draw_heat_map(QCustomPlot& plot, const QString& x_key, const QString& y_key,
                            const QString& z_key, const std::vector<double>& x,
                            const std::vector<double>& y, const std::vector<double>& z,
                            bool log_z) {
    const std::vector<double> xd = distinct(x), yd = distinct(y);
    std::vector<Stats> cells(xd.size() * yd.size());
    for (std::size_t k = 0; k < z.size(); ++k)
        cells[std::size_t(position(xd, x[k])) * yd.size() + std::size_t(position(yd, y[k]))].add(
            z[k]);
    auto* map = new QCPColorMap(plot.xAxis, plot.yAxis);
    map->data()->setSize(int(xd.size()), int(yd.size()));
    map->data()->setRange(QCPRange(0, double(xd.size() - 1)), QCPRange(0, double(yd.size() - 1)));
    FigureSummary out;
    out.series = 1;
    out.min = HUGE_VAL;
    out.max = -HUGE_VAL;
    for (std::size_t i = 0; i < xd.size(); ++i) {
        for (std::size_t j = 0; j < yd.size(); ++j) {
            const Stats& c = cells[i * yd.size() + j];
            map->data()->setCell(int(i), int(j), c.count ? c.mean() : std::nan(""));
            if (c.count)
                out.min = std::min(out.min, c.mean()), out.max = std::max(out.max, c.mean());
        }
    }
    auto* scale = new QCPColorScale(&plot);
    plot.plotLayout()->addElement(0, 1, scale);
    scale->setLabel(axis_label(z_key));
    map->setColorScale(scale);
    QCPColorGradient gradient(QCPColorGradient::gpJet);
    gradient.setNanHandling(QCPColorGradient::nhNanColor);
    gradient.setNanColor(QColor(220, 220, 220));  // a grid point with no ok run
    map->setGradient(gradient);
    map->setInterpolate(false);
    if (log_z) {
        map->setDataScaleType(QCPAxis::stLogarithmic);
        log_axis(scale->axis());
    }
    map->rescaleDataRange(true);
    auto ticks = [](QCPAxis* axis, const std::vector<double>& values) {
        QSharedPointer<QCPAxisTickerText> ticker(new QCPAxisTickerText);
        for (std::size_t i = 0; i < values.size(); ++i)
            ticker->addTick(double(i), number(values[i]));
        axis->setTicker(ticker);
        axis->setRange(-0.5, double(values.size()) - 0.5);
    };
    ticks(plot.xAxis, xd);
    ticks(plot.yAxis, yd);
    plot.xAxis->setLabel(axis_label(x_key));
    plot.yAxis->setLabel(axis_label(y_key));
    // Each cell's value written in it, black or white as its colour is light or dark.
    const QCPRange range = map->dataRange();
    for (std::size_t i = 0; i < xd.size(); ++i) {
        for (std::size_t j = 0; j < yd.size(); ++j) {
            const Stats& c = cells[i * yd.size() + j];
            auto* text = new QCPItemText(&plot);
            text->position->setCoords(double(i), double(j));
            text->setText(c.count ? QString::number(c.mean(), 'g', 2) : "no run");
            const QColor color =
                c.count ? QColor(gradient.color(c.mean(), range, log_z)) : QColor(220, 220, 220);
            text->setColor(color.lightnessF() > 0.55 ? Qt::black : Qt::white);
        }
    }
    return out;
}

FigureSummary draw_histogram(QCustomPlot& plot, const QString& key,
                             const std::vector<double>& values, int bins) {
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    const double min = *lo;
    const double width = (*hi > *lo ? *hi - *lo : std::max(std::abs(*lo), 1.0) * 0.1) / bins;
    QVector<double> centre(bins), count(bins, 0.0);
    for (int b = 0; b < bins; ++b) centre[b] = min + (b + 0.5) * width;
    for (double v : values) count[std::clamp(int((v - min) / width), 0, bins - 1)] += 1;
    auto* bars = new QCPBars(plot.xAxis, plot.yAxis);
    bars->setData(centre, count, true);
    bars->setWidth(width * 0.92);
    bars->setPen(QPen(QColor(31, 119, 180).darker(130)));
    bars->setBrush(QColor(31, 119, 180));
    plot.xAxis->setLabel(axis_label(key));
    plot.yAxis->setLabel("runs (of " + QString::number(values.size()) + ")");
    plot.rescaleAxes();
    plot.xAxis->setRange(min - width, min + (bins + 1) * width);
    plot.yAxis->setRange(0, *std::max_element(count.begin(), count.end()) * 1.1);
    return {1, *lo, *hi};
}

}  // namespace hil::ui
