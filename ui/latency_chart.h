#pragma once

#include <QChartView>

#include "rt_worker/live_latency.h"

class QLineSeries;
class QValueAxis;
class QLogValueAxis;

namespace hil::ui {

// The wake-up latency histogram of the status panel (Qt Charts): periods per latency bin on a
// log scale, so the tail shows beside the bulk; bins adapt to the spread (about 60 of them).
class LatencyChart : public QChartView {
    Q_OBJECT
  public:
    explicit LatencyChart(QWidget* parent = nullptr);
    void show_histogram(const rt::LiveLatency::Snapshot& snapshot);
    void clear();

  private:
    QLineSeries* series_;
    QValueAxis* x_;
    QLogValueAxis* y_;
};

}  // namespace hil::ui
