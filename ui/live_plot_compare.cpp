// LivePlot: comparing — up to four earlier runs drawn under the current one, and two measuring
// cursors A and B the mouse can drag.
#include <cmath>

#include "ui/live_plot.h"
#include "ui/plot_colors.h"

namespace hil::ui {

namespace {

constexpr int kGrabPx = 6;  // a press this close to a cursor line drags it instead of the plot
const QColor kMeasureColors[2] = {QColor(0, 120, 90), QColor(170, 0, 140)};

}  // namespace

QPen LivePlot::overlay_pen(const QColor& series, Qt::PenStyle series_style, int slot) {
    // Told apart by more than fading: darker or tinted, dashed, thin enough that a busy overlay
    // (PID's bang-bang u) does not bury the current run. Slot 0 is the series' hue darkened;
    // the others mix it half and half with their own tint, so four runs of one series differ.
    static const QColor kTints[kMaxOverlays] = {QColor(), QColor(150, 90, 0), QColor(0, 130, 130),
                                                QColor(120, 40, 160)};
    static const Qt::PenStyle kDashes[kMaxOverlays] = {Qt::DashLine, Qt::DotLine, Qt::DashDotLine,
                                                       Qt::DashDotDotLine};
    QColor own = series.darker(160);
    if (slot > 0) {
        const QColor& t = kTints[slot];
        own = QColor((series.red() + t.red()) / 2, (series.green() + t.green()) / 2,
                     (series.blue() + t.blue()) / 2)
                  .darker(120);
    }
    own.setAlpha(170);
    Qt::PenStyle dash = kDashes[slot];
    if (dash == series_style) dash = kDashes[(slot + 1) % kMaxOverlays];
    return QPen(own, 1.1, dash);
}

QColor LivePlot::overlay_color(int slot) {
    QColor c = overlay_pen(plot_colors::kBlue, Qt::SolidLine, slot).color();  // θ's
    c.setAlpha(255);
    return c;
}

void LivePlot::set_overlay(int slot, int index, const QVector<double>& t_s,
                           const QVector<double>& values, const QString& run) {
    QCPGraph*& graph = overlays_[slot][index];
    if (!graph) {
        if (!layer("overlay")) addLayer("overlay", layer("main"), QCustomPlot::limBelow);
        const QCPGraph* current = graphs_[index];
        graph = addGraph(current->keyAxis(), current->valueAxis());
        graph->setLayer("overlay");
        graph->setPen(current_overlay_pen(slot, index));
        graph->setAdaptiveSampling(true);
        if (!legend) create_legend();
    }
    graph->setName(specs_[index].name + " · " + (run.isEmpty() ? QString("overlay") : run));
    graph->setVisible(graphs_[index]->visible());
    graph->setData(t_s, values, true);
    update_legend();
}

QPen LivePlot::current_overlay_pen(int slot, int index) const {
    QPen pen = overlay_pen(specs_[index].color, specs_[index].style, slot);
    if (!overlay_dashes_) pen.setStyle(Qt::SolidLine);
    return pen;
}

void LivePlot::set_overlay_dashes(bool dashed) {
    overlay_dashes_ = dashed;
    for (int slot = 0; slot < kMaxOverlays; ++slot)
        for (auto it = overlays_[slot].begin(); it != overlays_[slot].end(); ++it)
            it.value()->setPen(current_overlay_pen(slot, it.key()));
}

void LivePlot::clear_overlay() {
    for (auto& slot : overlays_) {
        for (QCPGraph* graph : slot) removeGraph(graph);
        slot.clear();
    }
    update_legend();
}

void LivePlot::set_measure(double a_s, double b_s) {
    const double t[2] = {a_s, b_s};
    for (int c = 0; c < 2; ++c) {
        measure_s_[c] = t[c];
        if (measure_lines_[c].isEmpty()) {
            for (QCPAxisRect* axis_rect : rects_) {
                auto* line = new QCPItemStraightLine(this);
                line->setClipAxisRect(axis_rect);
                line->point1->setAxes(axis_rect->axis(QCPAxis::atBottom),
                                      axis_rect->axis(QCPAxis::atLeft));
                line->point2->setAxes(axis_rect->axis(QCPAxis::atBottom),
                                      axis_rect->axis(QCPAxis::atLeft));
                line->setPen(QPen(kMeasureColors[c], 1.5));
                measure_lines_[c].append(line);
            }
        }
        for (QCPItemStraightLine* line : measure_lines_[c]) {
            line->setVisible(std::isfinite(t[c]));
            if (!std::isfinite(t[c])) continue;
            line->point1->setCoords(t[c], 0.0);
            line->point2->setCoords(t[c], 1.0);
        }
    }
}

QPointF LivePlot::sample_near(int index, double t_s) const {
    const QCPGraphDataContainer& data = *graphs_[index]->data();
    if (data.isEmpty()) return {std::nan(""), std::nan("")};
    auto after = data.findBegin(t_s, false);  // the first sample at or after t
    if (after == data.constEnd()) --after;
    auto best = after;
    if (after != data.constBegin()) {
        auto before = after - 1;
        if (std::abs(before->key - t_s) <= std::abs(after->key - t_s)) best = before;
    }
    return {best->key, best->value};
}

void LivePlot::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton) {
        const QCPAxis* time = rects_[0]->axis(QCPAxis::atBottom);
        for (int c = 0; c < 2; ++c) {
            if (!std::isfinite(measure_s_[c])) continue;
            if (std::abs(time->coordToPixel(measure_s_[c]) - event->pos().x()) <= kGrabPx) {
                dragging_ = c;
                return;  // not a pan of the plot
            }
        }
    }
    QCustomPlot::mousePressEvent(event);
}

void LivePlot::mouseReleaseEvent(QMouseEvent* event) {
    if (dragging_ >= 0) {
        dragging_ = -1;
        return;
    }
    QCustomPlot::mouseReleaseEvent(event);
}

}  // namespace hil::ui
