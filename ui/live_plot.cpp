#include "ui/live_plot.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hil::ui {

namespace {

constexpr int kLeftMarginPx = 74;
constexpr int kRightMarginPx = 64;

QString value_text(double v) {
    return std::isfinite(v) ? QString::number(v, 'g', 5) : QString("—");
}

}  // namespace

LivePlot::LivePlot(const QList<Row>& rows, const QList<Series>& series, QWidget* parent)
    : QCustomPlot(parent), specs_(series) {
    setPlottingHint(QCP::phFastPolylines, true);
    setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    setNoAntialiasingOnDrag(true);
    plotLayout()->clear();
    QFont tick_font = font();
    tick_font.setPointSizeF(tick_font.pointSizeF() * 0.9);
    // As many value ticks as a row has room for, two and a half label heights apart: a short row
    // (1366×768 with overlays) gets two or three, never labels drawn over each other.
    connect(this, &QCustomPlot::afterLayout, this,
            [this, spacing = QFontMetrics(tick_font).height() * 5 / 2] {
                for (QCPAxisRect* r : rects_) {
                    const int ticks = std::clamp(r->height() / spacing, 2, 5);
                    for (auto side : {QCPAxis::atLeft, QCPAxis::atRight})
                        r->axis(side)->ticker()->setTickCount(ticks);
                }
            });
    for (int r = 0; r < rows.size(); ++r) {
        auto* axis_rect = new QCPAxisRect(this);
        plotLayout()->addElement(r, 0, axis_rect);
        axis_rect->setAutoMargins(QCP::msTop | QCP::msBottom);
        axis_rect->setMargins(QMargins(kLeftMarginPx, 0, kRightMarginPx, 0));
        axis_rect->setRangeDrag(Qt::Horizontal | Qt::Vertical);
        axis_rect->setRangeZoom(Qt::Horizontal | Qt::Vertical);
        axis_rect->axis(QCPAxis::atLeft)->setLabel(rows[r].left_label);
        axis_rect->axis(QCPAxis::atBottom)->setTickLabelFont(tick_font);
        axis_rect->axis(QCPAxis::atLeft)->setTickLabelFont(tick_font);
        // The right axis zooms and drags with the left one; shown when it has a label (a series
        // added on the right later shows it too).
        QCPAxis* right = axis_rect->axis(QCPAxis::atRight);
        right->setVisible(!rows[r].right_label.isEmpty());
        right->setLabel(rows[r].right_label);
        right->setTickLabelFont(tick_font);
        axis_rect->setRangeZoomAxes({axis_rect->axis(QCPAxis::atBottom)},
                                    {axis_rect->axis(QCPAxis::atLeft), right});
        axis_rect->setRangeDragAxes({axis_rect->axis(QCPAxis::atBottom)},
                                    {axis_rect->axis(QCPAxis::atLeft), right});
        right_labels_.append(rows[r].right_label);
        for (QCPAxis* axis : axis_rect->axes()) axis->grid()->setSubGridVisible(false);
        rects_.append(axis_rect);
        QCPAxis* time = axis_rect->axis(QCPAxis::atBottom);
        connect(time, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this,
                [this](const QCPRange& range) {
                    if (syncing_) return;
                    syncing_ = true;
                    for (QCPAxisRect* other : rects_)
                        other->axis(QCPAxis::atBottom)->setRange(range);
                    syncing_ = false;
                    emit time_range_changed(range);
                });
        auto* cursor = new QCPItemStraightLine(this);
        cursor->setClipAxisRect(axis_rect);
        cursor->point1->setAxes(time, axis_rect->axis(QCPAxis::atLeft));
        cursor->point2->setAxes(time, axis_rect->axis(QCPAxis::atLeft));
        cursor->setPen(QPen(QColor(90, 90, 90), 1, Qt::DotLine));
        cursor->setVisible(false);
        cursors_.append(cursor);
    }
    for (const Series& s : series) new_graph(s);
    // The legend: one line above the plot (never over the data) when the first row has several
    // series (or gets them: set_series_visible).
    int first_row_series = 0;
    for (const Series& s : series) first_row_series += s.row == 0;
    legend = nullptr;
    if (first_row_series > 1) create_legend();
    connect(this, &QCustomPlot::mousePress, this, &LivePlot::user_interacted);
    connect(this, &QCustomPlot::mouseWheel, this, &LivePlot::user_interacted);
    set_time_range(0.0, 10.0);
}

