#pragma once

#include <QList>
#include <QString>
#include <QWidget>
#include <optional>

#include "core/metrics.h"
#include "core/step_response.h"

class QTableWidget;

namespace hil::ui {

// Above the plots while overlays are shown: the current run's and each overlaid run's labels and
// figures, one row each (error metrics; rise, overshoot, settling, ss error for a step); an
// overlay's label in the colour its lines have on the plots.
class CompareTable : public QWidget {
    Q_OBJECT
  public:
    struct Row {
        QString label;
        std::optional<RunMetrics> metrics;  // none yet (a run going on)
        std::optional<StepResponse> step;   // a step or square reference's response
        int slot = 0;                       // an overlay's: its colour (LivePlot::overlay_color)
    };
    enum Column { kRun, kRms, kMax, kSsMax, kRise, kOvershoot, kSettling, kSsError, kColumns };

    explicit CompareTable(QWidget* parent = nullptr);

    void set_current(const Row& row);
    void set_overlays(const QList<Row>& rows);  // none: hidden
    QTableWidget* table() const { return table_; }

  private:
    void fill(int row, const Row& values, bool overlay);
    void show_step_columns();
    QTableWidget* table_;
};

}  // namespace hil::ui
