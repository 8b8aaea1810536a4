#include "ui/xy_plot.h"

#include <qcustomplot.h>

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "ui/column_display.h"
#include "ui/live_plot.h"
#include "ui/plot_colors.h"
#include "ui/plot_panel.h"
#include "ui/run_trace.h"

namespace hil::ui {

namespace {

QVector<double> shown(const QVector<double>& values, double scale) {
    QVector<double> out(values);
    if (scale != 1.0)
        for (double& v : out) v *= scale;
    return out;
}

// The columns drawn in the units the plots use (column_display.h).
void set_curve(QCPCurve* curve, const RunTrace* trace, const QString& x, const QString& y) {
    const QVector<double>* xs = trace ? trace->values(x) : nullptr;
    const QVector<double>* ys = trace ? trace->values(y) : nullptr;
    if (!xs || !ys) {
        curve->data()->clear();
        return;
    }
    QVector<double> order(xs->size());
    for (qsizetype i = 0; i < order.size(); ++i) order[i] = static_cast<double>(i);
    curve->setData(order, shown(*xs, column_display(x).scale), shown(*ys, column_display(y).scale),
                   true);
}

void fill_columns(QComboBox* box, const QStringList& columns) {
    box->clear();
    for (const QString& c : columns) box->addItem(column_display(c).label, c);
    box->setToolTip("the CSV's column; drawn in the plots' units");
}

}  // namespace

XyPlot::XyPlot(QWidget* parent)
    : QWidget(parent),
      x_(new QComboBox(this)),
      y_(new QComboBox(this)),
      source_(new QLabel("no run yet", this)),
      plot_(new QCustomPlot(this)) {
    x_->setObjectName("xy_x");
    y_->setObjectName("xy_y");
    plot_->setObjectName("xy_plot");
    plot_->setMinimumSize(200, 160);
    plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    const QColor current = plot_colors::kBlue;
    for (int slot = 0; slot < LivePlot::kMaxOverlays; ++slot) {
        auto* overlay = new QCPCurve(plot_->xAxis, plot_->yAxis);
        QPen pen = LivePlot::overlay_pen(current, Qt::SolidLine, slot);
        pen.setWidthF(1.3);
        overlay->setPen(pen);
        overlay->setVisible(false);
        overlay->removeFromLegend();
        overlay_curves_ << overlay;
    }
    curve_ = new QCPCurve(plot_->xAxis, plot_->yAxis);
    curve_->setPen(QPen(current, 1.3));
    curve_->setName("now");
    plot_->legend->setVisible(false);
    plot_->legend->setFont(font());
    plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignLeft);
    source_->setWordWrap(true);
    auto* row = new QHBoxLayout;
    row->addWidget(new QLabel("x", this));
    row->addWidget(x_, 1);
    row->addWidget(new QLabel("y", this));
    row->addWidget(y_, 1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(row);
    layout->addWidget(source_);
    layout->addWidget(plot_, 1);
    connect(x_, &QComboBox::currentTextChanged, this, &XyPlot::redraw);
    connect(y_, &QComboBox::currentTextChanged, this, &XyPlot::redraw);
}

XyPlot::~XyPlot() = default;

QString XyPlot::x_column_name() const { return x_->currentData().toString(); }
QString XyPlot::y_column_name() const { return y_->currentData().toString(); }

void XyPlot::set_run(const RunTrace& trace) {
    run_ = std::make_unique<RunTrace>(trace);
    const QString x = x_->currentIndex() < 0 ? QString("x_v_m") : x_column_name();
    const QString y = y_->currentIndex() < 0 ? QString("p_L_Pa") : y_column_name();
    {
        const QSignalBlocker bx(x_), by(y_);
        fill_columns(x_, trace.columns);
        fill_columns(y_, trace.columns);
    }
    choose(x, y);
}

void XyPlot::set_overlays(const QList<std::shared_ptr<const RunTrace>>& traces) {
    overlays_ = traces.mid(0, LivePlot::kMaxOverlays);
    redraw();
}

void XyPlot::choose(const QString& x_column, const QString& y_column) {
    const QSignalBlocker bx(x_), by(y_);
    if (x_->findData(x_column) >= 0) x_->setCurrentIndex(x_->findData(x_column));
    if (y_->findData(y_column) >= 0) y_->setCurrentIndex(y_->findData(y_column));
    redraw();
}

void XyPlot::redraw() {
    const QString x = x_column_name(), y = y_column_name();
    set_curve(curve_, run_.get(), x, y);
    QStringList overlaid;
    for (int slot = 0; slot < overlay_curves_.size(); ++slot) {
        QCPCurve* curve = overlay_curves_[slot];
        const RunTrace* trace = overlays_.value(slot).get();
        set_curve(curve, trace, x, y);
        curve->setVisible(trace);
        curve->removeFromLegend();
        if (!trace) continue;
        curve->setName(PlotPanel::short_label(trace->label));
        curve->addToLegend();
        overlaid << trace->label;
    }
    plot_->legend->setVisible(!overlaid.isEmpty());
    plot_->xAxis->setLabel(column_display(x).label);
    plot_->yAxis->setLabel(column_display(y).label);
    source_->setText(
        run_
            ? run_->label + (overlaid.isEmpty() ? QString() : " · overlaid: " + overlaid.join("; "))
            : QString("no run yet"));
    plot_->rescaleAxes();
    plot_->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace hil::ui