void LivePlot::set_streaming(bool streaming) {
    setNotAntialiasedElements(streaming ? QCP::aePlottables : QCP::aeNone);
}

void LivePlot::set_time_label(bool shown) {
    rects_.last()->axis(QCPAxis::atBottom)->setLabel(shown ? "t [s]" : QString());
}

QCPGraph* LivePlot::new_graph(const Series& s) {
    QCPAxisRect* axis_rect = rects_[s.row];
    QCPGraph* graph = addGraph(axis_rect->axis(QCPAxis::atBottom),
                               axis_rect->axis(s.right ? QCPAxis::atRight : QCPAxis::atLeft));
    graph->setName(s.name);
    graph->setPen(QPen(s.color, 1.4, s.style));
    graph->setAdaptiveSampling(true);
    graph->data()->setAutoSqueeze(false);  // see trim_before
    if (legend) graph->removeFromLegend(legend);
    graphs_.append(graph);
    trimmed_.append(0);
    return graph;
}

void LivePlot::create_legend() {
    // [legend | empty]: the empty cell takes the spare width, so the items stay together.
    auto* legend_row = new QCPLayoutGrid;
    plotLayout()->insertRow(0);
    plotLayout()->addElement(0, 0, legend_row);
    plotLayout()->setRowStretchFactor(0, 0.001);
    legend = new QCPLegend;
    legend_row->addElement(0, 0, legend);  // gives it the parent plot: add items after this
    legend_row->addElement(0, 1, new QCPLayoutElement(this));
    legend_row->setColumnStretchFactor(0, 0.001);
    legend_row->setColumnStretchFactor(1, 1.0);
    QFont legend_font = font();
    legend_font.setPointSizeF(legend_font.pointSizeF() * 0.9);
    legend->setLayer("legend");
    legend->setFont(legend_font);
    legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
    legend->setBorderPen(Qt::NoPen);
    legend->setBrush(Qt::NoBrush);
    legend->setMargins(QMargins(kLeftMarginPx, 0, 0, 0));
    legend->setColumnSpacing(16);
    update_legend();
}

void LivePlot::update_legend() {
    if (!legend) return;
    legend->clearItems();
    for (int i = 0; i < graphs_.size(); ++i)
        if (specs_[i].row == 0 && graphs_[i]->visible()) graphs_[i]->addToLegend(legend);
    // One entry per overlaid run, its first shown series: four runs of three pressures would be
    // twelve entries that no plot has the width for.
    for (const auto& slot : overlays_) {
        for (auto it = slot.begin(); it != slot.end(); ++it) {
            if (!graphs_[it.key()]->visible()) continue;
            it.value()->addToLegend(legend);
            break;
        }
    }
    fit_legend();
}

void LivePlot::fit_legend() {
    // Five entries or more (overlays) in two rows: one row of them is wider than a plot at
    // 1366×768 and QCustomPlot would widen the plot past its widget rather than cut names.
    const int items = legend->itemCount();
    legend->setWrap(items >= 5 ? (items + 1) / 2 : 0);
    legend->setMaximumSize(QWIDGETSIZE_MAX, legend->minimumOuterSizeHint().height());
}

int LivePlot::add_series(const Series& s) {
    specs_.append(s);
    new_graph(s)->setVisible(false);
    return static_cast<int>(graphs_.size() - 1);
}

