#include "tune_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>

#include "app/json_reader.h"

namespace hil::ui {

namespace {

QString gains_text(const QStringList& keys, const std::vector<double>& gains) {
    QStringList parts;
    for (qsizetype j = 0; j < keys.size() && j < qsizetype(gains.size()); ++j)
        parts.append(keys[j].section('.', -1) + " = " + QString::number(gains[j], 'g', 5));
    return parts.join(", ");
}

}  // namespace

TuneDialog::TuneDialog(const RunConfig& config, QWidget* parent)
    : QDialog(parent), config_(config) {
    setWindowTitle("Tune the controller's gains");
    objective_ = new QComboBox;
    for (const char* name : {"ise", "itae", "rms", "ss_max"}) objective_->addItem(name);
    objective_->setCurrentText("ss_max");
    max_evals_ = new QSpinBox;
    max_evals_->setRange(1, 100000);
    max_evals_->setValue(200);
    bar_ = new QProgressBar;
    bar_->setRange(0, max_evals_->value());
    label_ = new QLabel("Nelder–Mead in ln(gain) from the panel's gains, as hilbench tune.");
    label_->setWordWrap(true);
    start_ = new QPushButton("Start");
    cancel_ = new QPushButton("Cancel");
    apply_ = new QPushButton("Apply");
    cancel_->setEnabled(false);
    apply_->setEnabled(false);
    auto* form = new QFormLayout;
    form->addRow("Objective", objective_);
    form->addRow("Max. evaluations", max_evals_);
    // Cancel stops the work at its next iteration (what it has so far stays); idle, it closes.
    QDialogButtonBox* buttons = work_.buttons(this, start_, cancel_, apply_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(bar_);
    layout->addWidget(label_);
    layout->addWidget(buttons);
    // Wide enough for the title in a window manager's title bar and a line of five gains; it
    // grows when the progress line wraps, so nothing is cut off.
    layout->setSizeConstraint(QLayout::SetMinimumSize);
    label_->setMinimumWidth(std::max(480, fontMetrics().horizontalAdvance(windowTitle()) + 200));
    label_->setMinimumHeight(fontMetrics().lineSpacing() * 5);  // the progress and result lines
    label_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    bar_->setTextVisible(true);
    bar_->setValue(0);
    connect(start_, &QPushButton::clicked, this, &TuneDialog::start);
    connect(apply_, &QPushButton::clicked, this, [this] {
        if (!result_) return;
        emit applied(result_->tuned.controller,
                     result_->tuned.gains.get(result_->tuned.controller));
        accept();
    });
}

void TuneDialog::start() {
    app::TuneOptions options;
    options.objective = *app::objective_from_name(objective_->currentText());
    options.max_evals = max_evals_->value();
    QStringList errors;
    tuner_ = app::Tuner::create(config_, options, &errors);
    if (!tuner_) {
        label_->setText(errors.join("\n"));
        return;
    }
    result_.reset();
    bar_->setRange(0, options.max_evals);
    bar_->setValue(0);
    start_->setEnabled(false);
    apply_->setEnabled(false);
    cancel_->setEnabled(true);
    objective_->setEnabled(false);
    max_evals_->setEnabled(false);
    label_->setText("Tuning…");
    // The worker only reads tuner_ and posts copies to this dialog's thread; work_ cancels and
    // joins it before tuner_ goes.
    work_.start([this] {
        const app::TuneResult r =
            tuner_->run(work_.cancel_flag(), [this](const app::TuneProgress& p) {
                QMetaObject::invokeMethod(
                    this, [this, p] { on_progress(p); }, Qt::QueuedConnection);
            });
        QMetaObject::invokeMethod(
            this, [this, r] { on_finished(r); }, Qt::QueuedConnection);
    });
}

void TuneDialog::on_progress(const app::TuneProgress& p) {
    bar_->setValue(std::min(p.evals, bar_->maximum()));
    label_->setText(QString("iteration %1, %2 evaluations, best %3:\n%4")
                        .arg(p.iteration)
                        .arg(p.evals)
                        .arg(p.best_score, 0, 'g', 4)
                        .arg(gains_text(tuner_->gain_keys(), p.best_gains)));
}

void TuneDialog::on_finished(const app::TuneResult& r) {
    work_.finish();
    result_ = r;
    // The bar says how far it got: a cancelled or converged tune did not reach the maximum.
    bar_->setValue(std::min(r.evals, bar_->maximum()));
    const QString metric =
        app::objective_metric(*app::objective_from_name(objective_->currentText()));
    // What the objective does not show: how hard the gains drive the valve.
    const auto valve = [](const app::Evaluation& e) {
        return QString("clipped %1 s, peak |u| %2 mA")  // mA, as the plots show u
            .arg(e.metrics.clipped_time_s, 0, 'g', 3)
            .arg(e.metrics.peak_abs_u_a * 1e3, 0, 'g', 3);
    };
    label_->setText(QString("%1 after %2 evaluations (%3): %4 %5 → %6%7\n%8\nvalve: start %9, "
                            "best %10")
                        .arg(!r.final.feasible          ? "No feasible gains"
                             : r.stopped == "cancelled" ? "Cancelled"
                                                        : "Done")
                        .arg(r.evals)
                        .arg(r.stopped == "cancelled" ? QString("by you") : r.stopped)
                        .arg(metric)
                        .arg(r.start.score, 0, 'g', 4)
                        .arg(r.final.score, 0, 'g', 4)
                        .arg(r.final.why.isEmpty() ? "" : " (" + r.final.why + ")")
                        .arg(gains_text(tuner_->gain_keys(), r.final_gains))
                        .arg(valve(r.start), valve(r.final)));
    start_->setEnabled(true);
    cancel_->setEnabled(false);
    objective_->setEnabled(true);
    max_evals_->setEnabled(true);
    apply_->setEnabled(r.final.feasible);
    emit finished_tuning();
}

}  // namespace hil::ui
