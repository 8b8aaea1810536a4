#pragma once

#include <QList>
#include <QWidget>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/controllers/controller_info.h"
#include "core/sample.h"

class QAction;
class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QToolButton;
class QVBoxLayout;

class QCPPainter;
class QIODevice;

namespace hil::ui {

class LivePlot;
struct RunTrace;

// The live plots: θ with θ_d (deg); p_L with p1 and p2 for the two-chamber model (MPa); x_v (mm)
// with u (mA); e_1 (deg); on request the controller's internal signals (backstepping's e_2…e_5),
// as its table row declares them. Fed once per timer tick
// with a batch of samples; one replot per tick. Follows the newest sample over a rolling window
// (10 s by default) or, after a drag/zoom or "Live" switched off, holds still for inspection
// with a cursor readout; keeps a bounded history; marks every live change with a vertical line.
class PlotPanel : public QWidget {
    Q_OBJECT
  public:
    enum PlotIndex { kTheta, kPressure, kValve, kError, kInternal, kPlotCount };
    static constexpr double kDefaultWindowS = 10.0;
    static constexpr int kMinPlotHeightPx = 100;  // four of them fit a 720 px high window
    static constexpr int kMinRowHeightPx = 100;   // each of e_2…e_5 (the column scrolls)
    static constexpr double kHistoryS = 60.0;     // kept for inspection; older samples are dropped

    explicit PlotPanel(QWidget* parent = nullptr);

    void append(const std::vector<Sample>& batch);
    void refresh();  // follow, autoscale, replot (only if anything changed since the last call)
    void clear();
    void set_two_chamber(bool two_chamber);

    void set_window_s(double seconds);
    double window_s() const;
    // Holds still on [lower, upper] (values autoscaled to it when Autoscale is on), as "Fit all".
    void show_time_range(double lower_s, double upper_s);
    void set_following(bool follow);
    bool following() const;
    void set_internal_visible(bool visible);
    // The controller whose internal signals the last plot shows (rebuilt from its table row).
    void set_controller(ControllerKind kind);

    LivePlot* plot(PlotIndex index) const { return plots_[index]; }
    QVector<double> change_marks_s() const;
    // A run's fault or safety event as a vertical line on every plot (docs/model.md §6).
    enum class Event { FaultOn, FaultOff, Safety };
    void add_event(double t_s, Event event);
    QVector<double> event_marks_s() const;
    // θ as the controller measured it, beside the true θ (for a run with a sensor fault on θ).
    // With an observer, its θ̂ and x̂_v are signals of the Signals menu (hidden by default).
    void set_estimates(bool available);
    void set_measured_theta(bool shown);
    static constexpr int kMeasuredThetaSeries = 2;
    static constexpr int kEstimatedThetaSeries = 3;  // θ̂, the observer's (plot_channels.h)
    static constexpr int kEstimatedXvSeries = 2;     // x̂_v, on the x_v, u plot
    std::uint64_t replots() const { return replots_; }
    double last_time_s() const { return last_t_s_; }
    QLabel* readout() const { return readout_; }
    QWidget* plot_area() const { return area_; }

    // Comparing (plot_panel_compare.cpp): up to LivePlot::kMaxOverlays earlier runs under the
    // current one, by their CSVs' columns; they stay across new runs until cleared.
    // set_overlays draws each in the slot of its index (a null one leaves its slot free),
    // set_overlay just the one.
    void set_overlays(const QList<std::shared_ptr<const RunTrace>>& traces);
    void set_overlay(const RunTrace& trace);
    void clear_overlay();
    QStringList overlay_labels() const;
    // Dashed overlays cost a frame 3-4 ms per plot more than solid ones (gui-bench, 1366×768):
    // while a run streams they are drawn solid (colour and width still tell them apart), dashed
    // once it ends or pauses.
    void set_overlay_dashes(bool dashed);
    static QString short_label(const QString& label);  // what the legends call a run: "Run 2"
    // Two measuring cursors on every plot, snapped to the nearest samples; the readout gives
    // Δt and Δy of every shown series. Cleared (hidden) by clear(), i.e. Reset and a new run.
    void set_measuring(bool on);
    bool measuring() const;
    void set_measure(double a_s, double b_s);
    double measure(int which) const { return measure_s_[which]; }
    // y(B) − y(A) of one series, NaN without both cursors.
    double measure_delta(PlotIndex plot, int series) const;
    QLabel* measure_readout() const { return measure_readout_; }
    QCheckBox* measure_box() const { return measure_; }

