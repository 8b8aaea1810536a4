#include "ui/faults_panel.h"

#include <QCheckBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLineEdit>
#include <QListWidget>
#include <QVBoxLayout>

#include "app/json_reader.h"
#include "app/rig_fields.h"
#include "app/rig_summary.h"
#include "ui/exact_spin_box.h"
#include "ui/fault_list_editor.h"
#include "ui/fault_units.h"
#include "ui/safety_editor.h"
#include "ui/wave_editor.h"

namespace hil::ui {

QString fault_text(std::size_t index, const FaultSpec& f) {
    QString text =
        QString("faults[%1] %2 %3").arg(index).arg(app::qt_name(f.target), app::qt_name(f.kind));
    if (app::fault_takes_value(f.kind, f.target))  // in the unit the form takes it
        text += " " + (shown_value(f) + " " + shown_value_unit(f.kind, f.target).unit).trimmed();
    return text;
}

namespace {

QString seconds(double t_s) { return QString::number(t_s, 'f', 3) + " s"; }

const char* rule_unit(SafetyRule rule) {
    switch (rule) {
        case SafetyRule::ThetaMargin:
        case SafetyRule::MaxError:
            return "deg";
        case SafetyRule::MaxSpeed:
            return "rad/s";
        default:
            return "Pa";
    }
}

}  // namespace

FaultsPanel::FaultsPanel(QWidget* parent)
    : QWidget(parent),
      torque_box_(new QGroupBox("External torque τ_ext (disturbance.torque)", this)),
      torque_on_(new QCheckBox("on (positive raises θ)", torque_box_)),
      torque_(new WaveEditor({"N·m", 1.0, app::kTorqueRange.min, app::kTorqueRange.max, true},
                             torque_box_)),
      faults_(new FaultListEditor(this)),
      seed_(new ExactSpinBox(1.0, this)),
      safety_(new SafetyEditor(this)),
      events_(new QListWidget(this)) {
    torque_on_->setObjectName("torque_on");
    torque_->setObjectName("torque_wave");
    torque_->file()->setPlaceholderText("t_s,tau_Nm rows");
    auto* torque_layout = new QVBoxLayout(torque_box_);
    torque_layout->setContentsMargins(4, 4, 4, 4);
    torque_layout->addWidget(torque_on_);
    torque_layout->addWidget(torque_);

    seed_->setObjectName("faults_seed");
    seed_->setRange(app::kFaultsSeedRange.min, app::kFaultsSeedRange.max);
    seed_->set_integer(true);
    seed_->set_label("faults_seed");
    seed_->setToolTip("the noise faults' generator (GSL mt19937): the same seed repeats a run");
    faults_box_ = new QGroupBox("Scheduled faults (faults)", this);
    auto* faults_layout = new QVBoxLayout(faults_box_);
    faults_layout->setContentsMargins(4, 4, 4, 4);
    faults_layout->addWidget(faults_);
    auto* seed_row = new QFormLayout;
    seed_row->setContentsMargins(0, 0, 0, 0);
    seed_row->addRow("Noise seed", seed_);
    faults_layout->addLayout(seed_row);

    auto* safety_box = new QGroupBox("Safety monitor (safety)", this);
    auto* safety_layout = new QVBoxLayout(safety_box);
    safety_layout->setContentsMargins(4, 4, 4, 4);
    safety_layout->addWidget(safety_);

    auto* events_box = new QGroupBox("Events of the run", this);
    auto* events_layout = new QVBoxLayout(events_box);
    events_layout->setContentsMargins(4, 4, 4, 4);
    events_->setObjectName("fault_events");
    events_->setWordWrap(true);
    events_->setMinimumHeight(4 * (events_->fontMetrics().height() + 4));
    events_->setMaximumHeight(8 * (events_->fontMetrics().height() + 4));
    events_layout->addWidget(events_);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    // What a run needs at hand first (the list, Inject now, the events); the setup below.
    layout->addWidget(faults_box_);
    layout->addWidget(events_box);
    layout->addWidget(safety_box);
    layout->addWidget(torque_box_);
    layout->addStretch();

    auto torque_enabled = [this] { torque_->setVisible(torque_on_->isChecked()); };
    connect(torque_on_, &QCheckBox::toggled, this, [this, torque_enabled] {
        torque_enabled();
        emit changed();
    });
    connect(torque_, &WaveEditor::changed, this, &FaultsPanel::changed);
    connect(faults_, &FaultListEditor::changed, this, &FaultsPanel::changed);
    connect(seed_, &ExactSpinBox::edited, this, &FaultsPanel::changed);
    connect(safety_, &SafetyEditor::changed, this, &FaultsPanel::changed);
    connect(faults_, &FaultListEditor::inject_requested, this, &FaultsPanel::inject_requested);
    connect(faults_, &FaultListEditor::refused, this, &FaultsPanel::refused);
    connect(safety_, &SafetyEditor::refused, this, &FaultsPanel::refused);
    torque_enabled();
}

void FaultsPanel::read(const RunConfig& config) {
    {
        const QSignalBlocker block(torque_on_);
        torque_on_->setChecked(config.disturbance.torque_on);
    }
    WaveConfig torque = config.disturbance.torque;
    if (!config.disturbance.torque_on) torque.shape.amplitude = 0.0;  // as the reader starts one
    torque_->read(torque);
    torque_->setVisible(config.disturbance.torque_on);
    set_plant_model(config.plant_model);
    faults_->read(config.faults);
    seed_->set_si(static_cast<double>(config.faults_seed));
    safety_->read(config.safety);
}

void FaultsPanel::write(RunConfig& config) const {
    config.disturbance.torque_on = torque_on_->isChecked();
    if (config.disturbance.torque_on) {
        const WaveConfig wave = torque_->wave();
        config.disturbance.torque.shape = wave.shape;
        config.disturbance.torque.table_file = wave.table_file;
    }
    config.faults = faults_->faults();
    config.faults_seed = static_cast<unsigned long long>(seed_->si());
    config.safety = safety_->limits();
}

void FaultsPanel::set_running(bool running) {
    torque_box_->setEnabled(!running);
    seed_->setEnabled(!running);
    faults_->set_running(running);
    safety_->set_running(running);
}

void FaultsPanel::set_plant_model(PlantKind plant) {
    faults_->set_plant_model(plant);
    safety_->set_plant_model(plant);
}

int FaultsPanel::inject_height_hint() const {
    return layout()->contentsMargins().top() + faults_box_->sizeHint().height();
}

void FaultsPanel::clear_events() { events_->clear(); }

void FaultsPanel::add_event(double t_s, const QString& text) {
    events_->addItem(seconds(t_s) + "  " + text);
    events_->scrollToBottom();
}

void FaultsPanel::show_report(const FaultReport& report, const SafetyReport& safety) {
    // The summary's list, sorted by time: what the CSV's faults_active and safety columns show.
    QList<QPair<double, QString>> rows;
    for (std::size_t i = 0; i < report.faults.count; ++i) {
        const QString name = fault_text(i, report.faults.items[i]);
        const FaultTimes& t = report.times[i];
        if (t.effective_s >= 0) rows.append({t.effective_s, name + " took effect"});
        if (t.cleared_s >= 0) rows.append({t.cleared_s, name + " cleared"});
        if (t.effective_s < 0)
            rows.append({report.faults.items[i].at_s, name + " never took effect"});
    }
    for (std::size_t i = 0; i < safety.count; ++i) {
        const SafetyEvent& e = safety.events[i];
        const QString unit = rule_unit(e.rule);
        rows.append({e.t_s, QString("safety %1: %2 %3 (limit %4 %3), %5")
                                .arg(app::qt_name(e.rule),
                                     QString::number(app::in_rule_unit(e.rule, e.value), 'g', 4),
                                     unit, app::number_text(app::in_rule_unit(e.rule, e.limit)),
                                     app::qt_name(e.reaction))});
    }
    if (safety.total > safety.count)
        rows.append({rows.isEmpty() ? 0.0 : rows.back().first,
                     QString("… %1 more safety events").arg(safety.total - safety.count)});
    std::stable_sort(rows.begin(), rows.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    events_->clear();
    for (const auto& [t, text] : rows) add_event(t, text);
}

}  // namespace hil::ui
