#include "ui/xy_plot.h"

#include <qcustomplot.h>

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "ui/run_trace.h"

namespace hil::ui {

namespace {

void set_curve(QCPCurve* curve, const RunTrace* trace, const QString& x, const QString& y) {
    const QVector<double>* xs = trace ? trace->values(x) : nullptr;
    const QVector<double>* ys = trace ? trace->values(y) : nullptr;
    if (!xs || !ys) {
        curve->data()->clear();
        return;
    }
    QVector<double> order(xs->size());
    for (qsizetype i = 0; i < order.size(); ++i) order[i] = static_cast<double>(i);
    curve->setData(order, *xs, *ys, true);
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
    overlay_curve_ = new QCPCurve(plot_->xAxis, plot_->yAxis);
    overlay_curve_->setPen(QPen(QColor(31, 102, 196, 85), 2.2));
    curve_ = new QCPCurve(plot_->xAxis, plot_->yAxis);
    curve_->setPen(QPen(QColor(31, 102, 196), 1.3));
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

void XyPlot::set_run(const RunTrace& trace) {
    run_ = std::make_unique<RunTrace>(trace);
    const QString x = x_->currentText().isEmpty() ? QString("x_v_m") : x_->currentText();
    const QString y = y_->currentText().isEmpty() ? QString("p_L_Pa") : y_->currentText();
    {
        const QSignalBlocker bx(x_), by(y_);
        x_->clear();
        y_->clear();
        x_->addItems(trace.columns);
        y_->addItems(trace.columns);
    }
    choose(x, y);
}

void XyPlot::set_overlay(const RunTrace* trace) {
    overlay_ = trace ? std::make_unique<RunTrace>(*trace) : nullptr;
    redraw();
}

void XyPlot::choose(const QString& x_column, const QString& y_column) {
    const QSignalBlocker bx(x_), by(y_);
    if (x_->findText(x_column) >= 0) x_->setCurrentText(x_column);
    if (y_->findText(y_column) >= 0) y_->setCurrentText(y_column);
    redraw();
}

void XyPlot::redraw() {
    const QString x = x_->currentText(), y = y_->currentText();
    set_curve(curve_, run_.get(), x, y);
    set_curve(overlay_curve_, overlay_.get(), x, y);
    plot_->xAxis->setLabel(x);
    plot_->yAxis->setLabel(y);
    source_->setText(run_ ? run_->label + (overlay_ ? " · overlay (faded): " + overlay_->label : "")
                          : QString("no run yet"));
    plot_->rescaleAxes();
    plot_->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace hil::ui
