#include "ui/runs_panel.h"

#include <QDir>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include "ui/live_plot.h"
#include "ui/run_history.h"

namespace hil::ui {

namespace {

QString outcome_text(const RunRecord& r) {
    if (!r.summary) return r.from_disk ? "from disk" : "—";
    switch (r.summary->outcome) {
        case app::RunOutcome::Completed:
            return "finished";
        case app::RunOutcome::Interrupted:
            return "stopped";
        case app::RunOutcome::NonFinite:
            return "failed";
        case app::RunOutcome::CsvFailed:
            return "CSV incomplete";
        case app::RunOutcome::Failed:
            return "could not run";
        case app::RunOutcome::SafetyStop:
            return "safety stop";
        case app::RunOutcome::DaqFailed:
            return "DAQ failed";
        case app::RunOutcome::PlantFailed:
            return "plant failed";
    }
    return {};
}

}  // namespace

RunsPanel::RunsPanel(RunHistory& history, QWidget* parent)
    : QWidget(parent),
      history_(history),
      table_(new QTableWidget(0, 5, this)),
      keep_(new QSpinBox(this)),
      export_(new QPushButton("Export CSV…", this)),
      overlay_(new QPushButton("Overlay", this)),
      open_csv_(new QPushButton("Open CSV…", this)),
      no_overlay_(new QPushButton("No overlay", this)),
      folder_button_(new QPushButton("Folder…", this)),
      folder_(new QLabel(this)) {
    table_->setHorizontalHeaderLabels({"Run", "Outcome", "Rows", "rms / ss max e [°]", "Exported"});
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    table_->verticalHeader()->hide();
    // The Run column names the run by its config, controller and gains: wide, and the user's to
    // widen (the full label is its tooltip too).
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Interactive);
    table_->horizontalHeader()->resizeSection(0, 320);
    table_->setHorizontalScrollMode(QAbstractItemView::ScrollPerPixel);
    keep_->setRange(1, RunHistory::kMaxCapacity);
    keep_->setValue(history.capacity());
    keep_->setKeyboardTracking(false);
    keep_->setToolTip(
        "older runs are dropped (their files deleted); you are asked first about a "
        "run that was never exported");
    folder_->setWordWrap(true);
    folder_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    export_->setToolTip("copy the selected run's CSV to a file of your choice");
    folder_button_->setToolTip("where runs are recorded");
    overlay_->setToolTip(
        "draw the selected run under the current one (up to four), its figures beside the "
        "current's; on an overlaid run: remove its overlay");
    open_csv_->setToolTip(
        "a run's CSV from disk (as hilbench --batch --csv writes it), as the overlay");
    no_overlay_->setToolTip("remove every overlay from the plots");

    auto* row = new QHBoxLayout;
    row->addWidget(new QLabel("Keep the last", this));
    row->addWidget(keep_);
    row->addWidget(new QLabel("runs", this));
    row->addStretch();
    row->addWidget(export_);
    auto* folder_row = new QHBoxLayout;
    folder_row->addWidget(folder_, 1);
    folder_row->addWidget(folder_button_);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* compare_row = new QHBoxLayout;
    compare_row->addWidget(overlay_);
    compare_row->addWidget(open_csv_);
    compare_row->addWidget(no_overlay_);
    compare_row->addStretch();
    layout->addWidget(table_, 1);
    layout->addLayout(compare_row);
    layout->addLayout(row);
    layout->addLayout(folder_row);

    connect(&history_, &RunHistory::changed, this, &RunsPanel::refresh);
    connect(export_, &QPushButton::clicked, this, [this] {
        if (selected() >= 0) emit export_requested(selected());
    });
    connect(overlay_, &QPushButton::clicked, this, [this] {
        if (selected() >= 0) emit overlay_requested(selected());
    });
    connect(open_csv_, &QPushButton::clicked, this, &RunsPanel::open_csv_requested);
    connect(no_overlay_, &QPushButton::clicked, this, &RunsPanel::clear_overlay_requested);
    connect(keep_, &QSpinBox::valueChanged, this, &RunsPanel::keep_requested);
    connect(folder_button_, &QPushButton::clicked, this, &RunsPanel::folder_requested);
    connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
        export_->setEnabled(selected() >= 0);
        update_overlay_button();
    });
    // Queued: the rename rebuilds the rows, which must wait until the delegate has closed the
    // editor it is committing from.
    connect(table_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
        if (refreshing_ || item->column() != 0) return;
        QMetaObject::invokeMethod(
            this,
            [this, row = item->row(), text = item->text()] { emit rename_requested(row, text); },
            Qt::QueuedConnection);
    });
    refresh();
}

void RunsPanel::set_folder(const QString& folder) {
    folder_->setText("Recordings: " + QDir::toNativeSeparators(folder));
}

int RunsPanel::selected() const {
    const auto rows = table_->selectionModel()->selectedRows();
    return rows.isEmpty() ? -1 : rows.front().row();
}

void RunsPanel::select(int index) { table_->selectRow(index); }

void RunsPanel::set_overlaid(const QStringList& csv_paths) {
    overlaid_ = csv_paths;
    refresh();
}

void RunsPanel::update_overlay_button() {
    const int index = selected();
    overlay_->setEnabled(index >= 0);
    const bool on = index >= 0 && overlaid_.contains(history_.runs()[index].csv_path);
    overlay_->setText(on ? "Remove overlay" : "Overlay");
}

void RunsPanel::refresh() {
    refreshing_ = true;
    const int keep_selected = selected();
    const QList<RunRecord>& runs = history_.runs();
    table_->setRowCount(static_cast<int>(runs.size()));
    for (int i = 0; i < runs.size(); ++i) {
        const RunRecord& r = runs[i];
        const QString rows = r.summary ? QString::number(r.summary->csv_rows) : QString("—");
        const std::optional<RunMetrics> m =
            r.summary ? std::optional<RunMetrics>(r.summary->metrics()) : r.disk_metrics;
        const QString metrics = m ? QString("%1 / %2")
                                        .arg(m->rms_error_deg, 0, 'g', 3)
                                        .arg(m->ss_max_error_deg, 0, 'g', 3)
                                  : QString("—");
        const QString cells[5] = {r.label, outcome_text(r), rows, metrics,
                                  r.from_disk  ? QString("—")
                                  : r.exported ? "yes"
                                               : "no"};
        const int slot = static_cast<int>(overlaid_.indexOf(r.csv_path));
        for (int c = 0; c < 5; ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            item->setToolTip(c == 0 ? r.label + "\n" + r.csv_path +
                                          "\n(double-click or F2: your own label)"
                                    : r.csv_path);
            if (c != 0) item->setFlags(item->flags() & ~Qt::ItemIsEditable);
            if (c == 0 && slot >= 0) {
                QFont bold = item->font();
                bold.setBold(true);
                item->setFont(bold);
                item->setForeground(LivePlot::overlay_color(slot));
            }
            table_->setItem(i, c, item);
        }
    }
    const QSignalBlocker block(keep_);
    keep_->setValue(history_.capacity());
    if (keep_selected >= 0 && keep_selected < runs.size()) select(keep_selected);
    export_->setEnabled(selected() >= 0);
    update_overlay_button();
    refreshing_ = false;
}

}  // namespace hil::ui
