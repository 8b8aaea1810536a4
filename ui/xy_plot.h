#pragma once

#include <QList>
#include <QWidget>
#include <memory>

class QComboBox;
class QCPCurve;
class QCustomPlot;
class QLabel;

namespace hil::ui {

struct RunTrace;

// The XY dock: any column of a run's CSV against any other (p_L vs x_v, θ vs θ̇, ...), in the
// plots' units (θ in degrees, pressures in MPa, x_v in mm), as a curve in time order; the overlaid
// runs (up to four) under it, each in its slot's pen as on the time plots, named in a legend.
class XyPlot : public QWidget {
    Q_OBJECT
  public:
    explicit XyPlot(QWidget* parent = nullptr);
    ~XyPlot() override;

    void set_run(const RunTrace& trace);
    void set_overlays(const QList<std::shared_ptr<const RunTrace>>& traces);  // empty: none
    void choose(const QString& x_column, const QString& y_column);

    // The chosen CSV columns (the combos show them as "p_L [MPa]", the column as item data).
    QString x_column_name() const;
    QString y_column_name() const;
    QComboBox* x_column() const { return x_; }
    QComboBox* y_column() const { return y_; }
    QCPCurve* curve() const { return curve_; }
    QCPCurve* overlay_curve(int slot = 0) const { return overlay_curves_.value(slot, nullptr); }
    QCustomPlot* plot() const { return plot_; }

  private:
    void redraw();

    QComboBox* x_;
    QComboBox* y_;
    QLabel* source_;
    QCustomPlot* plot_;
    QCPCurve* curve_;
    QList<QCPCurve*> overlay_curves_;  // one per slot
    std::unique_ptr<RunTrace> run_;
    QList<std::shared_ptr<const RunTrace>> overlays_;
};

}  // namespace hil::ui
