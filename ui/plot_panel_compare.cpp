// PlotPanel: comparing runs — the overlays of earlier runs and the two measuring cursors.
#include <QCheckBox>
#include <QLabel>
#include <cmath>

#include "app/json_reader.h"
#include "ui/live_plot.h"
#include "ui/plot_channels.h"
#include "ui/plot_panel.h"
#include "ui/run_trace.h"

namespace hil::ui {

namespace {

QVector<double> scaled(const QVector<double>& values, double scale) {
    QVector<double> out(values.size());
    for (qsizetype i = 0; i < values.size(); ++i) out[i] = values[i] * scale;
    return out;
}

// Only a shown series gets its overlay drawn (and held), once.
bool needs_overlay(const LivePlot& plot, int slot, int series) {
    return plot.series_graph(series)->visible() && !plot.overlay_graph(series, slot);
}

}  // namespace

void PlotPanel::set_overlays(const QList<std::shared_ptr<const RunTrace>>& traces) {
    for (LivePlot* p : plots_) p->clear_overlay();
    overlays_ = traces.mid(0, LivePlot::kMaxOverlays);
    for (int p = 0; p < kPlotCount; ++p) apply_overlay(static_cast<PlotIndex>(p));
    dirty_ = true;
    refresh();
}

void PlotPanel::set_overlay(const RunTrace& trace) {
    set_overlays({std::make_shared<const RunTrace>(trace)});
}

void PlotPanel::apply_overlay(PlotIndex plot) {
    for (int slot = 0; slot < overlays_.size(); ++slot) {
        if (!overlays_[slot]) continue;
        const RunTrace& overlay = *overlays_[slot];
        const QString run = short_label(overlay.label);
        const QVector<double>& t = *overlay.values("t_s");
        for (std::size_t channel = 0; channel < std::size(kPlotChannels); ++channel) {
            const PlotChannel& c = kPlotChannels[channel];
            const QVector<double>* v = overlay.values(c.column);
            const int series = plot < kFixedPlots ? series_[plot][channel] : -1;
            if (series >= 0 && v && needs_overlay(*plots_[plot], slot, series))
                plots_[plot]->set_overlay(slot, series, t, scaled(*v, c.csv_scale), run);
        }
        if (plot != kInternal) continue;
        const ControllerInfo* info = find_controller(controller_);
        int series = 0;
        for (const SignalInfo& signal :
             info ? info->internal_signals : std::span<const SignalInfo>{}) {
            if (!signal.plotted) continue;
            const QVector<double>* v = overlay.values(app::qt_text(signal.column));
            if (v && needs_overlay(*plots_[kInternal], slot, series))
                plots_[kInternal]->set_overlay(slot, series, t, scaled(*v, signal.display_scale),
                                               run);
            ++series;
        }
    }
}

void PlotPanel::set_overlay_dashes(bool dashed) {
    if (dashed == overlay_dashes_) return;
    overlay_dashes_ = dashed;
    for (LivePlot* p : plots_) p->set_overlay_dashes(dashed);
    dirty_ = true;
    refresh();
}

QStringList PlotPanel::overlay_labels() const {
    QStringList out;
    for (const auto& trace : overlays_)
        if (trace) out << trace->label;
    return out;
}

QString PlotPanel::short_label(const QString& label) {
    return label.section(" · ", 0, 0);  // "Run 2" of "Run 2 · preset ... · ..."
}

void PlotPanel::clear_overlay() { set_overlays({}); }

bool PlotPanel::measuring() const { return measure_->isChecked(); }

void PlotPanel::set_measuring(bool on) {
    if (measure_->isChecked() != on) {
        measure_->setChecked(on);  // comes back here through toggled
        return;
    }
    if (on) {
        // A and B at a third and two thirds of what is shown.
        const QCPRange r = plots_[kTheta]->time_range();
        set_measure(r.lower + r.size() / 3, r.lower + 2 * r.size() / 3);
    } else {
        for (LivePlot* p : plots_) {
            p->set_measure(std::nan(""), std::nan(""));
            p->replot(QCustomPlot::rpQueuedReplot);
        }
        measure_readout_->clear();
        measure_readout_->hide();
    }
}

void PlotPanel::set_measure(double a_s, double b_s) {
    // Snapped to the samples: Δt is the time between two rows of the CSV.
    const double wanted[2] = {a_s, b_s};
    for (int c = 0; c < 2; ++c) {
        const QPointF near = plots_[kTheta]->sample_near(0, wanted[c]);
        measure_s_[c] = std::isfinite(near.x()) ? near.x() : wanted[c];
    }
    for (LivePlot* p : plots_) {
        p->set_measure(measure_s_[0], measure_s_[1]);
        p->replot(QCustomPlot::rpQueuedReplot);
    }
    update_measure_readout();
}

double PlotPanel::measure_delta(PlotIndex plot, int series) const {
    if (!measuring()) return std::nan("");
    const LivePlot* p = plots_[plot];
    return p->sample_near(series, measure_s_[1]).y() - p->sample_near(series, measure_s_[0]).y();
}

void PlotPanel::update_measure_readout() {
    if (!measuring()) return;
    QStringList parts;
    parts << QString("<b>A</b> %1 s  <b>B</b> %2 s  <b>Δt</b> %3 s")
                 .arg(measure_s_[0], 0, 'f', 3)
                 .arg(measure_s_[1], 0, 'f', 3)
                 .arg(measure_s_[1] - measure_s_[0], 0, 'f', 3);
    for (int i = 0; i < kPlotCount; ++i) {
        const LivePlot* p = plots_[i];
        if (!p->isVisible()) continue;
        for (int s = 0; s < p->series_count(); ++s) {
            if (!p->series_graph(s)->visible() || p->series_graph(s)->data()->isEmpty()) continue;
            const double d = measure_delta(static_cast<PlotIndex>(i), s);
            parts << QString("Δ%1 %2 %3")
                         .arg(p->series(s).name, QString::number(d, 'g', 4), p->unit(s));
        }
    }
    measure_readout_->setText(parts.join(" · "));
    measure_readout_->show();
}

}  // namespace hil::ui
