// PlotPanel: a free choice of which signals each of the four fixed plots shows. Every fixed plot
// has a series for every channel, hidden unless chosen; a channel's own plot records it always,
// another plot only while chosen, starting from a copy of the own plot's kept history (so it
// shows at once, and an unchosen signal costs no memory). The default layout: each channel in
// its own plot.
#include <qcustomplot.h>

#include <QMenu>
#include <QSignalBlocker>
#include <QToolButton>
#include <string_view>

#include "ui/live_plot.h"
#include "ui/plot_channels.h"
#include "ui/plot_panel.h"

namespace hil::ui {

namespace {

constexpr std::size_t kChannels = std::size(kPlotChannels);

bool is_chamber_pressure(std::size_t channel) {
    const std::string_view column = kPlotChannels[channel].column;
    return column == "p1_Pa" || column == "p2_Pa";
}

bool is_measured_theta(std::size_t channel) {
    return std::string_view(kPlotChannels[channel].column) == "theta_measured_deg";
}

}  // namespace

void PlotPanel::add_signal_choices() {
    static_assert(kChannels <= kMaxChannels);
    for (auto& row : series_) std::fill(std::begin(row), std::end(row), -1);
    for (std::size_t ch = 0; ch < kChannels; ++ch) {
        series_[kPlotChannels[ch].plot][ch] = kPlotChannels[ch].series;
        chosen_[kPlotChannels[ch].plot][ch] = !is_estimate_channel(ch);  // estimates: on demand
    }
    signals_button_ = new QToolButton(this);
    signals_button_->setObjectName("signals_button");
    signals_button_->setText("Signals");
    signals_button_->setPopupMode(QToolButton::InstantPopup);
    signals_button_->setToolTip("which signals each plot shows: any signal in any plot");
    auto* menu = new QMenu(signals_button_);
    const char* titles[kFixedPlots] = {"θ plot", "Pressure plot", "x_v, u plot", "e_1 plot"};
    for (int p = 0; p < kFixedPlots; ++p) {
        LivePlot* plot = plots_[p];
        QString left_unit;  // of the plot's own channels on its left axis
        for (std::size_t ch = 0; ch < kChannels; ++ch) {
            if (kPlotChannels[ch].plot == p && !plot->series(kPlotChannels[ch].series).right) {
                left_unit = plot->unit(kPlotChannels[ch].series);
                break;
            }
        }
        QMenu* submenu = menu->addMenu(titles[p]);
        submenu->setObjectName(QString("signals_menu_%1").arg(p));
        for (std::size_t ch = 0; ch < kChannels; ++ch) {
            const PlotChannel& c = kPlotChannels[ch];
            const LivePlot::Series& own = plots_[c.plot]->series(c.series);
            const QString unit = plots_[c.plot]->unit(c.series);
            if (series_[p][ch] < 0) {
                LivePlot::Series joined = own;
                joined.row = 0;
                joined.right = unit != left_unit;
                joined.unit = unit;
                series_[p][ch] = plot->add_series(joined);
            }
            QAction* action = submenu->addAction(own.name + " [" + unit + "]");
            action->setCheckable(true);
            signal_actions_[p][ch] = action;
            connect(action, &QAction::toggled, this, [this, p, ch](bool on) {
                set_signal_shown(static_cast<PlotIndex>(p), static_cast<int>(ch), on);
            });
        }
    }
    menu->addSeparator();
    menu->addAction("Default layout", this, &PlotPanel::default_signals);
    signals_button_->setMenu(menu);
    apply_signal_visibility();
}

void PlotPanel::apply_signal_visibility() {
    for (int p = 0; p < kFixedPlots; ++p) {
        for (std::size_t ch = 0; ch < kChannels; ++ch) {
            // The reduced model has no chamber pressures; the measured θ is the true one unless
            // a sensor fault makes them differ.
            const bool exists = (two_chamber_ || !is_chamber_pressure(ch)) &&
                                (measured_theta_ || !is_measured_theta(ch)) &&
                                (estimates_ || !is_estimate_channel(ch));
            plots_[p]->set_series_visible(series_[p][ch], chosen_[p][ch] && exists);
            QAction* action = signal_actions_[p][ch];
            const QSignalBlocker quiet(action);
            action->setChecked(chosen_[p][ch]);
            action->setEnabled(exists);
        }
        apply_overlay(static_cast<PlotIndex>(p));  // the overlays of series shown just now
    }
    dirty_ = true;
}

void PlotPanel::set_signal_shown(PlotIndex plot, int channel, bool shown) {
    if (plot >= kFixedPlots || channel < 0 || channel >= static_cast<int>(kChannels)) return;
    if (chosen_[plot][channel] == shown) return;
    chosen_[plot][channel] = shown;
    const PlotChannel& c = kPlotChannels[channel];
    if (plot != c.plot) {
        QCPGraphDataContainer& data = *plots_[plot]->series_graph(series_[plot][channel])->data();
        if (shown)
            data.set(*plots_[c.plot]->series_graph(c.series)->data());
        else
            data.clear();
    }
    apply_signal_visibility();
    refresh();
}

bool PlotPanel::signal_shown(PlotIndex plot, int channel) const {
    return plot < kFixedPlots && channel >= 0 && channel < static_cast<int>(kChannels) &&
           chosen_[plot][channel];
}

void PlotPanel::default_signals() {
    for (int p = 0; p < kFixedPlots; ++p) {
        for (std::size_t ch = 0; ch < kChannels; ++ch)
            set_signal_shown(static_cast<PlotIndex>(p), static_cast<int>(ch),
                             kPlotChannels[ch].plot == p && !is_estimate_channel(ch));
    }
}

}  // namespace hil::ui
