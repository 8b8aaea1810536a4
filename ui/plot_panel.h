#pragma once

#include <QList>
#include <QWidget>
#include <cstdint>
#include <vector>

#include "core/controllers/controller_info.h"
#include "core/sample.h"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QToolButton;
class QVBoxLayout;

namespace hil::ui {

class LivePlot;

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
    static constexpr double kHistoryS = 60.0;  // kept for inspection; older samples are dropped

    explicit PlotPanel(QWidget* parent = nullptr);

    void append(const std::vector<Sample>& batch);
    void refresh();  // follow, autoscale, replot (only if anything changed since the last call)
    void clear();
    void set_two_chamber(bool two_chamber);

    void set_window_s(double seconds);
    double window_s() const;
    void set_following(bool follow);
    bool following() const;
    void set_internal_visible(bool visible);
    // The controller whose internal signals the last plot shows (rebuilt from its table row).
    void set_controller(ControllerKind kind);

    LivePlot* plot(PlotIndex index) const { return plots_[index]; }
    QVector<double> change_marks_s() const;
    std::uint64_t replots() const { return replots_; }
    double last_time_s() const { return last_t_s_; }
    QLabel* readout() const { return readout_; }
    QWidget* plot_area() const { return area_; }

    bool export_png(const QString& path, QString* error) const;
    bool export_pdf(const QString& path, QString* error) const;

  private:
    void show_cursor(double t_s);
    void sync_time_range(double lower_s, double upper_s);
    void wire(LivePlot* plot);
    void label_internal();

    QList<LivePlot*> plots_;
    QWidget* area_;
    QDoubleSpinBox* window_;
    QToolButton* live_;
    QCheckBox* autoscale_;
    QCheckBox* internal_;
    QVBoxLayout* plots_layout_ = nullptr;
    ControllerKind controller_ = ControllerKind::Backstepping;
    QLabel* readout_;
    double last_t_s_ = 0.0;
    bool have_samples_ = false;
    std::uint32_t generation_ = 0;
    bool dirty_ = true;
    bool syncing_ = false;
    std::uint64_t replots_ = 0;
};

}  // namespace hil::ui