    // Which signals each of the four fixed plots shows (plot_panel_signals.cpp): any channel of
    // kPlotChannels in any of them; a channel in another plot than its own goes on that plot's
    // left axis when their units agree, else on its right axis. The default layout is the
    // channels' own plots. The Signals button's menu sets it; a signal shown later draws the
    // kept history too (every plot records every channel).
    void set_signal_shown(PlotIndex plot, int channel, bool shown);
    bool signal_shown(PlotIndex plot, int channel) const;
    void default_signals();
    // The series of `plot` that draws `channel` (-1: none, e.g. the internal plot).
    int series_of(PlotIndex plot, int channel) const { return series_[plot][channel]; }
    QToolButton* signals_button() const { return signals_button_; }

    // At `size` pixels (the plots laid out again at that size, not a scaled bitmap); an empty
    // size: as on the screen.
    bool export_png(const QString& path, QString* error, QSize size = {}) const;
    bool export_pdf(const QString& path, QString* error) const;
    // The visible plots as vectors, one page the size of the plot area.
    void paint_plots(QCPPainter& painter, double sx, double sy) const;
    bool draw_pdf(QIODevice& device) const;

  private:
    static constexpr int kFixedPlots = kInternal;  // θ, p, x_v, e_1: the ones signals can join
    static constexpr int kMaxChannels = 16;
    // The constructor's steps, in the order the widgets are made (their tab order).
    void make_plots();
    QPushButton* make_controls();
    void lay_out(QPushButton* fit);
    void connect_controls(QPushButton* fit);
    void add_signal_choices();
    void apply_signal_visibility();
    void show_cursor(double t_s);
    void sync_time_range(double lower_s, double upper_s);
    void wire(LivePlot* plot);
    void label_internal();
    void update_measure_readout();

    QList<LivePlot*> plots_;
    QWidget* area_;
    QDoubleSpinBox* window_;
    QToolButton* live_;
    QCheckBox* autoscale_;
    QCheckBox* internal_;
    QVBoxLayout* plots_layout_ = nullptr;
    ControllerKind controller_ = ControllerKind::Backstepping;
    QLabel* readout_;
    QCheckBox* measure_ = nullptr;
    QLabel* measure_readout_ = nullptr;
    double measure_s_[2] = {0.0, 0.0};
    QToolButton* signals_button_ = nullptr;
    QAction* signal_actions_[kPlotCount][kMaxChannels] = {};
    int series_[kPlotCount][kMaxChannels];  // see series_of
    bool chosen_[kPlotCount][kMaxChannels] = {};
    bool two_chamber_ = true;      // p1, p2 exist
    bool estimates_ = false;       // an observer runs: its estimates may be shown (set_estimates)
    bool measured_theta_ = false;  // the measured θ differs from the true one (set_measured_theta)
    QList<std::shared_ptr<const RunTrace>>
        overlays_;                // re-applied when the internal plot is rebuilt
    bool overlay_dashes_ = true;  // set_overlay_dashes
    void apply_overlay(PlotIndex plot);
    double last_t_s_ = 0.0;
    bool have_samples_ = false;
    std::uint32_t generation_ = 0;
    bool dirty_ = true;
    bool syncing_ = false;
    std::uint64_t replots_ = 0;
};

}  // namespace hil::ui
