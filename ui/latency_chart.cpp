#include "ui/latency_chart.h"

#include <QLineSeries>
#include <QLogValueAxis>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "ui/plot_colors.h"

namespace hil::ui {

namespace {
constexpr double kEmptyBin = 0.5;  // drawn for a bin with no period (a log axis has no 0)
constexpr int kTargetBins = 60;
}  // namespace

LatencyChart::LatencyChart(QWidget* parent)
    // The chart goes in through the constructor: QChartView(parent) makes a default chart, and
    // setChart() releases (does not delete) the one it replaces: 88 kB would leak per window
    // (LeakSanitizer would report it in every ui_ suite under the asan preset).
    : QChartView(new QChart, parent),
      series_(new QLineSeries),
      x_(new QValueAxis),
      y_(new QLogValueAxis) {
    QChart* chart = this->chart();
    chart->legend()->hide();
    chart->setMargins(QMargins(2, 2, 2, 2));
    chart->setBackgroundRoundness(0);
    chart->addSeries(series_);
    QPen pen(plot_colors::kBlue);
    pen.setWidthF(1.5);
    series_->setPen(pen);
    x_->setTitleText("wake-up latency [µs]");
    x_->setLabelFormat("%g");
    y_->setTitleText("periods");
    y_->setBase(10);
    y_->setLabelFormat("%g");
    QFont small = font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    for (QAbstractAxis* axis : {static_cast<QAbstractAxis*>(x_), static_cast<QAbstractAxis*>(y_)}) {
        axis->setLabelsFont(small);
        axis->setTitleFont(small);
    }
    chart->addAxis(x_, Qt::AlignBottom);
    chart->addAxis(y_, Qt::AlignLeft);
    series_->attachAxis(x_);
    series_->attachAxis(y_);
    setRenderHint(QPainter::Antialiasing);
    setMinimumHeight(150);
    clear();
}

void LatencyChart::clear() {
    series_->clear();
    x_->setRange(0, 50);
    y_->setRange(kEmptyBin, 10);
}

void LatencyChart::show_histogram(const rt::LiveLatency::Snapshot& s) {
    if (s.count == 0) {
        clear();
        return;
    }
    // Span: up to the max (within the histogram), at least 20 µs; bins of whole µs.
    const double max_us = static_cast<double>(s.max_ns) * 1e-3;
    const int span_us = std::clamp(static_cast<int>(std::ceil(max_us)) + 1, 20,
                                   static_cast<int>(rt::LiveLatency::kBuckets));
    const int bin_us = std::max(1, (span_us + kTargetBins - 1) / kTargetBins);
    QList<QPointF> points;
    double peak = 1.0;
    for (int start = 0; start < span_us; start += bin_us) {
        std::uint64_t n = 0;
        for (int b = start; b < std::min(start + bin_us, span_us); ++b)
            n += s.buckets[static_cast<std::size_t>(b)];
        const double y = n ? static_cast<double>(n) : kEmptyBin;
        peak = std::max(peak, y);
        points << QPointF(start, y) << QPointF(start + bin_us, y);  // a step: flat across the bin
    }
    series_->replace(points);
    x_->setRange(0, span_us);
    x_->applyNiceNumbers();
    y_->setRange(kEmptyBin, std::pow(10.0, std::ceil(std::log10(peak * 1.5))));
}

}  // namespace hil::ui
