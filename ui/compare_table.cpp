#include "ui/compare_table.h"

#include <QHeaderView>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "ui/live_plot.h"
#include "ui/plot_panel.h"

namespace hil::ui {

namespace {

QString number(double v, double scale = 1.0) {
    return std::isfinite(v) ? QString::number(v * scale, 'g', 4) : QString("—");
}

}  // namespace

CompareTable::CompareTable(QWidget* parent)
    : QWidget(parent), table_(new QTableWidget(1, kColumns, this)) {
    table_->setObjectName("compare_table");
    table_->setHorizontalHeaderLabels({"Run", "rms e [°]", "max e [°]", "ss max e [°]", "rise [ms]",
                                       "overshoot [%]", "settling [ms]", "ss error [°]"});
    table_->setVerticalHeaderLabels({"now"});
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionMode(QAbstractItemView::NoSelection);
    // The figures whole, the labels (long: config, controller, gains) in the width left, elided
    // (their tooltip has them whole): five rows of labels never push the figures out of view.
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(kRun, QHeaderView::Stretch);
    table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    table_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    table_->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(table_);
    fill(0, Row{"(no run yet)", {}, {}}, false);
    set_overlays({});
}

void CompareTable::fill(int row, const Row& r, bool overlay) {
    QString cells[kColumns];
    for (QString& c : cells) c = "—";
    cells[kRun] = r.label;
    if (r.metrics) {
        cells[kRms] = number(r.metrics->rms_error_deg);
        cells[kMax] = number(r.metrics->max_error_deg);
        cells[kSsMax] = number(r.metrics->ss_max_error_deg);
    }
    if (r.step && r.step->valid) {
        cells[kRise] = number(r.step->rise_time_s, 1e3);
        cells[kOvershoot] = number(r.step->overshoot_pct);
        cells[kSettling] = number(r.step->settling_time_s, 1e3);
        cells[kSsError] = number(r.step->ss_error_deg);
    }
    for (int c = 0; c < kColumns; ++c) {
        auto* item = new QTableWidgetItem(cells[c]);
        if (c == kRun) item->setToolTip(r.label);
        if (overlay)  // named in the colour of the overlay's θ line
            item->setForeground(c == kRun ? LivePlot::overlay_color(r.slot) : QColor(90, 90, 90));
        table_->setItem(row, c, item);
    }
}

void CompareTable::set_current(const Row& row) {
    fill(0, row, false);
    show_step_columns();
}

void CompareTable::show_step_columns() {
    // The step figures only when a run has them: the labels keep the room otherwise.
    bool any = false;
    for (int r = 0; r < table_->rowCount(); ++r) {
        const QTableWidgetItem* item = table_->item(r, kRise);
        any = any || (item && item->text() != "—") ||
              (table_->item(r, kSsError) && table_->item(r, kSsError)->text() != "—");
    }
    for (int c = kRise; c <= kSsError; ++c) table_->setColumnHidden(c, !any);
}

void CompareTable::set_overlays(const QList<Row>& rows) {
    table_->setRowCount(1 + static_cast<int>(rows.size()));
    QStringList headers{"now"};
    for (int i = 0; i < rows.size(); ++i) {
        headers << PlotPanel::short_label(rows[i].label);
        fill(i + 1, rows[i], true);
    }
    table_->setVerticalHeaderLabels(headers);
    table_->setFixedHeight(table_->horizontalHeader()->sizeHint().height() +
                           table_->rowCount() * table_->verticalHeader()->defaultSectionSize() + 4);
    show_step_columns();
    setVisible(!rows.isEmpty());
}

}  // namespace hil::ui
