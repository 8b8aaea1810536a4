#include "identify_dialog.h"

#include <qcustomplot.h>

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QTableWidget>
#include <QVBoxLayout>

#include "app/sweep_pool.h"
#include "core/units.h"
#include "ui/exact_spin_box.h"

namespace hil::ui {

namespace {

QString number(double v) { return QString::number(v, 'g', 6); }

}  // namespace

IdentifyDialog::IdentifyDialog(const RunConfig& base, const QString& folder, QWidget* parent)
    : QDialog(parent), base_(base), folder_(folder) {
    setWindowTitle("Identify the plant from a recording");
    const auto file_row = [](QLineEdit* field, QPushButton* browse) {
        auto* row = new QHBoxLayout;
        row->addWidget(field, 1);
        row->addWidget(browse);
        return row;
    };
    recording_ = new QLineEdit;
    recording_->setPlaceholderText("a run's CSV with t_s, u_A, theta_deg (docs/identify.md)");
    auto* browse = new QPushButton("Browse…");
    validation_ = new QLineEdit;
    validation_->setPlaceholderText("optional: a second recording to check the fit on");
    auto* browse_validation = new QPushButton("Browse…");
    segment_ = new ExactSpinBox(1.0);
    segment_->setRange(app::kSegmentRange.min, app::kSegmentRange.max);
    segment_->setDecimals(3);
    segment_->setSuffix(" s");
    segment_->set_label("segment");
    segment_->set_si(app::IdentifyRequest().segment_s);
    segment_->setToolTip(
        "multiple shooting: each segment is simulated from the recorded state "
        "at its start (identify --segment)");
    params_ = new QLineEdit(app::IdentifyRequest().params.join(','));
    params_->setToolTip(
        "plant parameters, offset.CHANNEL and delay[:N], comma-separated, as identify --params");
    label_ =
        new QLabel("Multiple shooting from the window's plant parameters, as hilbench identify.");
    label_->setWordWrap(true);
    // The result's words (status, fits, validation, flagged pairs) scroll in a fixed height:
    // grown with them, the label pushed the plot over the rows below it.
    auto* label_area = new QScrollArea;
    label_area->setWidget(label_);
    label_area->setWidgetResizable(true);
    label_area->setFrameShape(QFrame::NoFrame);
    label_area->setFixedHeight(fontMetrics().lineSpacing() * 6 + 4);
    label_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    table_ = new QTableWidget(0, 5);
    table_->setHorizontalHeaderLabels({"parameter", "start", "estimate", "std. error", "95 %"});
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    // Rows of one line, so the default five parameters show without scrolling.
    table_->verticalHeader()->setDefaultSectionSize(fontMetrics().lineSpacing() + 6);
    table_->setMinimumHeight((fontMetrics().lineSpacing() + 6) * 7);
    plot_ = new QCustomPlot;
    plot_->setMinimumSize(560, 220);
    plot_->xAxis->setLabel("t [s]");
    plot_->yAxis->setLabel("θ [deg]");
    plot_->legend->setVisible(false);  // until there is something to name
    also_model_ = new QCheckBox("also into the controller's model");
    also_model_->setToolTip(
        "where the controller's model has values of its own; otherwise it "
        "follows the plant anyway");
    start_ = new QPushButton("Fit");
    cancel_ = new QPushButton("Cancel");
    apply_ = new QPushButton("Apply");
    apply_->setEnabled(false);
    // Enter in the fields fits. A dialog's buttons are auto-default, and Browse…, the first of
    // them, took Enter for itself (it opened the file dialog over a typed path).
    for (QPushButton* b : {browse, browse_validation, start_, cancel_, apply_})
        b->setAutoDefault(false);
    start_->setDefault(true);
    auto* form = new QFormLayout;
    form->addRow("Recording", file_row(recording_, browse));
    form->addRow("Parameters", params_);
    form->addRow("Segment", segment_);
    form->addRow("Validate on", file_row(validation_, browse_validation));
    // Cancel stops the work at its next iteration (what it has so far stays); idle, it closes.
    QDialogButtonBox* buttons = work_.buttons(this, start_, cancel_, apply_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(label_area);
    layout->addWidget(table_);
    layout->addWidget(plot_, 1);
    layout->addWidget(also_model_);
    layout->addWidget(buttons);
    connect(browse, &QPushButton::clicked, this,
            [this] { this->browse(recording_, "Recording to fit"); });
    connect(browse_validation, &QPushButton::clicked, this,
            [this] { this->browse(validation_, "Recording to validate on"); });
    connect(start_, &QPushButton::clicked, this, &IdentifyDialog::start);
    connect(apply_, &QPushButton::clicked, this, [this] {
        if (!outcome_) return;
        emit applied(outcome_->fit.estimates, also_model_->isChecked(), recording_->text());
        accept();
    });
}

void IdentifyDialog::browse(QLineEdit* field, const QString& title) {
    const QString from =
        field->text().isEmpty() ? folder_ : QFileInfo(field->text()).absolutePath();
    const QString path = QFileDialog::getOpenFileName(this, title, from, "CSV (*.csv)");
    if (!path.isEmpty()) field->setText(path);
}

void IdentifyDialog::start() {
    app::IdentifyRequest request;
    request.recording = recording_->text().trimmed();
    request.base = base_;
    request.base_name = "the window's config";
    request.params = params_->text().split(',', Qt::SkipEmptyParts);
    for (QString& p : request.params) p = p.trimmed();
    request.jobs = app::all_cores();
    request.validate = validation_->text().trimmed();
    request.segment_s = segment_->si();
    if (request.recording.isEmpty()) {
        label_->setText("Choose a recording first (Browse…).");
        return;
    }
    outcome_.reset();
    start_->setEnabled(false);
    apply_->setEnabled(false);
    for (QWidget* w : std::initializer_list<QWidget*>{recording_, params_, validation_, segment_})
        w->setEnabled(false);
    label_->setText("Fitting " + QFileInfo(request.recording).fileName() + "…");
    // The worker reads only its own copy of the request and posts copies to this dialog's
    // thread; work_ cancels and joins it when the dialog goes.
    work_.start([this, request] {
        QStringList errors;
        auto outcome = app::identify(
            request,
            [this](const app::IdentifyProgress& p) {
                QMetaObject::invokeMethod(
                    this, [this, p] { on_progress(p); }, Qt::QueuedConnection);
            },
            work_.cancel_flag(), &errors);
        QMetaObject::invokeMethod(
            this,
            [this, outcome = std::move(outcome), errors]() mutable {
                on_finished(std::move(outcome), errors);
            },
            Qt::QueuedConnection);
    });
}

void IdentifyDialog::on_progress(const app::IdentifyProgress& p) {
    if (!work_.running()) return;
    label_->setText(QString("delay %1 periods: iteration %2, %3 evaluations, cost %4")
                        .arg(p.delay)
                        .arg(p.iteration)
                        .arg(p.evaluations)
                        .arg(p.cost, 0, 'g', 6));
}

void IdentifyDialog::on_finished(std::optional<app::IdentifyOutcome> outcome,
                                 const QStringList& errors) {
    work_.finish();
    start_->setEnabled(true);
    for (QWidget* w : std::initializer_list<QWidget*>{recording_, params_, validation_, segment_})
        w->setEnabled(true);
    outcome_ = std::move(outcome);
    if (!outcome_) {
        label_->setText(work_.cancelled() ? QString("Cancelled before the first fit finished.")
                                          : "Refused: " + errors.join("\n"));
    } else {
        show_outcome(*outcome_);
        // A fit that did not converge can still be applied: the report says how far it got.
        apply_->setEnabled(outcome_->fit.stopped != "cancelled");
    }
    emit finished_fitting();
}

void IdentifyDialog::show_outcome(const app::IdentifyOutcome& o) {
    const ident::Result& r = o.fit;
    table_->setRowCount(static_cast<int>(r.estimates.size()));
    for (int i = 0; i < table_->rowCount(); ++i) {
        const ident::Estimate& e = r.estimates[static_cast<std::size_t>(i)];
        const QStringList cells{QString::fromStdString(e.name), number(e.start), number(e.value),
                                number(e.std_error),
                                "[" + number(e.low95) + ", " + number(e.high95) + "]"};
        for (int c = 0; c < cells.size(); ++c)
            table_->setItem(i, c, new QTableWidgetItem(cells[c]));
    }
    QStringList fits;
    for (const ident::ChannelFit& c : r.channels)
        fits << QString("%1 %2 %").arg(ident::channel_info(c.channel).column,
                                       QString::number(c.nrmse_percent, 'f', 2));
    QStringList pairs;
    for (std::size_t i = 0; i < r.correlation.size(); ++i)
        for (std::size_t j = i + 1; j < r.correlation.size(); ++j)
            if (std::abs(r.correlation[i][j]) > 0.95)
                pairs << QString("%1/%2 (%3)")
                             .arg(QString::fromStdString(r.estimates[i].name),
                                  QString::fromStdString(r.estimates[j].name))
                             .arg(r.correlation[i][j], 0, 'f', 3);
    QStringList validated;
    if (o.validation) {
        for (std::size_t i = 0; i < o.validation->shooting.size(); ++i) {
            const ident::ChannelFit& c = o.validation->shooting[i];
            validated << QString("%1 %2 % (free run %3 %)")
                             .arg(ident::channel_info(c.channel).column,
                                  QString::number(c.nrmse_percent, 'f', 2),
                                  i < o.validation->free_run.size()
                                      ? QString::number(o.validation->free_run[i].nrmse_percent,
                                                        'f', 2)
                                      : QString("—"));
        }
    }
    label_->setText(
        QString("%1 after %2 iterations, sensor delay %3 periods%4\nNRMSE fit: %5%6%7")
            .arg(r.stopped == "cancelled" ? "Cancelled" : QString::fromStdString(r.stopped))
            .arg(r.iterations)
            .arg(o.delay_periods)
            .arg(r.converged() || r.message.empty() ? QString()
                                                    : ": " + QString::fromStdString(r.message))
            .arg(fits.join(", "))
            .arg(validated.isEmpty() ? QString()
                                     : "\non " + QFileInfo(validation_->text()).fileName() + ": " +
                                           validated.join(", "))
            .arg(pairs.isEmpty() ? QString()
                                 : "\nnot separately identifiable: " + pairs.join(", ")));
    plot_->clearGraphs();
    QVector<double> t, measured, simulated;
    const std::vector<double>& theta = o.data.of(ident::Channel::Theta);
    const std::vector<double>& model = r.simulated[static_cast<std::size_t>(ident::Channel::Theta)];
    for (std::size_t k = 0; k < theta.size() && k < model.size(); ++k) {
        t << static_cast<double>(k) * o.data.dt_s;
        measured << theta[k] * kDegPerRad;
        simulated << model[k] * kDegPerRad;
    }
    plot_->addGraph()->setData(t, measured, true);
    plot_->graph(0)->setName("measured");
    plot_->graph(0)->setPen(QPen(QColor(150, 150, 150), 1.2));
    plot_->addGraph()->setData(t, simulated, true);
    plot_->graph(1)->setName("simulated (multiple shooting)");
    plot_->graph(1)->setPen(QPen(QColor(31, 119, 180), 1.2));
    plot_->legend->setVisible(true);
    plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignRight);
    plot_->rescaleAxes();
    plot_->replot();
}

}  // namespace hil::ui