void LivePlot::set_series_visible(int index, bool visible) {
    graphs_[index]->setVisible(visible);
    // A hidden series' overlays go with it (60 s of a run: 1 MB each); PlotPanel draws them
    // again from the run's trace when the series is shown.
    for (auto& slot : overlays_)
        if (!visible && slot.contains(index)) removeGraph(slot.take(index));
    if (specs_[index].right) update_right_axis(specs_[index].row);
    if (!legend && visible && specs_[index].row == 0) {
        int shown = 0;  // a second series in the first row: which is which needs a legend now
        for (int i = 0; i < graphs_.size(); ++i)
            shown += specs_[i].row == 0 && graphs_[i]->visible();
        if (shown > 1) create_legend();
    }
    update_legend();
}

void LivePlot::update_right_axis(int row) {
    QStringList labels;
    for (int i = 0; i < graphs_.size(); ++i) {
        if (specs_[i].row != row || !specs_[i].right || !graphs_[i]->visible()) continue;
        const QString label = specs_[i].unit.isEmpty()
                                  ? right_labels_[row]
                                  : specs_[i].name + " [" + specs_[i].unit + "]";
        if (!labels.contains(label)) labels << label;
    }
    QCPAxis* right = rects_[row]->axis(QCPAxis::atRight);
    right->setVisible(!labels.isEmpty());
    right->setLabel(labels.join(", "));
}

void LivePlot::append(int index, const QVector<double>& t_s, const QVector<double>& values) {
    graphs_[index]->addData(t_s, values, true);
}

void LivePlot::trim_before(double t_s) {
    for (int i = 0; i < graphs_.size(); ++i) {
        QCPGraphDataContainer& data = *graphs_[i]->data();
        const int before = data.size();
        data.removeBefore(t_s);
        trimmed_[i] += before - data.size();
        // Move the kept points to the front in place once a quarter has been trimmed: the buffer
        // keeps its capacity, so a long run reaches a steady state without any reallocation.
        if (trimmed_[i] > data.size() / 4) {
            data.squeeze(true, false);
            trimmed_[i] = 0;
        }
    }
}

void LivePlot::clear_data() {
    for (QCPGraph* graph : graphs_) graph->data()->clear();
    trimmed_.fill(0);
    trim_markers_before(std::numeric_limits<double>::infinity());
}

void LivePlot::set_time_range(double lower_s, double upper_s) {
    rects_[0]->axis(QCPAxis::atBottom)->setRange(lower_s, upper_s);
}

QCPRange LivePlot::time_range() const { return rects_[0]->axis(QCPAxis::atBottom)->range(); }

void LivePlot::autoscale_values() {
    for (QCPAxisRect* axis_rect : rects_) {
        for (QCPAxis* axis :
             {axis_rect->axis(QCPAxis::atLeft), axis_rect->axis(QCPAxis::atRight)}) {
            bool found = false;
            QCPRange total;
            for (QCPGraph* graph : axis->graphs()) {  // the overlay's too
                if (!graph->visible()) continue;
                bool ok = false;
                const QCPRange r = graph->getValueRange(ok, QCP::sdBoth, graph->keyAxis()->range());
                if (!ok) continue;
                total =
                    found ? QCPRange(std::min(total.lower, r.lower), std::max(total.upper, r.upper))
                          : r;
                found = true;
            }
            if (!found) continue;
            const double span = total.size();
            const double pad =
                span > 0 ? 0.06 * span : std::max(1e-9, std::abs(total.center()) * 0.05 + 1e-6);
            axis->setRange(total.lower - pad, total.upper + pad);
        }
    }
}

QList<QCPItemStraightLine*> LivePlot::vertical_lines(double t_s, const QPen& pen) {
    QList<QCPItemStraightLine*> lines;
    for (QCPAxisRect* axis_rect : rects_) {
        auto* line = new QCPItemStraightLine(this);
        line->setClipAxisRect(axis_rect);
        line->point1->setAxes(axis_rect->axis(QCPAxis::atBottom), axis_rect->axis(QCPAxis::atLeft));
        line->point2->setAxes(axis_rect->axis(QCPAxis::atBottom), axis_rect->axis(QCPAxis::atLeft));
        line->point1->setCoords(t_s, 0.0);
        line->point2->setCoords(t_s, 1.0);
        line->setPen(pen);
        lines.append(line);
    }
    return lines;
}

void LivePlot::add_marker(double t_s) {
    marker_items_.append(vertical_lines(t_s, QPen(QColor(230, 120, 0), 1.5, Qt::DashLine)));
    marker_times_.append(t_s);
}

void LivePlot::add_event_marker(double t_s, const QColor& color) {
    // Kept in time order (one from a run's summary may come late), as trimming expects.
    const auto at = std::upper_bound(event_times_.begin(), event_times_.end(), t_s);
    const auto index = static_cast<qsizetype>(at - event_times_.begin());
    event_items_.insert(index, vertical_lines(t_s, QPen(color, 1.5, Qt::SolidLine)));
    event_times_.insert(index, t_s);
}

void LivePlot::trim_markers_before(double t_s) {
    auto trim = [this, t_s](QList<QList<QCPItemStraightLine*>>& items, QVector<double>& times) {
        while (!times.isEmpty() && times.first() < t_s) {
            for (QCPItemStraightLine* line : items.first()) removeItem(line);
            items.removeFirst();
            times.removeFirst();
        }
    };
    trim(marker_items_, marker_times_);
    trim(event_items_, event_times_);
}

void LivePlot::set_cursor(double t_s) {
    for (int r = 0; r < cursors_.size(); ++r) {
        cursors_[r]->setVisible(std::isfinite(t_s));
        if (std::isfinite(t_s)) {
            cursors_[r]->point1->setCoords(t_s, 0.0);
            cursors_[r]->point2->setCoords(t_s, 1.0);
        }
    }
}

QString LivePlot::unit(int index) const {
    if (!specs_[index].unit.isEmpty()) return specs_[index].unit;
    const QString label = specs_[index].right
                              ? right_labels_[specs_[index].row]
                              : rects_[specs_[index].row]->axis(QCPAxis::atLeft)->label();
    return label.contains('[') ? label.mid(label.indexOf('[') + 1).chopped(1) : QString();
}

QString LivePlot::readout(double t_s) const {
    QStringList parts;
    for (int i = 0; i < graphs_.size(); ++i) {
        const QCPGraph* graph = graphs_[i];
        if (!graph->visible() || graph->data()->isEmpty()) continue;
        auto it = graph->data()->findBegin(t_s, false);
        if (it == graph->data()->constEnd()) --it;
        const QString unit = this->unit(i);
        parts << specs_[i].name + " " + value_text(it->value) + (unit.isEmpty() ? "" : " " + unit);
        // Each overlay's value at the same time beside it (the cursor reads every run).
        for (const auto& slot : overlays_) {
            const QCPGraph* overlay = slot.value(i, nullptr);
            if (!overlay || !overlay->visible() || overlay->data()->isEmpty()) continue;
            auto o = overlay->data()->findBegin(t_s, false);
            if (o == overlay->data()->constEnd()) --o;
            parts << "(" + overlay->name() + " " + value_text(o->value) + ")";
        }
    }
    return parts.join("   ");
}

void LivePlot::mouseMoveEvent(QMouseEvent* event) {
    if (dragging_ >= 0) {
        const double t = rects_[0]->axis(QCPAxis::atBottom)->pixelToCoord(event->pos().x());
        emit measure_dragged(dragging_, t);
        return;
    }
    QCustomPlot::mouseMoveEvent(event);
    for (QCPAxisRect* axis_rect : rects_) {
        if (axis_rect->rect().contains(event->pos())) {
            emit cursor_moved(axis_rect->axis(QCPAxis::atBottom)->pixelToCoord(event->pos().x()));
            return;
        }
    }
}

void LivePlot::leaveEvent(QEvent* event) {
    QCustomPlot::leaveEvent(event);
    emit cursor_moved(std::numeric_limits<double>::quiet_NaN());
}

}  // namespace hil::ui
