#include "ui/sensing_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "app/config_sensing.h"
#include "app/json_reader.h"
#include "core/plant_model.h"
#include "ui/enum_combo.h"
#include "ui/exact_spin_box.h"

namespace hil::ui {

namespace {

// A filter switched on with no cutoff yet starts at the noise study's 200 Hz (below 1/(5T) on a
// slower loop; docs/noise-robust-control.md): a value that runs, for the user to tune.
constexpr double kProposedCutoffHz = 200.0;

QString key_of(Sensor s) { return app::qt_text(to_string(s)); }

// The model's state order, as ObserverConfig::process_noise holds it; state names are sensor
// names.
std::vector<Sensor> states_of(PlantKind plant) {
    std::vector<Sensor> states;
    for (std::string_view name : make_plant(plant, PlantParameters{})->state_names())
        states.push_back(*sensor_from_name(name));
    return states;
}

}  // namespace

SensingPanel::SensingPanel(QWidget* parent)
    : QWidget(parent),
      observer_(new QComboBox(this)),
      substeps_(
          number_box("observer.substeps", "substeps", app::kObserverSubstepsRange, QString())),
      observer_details_(new QWidget(this)) {
    substeps_->set_integer(true);
    auto* filters = new QGroupBox("Measurement filters (controller.filters)", this);
    filters->setToolTip(
        "low-pass filters (Tustin, pre-warped at the cutoff) between the wires "
        "and the controller; before the observer");
    auto* filter_grid = new QGridLayout(filters);
    filter_grid->setContentsMargins(4, 4, 4, 4);
    filter_grid->addWidget(new QLabel("Channel"), 0, 0);
    filter_grid->addWidget(new QLabel("Filter"), 0, 1);
    filter_grid->addWidget(new QLabel("Cutoff"), 0, 2);

    auto* observer_box = new QGroupBox("Observer (observer)", this);
    auto* observer_layout = new QVBoxLayout(observer_box);
    observer_layout->setContentsMargins(4, 4, 4, 4);
    observer_->setObjectName("observer.type");
    add_enum_items<ObserverKind>(observer_);
    observer_->setToolTip(
        "an extended Kalman filter on the controller's model gives the controller θ̇, ẋ_v and "
        "filtered values from the sensed channels; its estimates go to the CSV (θ̂, …) and the "
        "summary");
    auto* type_row = new QGridLayout;
    type_row->addWidget(new QLabel("Type"), 0, 0);
    type_row->addWidget(observer_, 0, 1);
    observer_layout->addLayout(type_row);
    auto* grid = new QGridLayout(observer_details_);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->addWidget(new QLabel("Sensed"), 0, 0);
    grid->addWidget(new QLabel("Own σ"), 0, 1);
    grid->addWidget(new QLabel("Measured σ"), 0, 2);
    auto* process = new QLabel("Process σ");
    process->setToolTip("each state's σ per control period");
    grid->addWidget(process, 0, 3);
    for (int i = 0; i < kSensorCount; ++i) {
        build_filter_row(filter_grid, static_cast<Sensor>(i));
        build_observer_row(grid, static_cast<Sensor>(i));
    }
    grid->addWidget(new QLabel("RK4 sub-steps"), kSensorCount + 1, 0, 1, 2);
    grid->addWidget(substeps_, kSensorCount + 1, 2);
    observer_layout->addWidget(observer_details_);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(filters);
    layout->addWidget(observer_box);
    layout->addStretch();
    connect(observer_, &QComboBox::currentIndexChanged, this, [this] {
        update_rows();
        emit changed();
    });
    update_rows();
}

ExactSpinBox* SensingPanel::number_box(const QString& name, const QString& label, Range range,
                                       const QString& unit) {
    auto* box = new ExactSpinBox(1.0, this);
    box->setObjectName(name);
    box->set_label(label);
    box->setRange(range.min, range.max);
    if (!unit.isEmpty()) box->setSuffix(" " + unit);
    connect(box, &ExactSpinBox::edited, this, &SensingPanel::changed);
    return box;
}

void SensingPanel::build_filter_row(QGridLayout* grid, Sensor s) {
    Row& r = row(s);
    const QString key = key_of(s);
    const int line = static_cast<int>(s) + 1;
    r.filter_label = new QLabel(app::qt_text(sensor_symbol(s)), this);
    r.filter = new QComboBox(this);
    r.filter->setObjectName("controller.filters." + key + ".type");
    add_enum_items<LowPassKind>(r.filter);
    r.cutoff = number_box("controller.filters." + key + ".cutoff_hz",
                          "controller.filters." + key + ".cutoff_hz", app::kCutoffRange, "Hz");
    grid->addWidget(r.filter_label, line, 0);
    grid->addWidget(r.filter, line, 1);
    grid->addWidget(r.cutoff, line, 2);
    connect(r.filter, &QComboBox::currentIndexChanged, this, [this, s] {
        Row& changed_row = row(s);
        if (enum_value<LowPassKind>(changed_row.filter) != LowPassKind::None &&
            changed_row.cutoff->si() <= 0.0)
            changed_row.cutoff->set_si(std::min(kProposedCutoffHz, 0.2 / period_s_));
        update_rows();
        emit changed();
    });
}

void SensingPanel::build_observer_row(QGridLayout* grid, Sensor s) {
    Row& r = row(s);
    const QString key = key_of(s);
    const QString unit = app::qt_text(si_unit(s));
    const int line = static_cast<int>(s) + 1;
    // The unit once, by the channel ("dθ/dt [rad/s]"), not in both σ cells: at 1366×768 the
    // cells had no room for "8.81e-05 rad/s".
    r.sensed = new QCheckBox(app::qt_text(sensor_symbol(s)) + " [" + unit + "]", this);
    r.sensed->setObjectName("observer.sensors." + key);
    r.sensed->setToolTip("the rig senses " + key + " (the DAQ wires only the sensed channels)");
    r.own = new QCheckBox(this);
    r.own->setObjectName("observer.measurement_noise." + key + ".typed");
    r.own->setToolTip("unchecked: the DAQ channel's σ (its quantisation and daq.ai_noise_V)");
    r.measurement =
        number_box("observer.measurement_noise." + key, "observer.measurement_noise." + key,
                   app::kNoiseSigmaRange, QString());
    r.process = number_box("observer.process_noise." + key, "observer.process_noise." + key,
                           app::kNoiseSigmaRange, QString());
    // Typed, not stepped (an arrow's step means nothing across decades): the arrows' width
    // goes to the text.
    for (ExactSpinBox* box : {r.measurement, r.process}) {
        box->setButtonSymbols(QAbstractSpinBox::NoButtons);
        box->set_unit(unit);
        box->setToolTip(box->toolTip() + (box->toolTip().isEmpty() ? "" : "; ") + "in " + unit);
    }
    grid->addWidget(r.sensed, line, 0);
    grid->addWidget(r.own, line, 1, Qt::AlignCenter);
    grid->addWidget(r.measurement, line, 2);
    grid->addWidget(r.process, line, 3);
    connect(r.sensed, &QCheckBox::toggled, this, [this] {
        update_rows();
        emit changed();
    });
    connect(r.own, &QCheckBox::toggled, this, [this, s] {
        if (!row(s).own->isChecked()) show_daq_sigma(s);
        update_rows();
        emit changed();
    });
}

void SensingPanel::read(const RunConfig& config) {
    plant_ = config.plant_model;
    period_s_ = config.control_period_s;
    const ObserverConfig& o = config.observer;
    const bool ekf = o.kind != ObserverKind::None;
    // Both models' default process σ first, then the config's for its own model's states.
    for (PlantKind plant : {PlantKind::Reduced, PlantKind::TwoChamber}) {
        const std::vector<Sensor> states = states_of(plant);
        const std::array<double, 6> sigma =
            ekf && plant == plant_ ? o.process_noise : app::default_process_noise(plant);
        for (std::size_t i = 0; i < states.size(); ++i) row(states[i]).process->set_si(sigma[i]);
    }
    for (int i = 0; i < kSensorCount; ++i) {
        const auto s = static_cast<Sensor>(i);
        Row& r = row(s);
        const FilterConfig& f = config.filters[static_cast<std::size_t>(i)];
        {
            const QSignalBlocker block(r.filter);
            set_enum_value(r.filter, f.kind);
        }
        r.cutoff->set_si(f.cutoff_hz);
        const QSignalBlocker block_sensed(r.sensed), block_own(r.own);
        // Unset (no observer, or another plant's channel): sensed, as the reader's default.
        r.sensed->setChecked(ekf && plant_has_sensor(plant_, s) ? o.senses(s) : true);
        const double sigma = o.measurement_noise[static_cast<std::size_t>(i)];
        r.own->setChecked(ekf && std::isfinite(sigma));
        if (r.own->isChecked()) r.measurement->set_si(sigma);
    }
    {
        const QSignalBlocker block(observer_);
        set_enum_value(observer_, o.kind);
    }
    substeps_->set_si(o.substeps);
    update_rows();
}

void SensingPanel::write(RunConfig& config) const {
    // The plant model is the run setup's (written before this).
    const PlantKind plant = config.plant_model;
    ObserverConfig& o = config.observer;
    o.kind = enum_value<ObserverKind>(observer_);
    for (int i = 0; i < kSensorCount; ++i) {
        const auto s = static_cast<Sensor>(i);
        const Row& r = row(s);
        const bool wired = plant_has_sensor(plant, s);
        const LowPassKind kind = wired ? enum_value<LowPassKind>(r.filter) : LowPassKind::None;
        config.filters[static_cast<std::size_t>(i)] = {
            kind, kind == LowPassKind::None ? 0.0 : r.cutoff->si()};
        o.sensed[static_cast<std::size_t>(i)] = wired && r.sensed->isChecked();
        o.measurement_noise[static_cast<std::size_t>(i)] =
            wired && r.own->isChecked() ? r.measurement->si()
                                        : std::numeric_limits<double>::quiet_NaN();
    }
    const std::vector<Sensor> states = states_of(plant);
    o.process_noise = app::default_process_noise(plant);
    for (std::size_t i = 0; i < states.size(); ++i)
        o.process_noise[i] = row(states[i]).process->si();
    o.substeps = static_cast<int>(substeps_->si());
}

void SensingPanel::set_setup(PlantKind plant, double control_period_s,
                             const std::array<double, kSensorCount>& daq_sigma) {
    plant_ = plant;
    period_s_ = control_period_s;
    daq_sigma_ = daq_sigma;
    for (int i = 0; i < kSensorCount; ++i) {
        const auto s = static_cast<Sensor>(i);
        if (!row(s).own->isChecked()) show_daq_sigma(s);
    }
    update_rows();
}

void SensingPanel::show_daq_sigma(Sensor s) {
    // Three digits: it is shown, not written (the config keeps "the DAQ's"); checking "own σ"
    // starts from the figure shown.
    const double sigma = daq_sigma_[static_cast<std::size_t>(s)];
    row(s).measurement->set_si(std::isfinite(sigma) ? QString::number(sigma, 'g', 3).toDouble()
                                                    : 0.0);
}

void SensingPanel::set_running(bool running) {
    running_ = running;
    update_rows();
}

void SensingPanel::update_rows() {
    const bool ekf = enum_value<ObserverKind>(observer_) != ObserverKind::None;
    const QString nyquist = app::number_text(0.5 / period_s_);
    observer_->setEnabled(!running_);
    observer_details_->setVisible(ekf);
    substeps_->setEnabled(!running_);
    for (int i = 0; i < kSensorCount; ++i) {
        const auto s = static_cast<Sensor>(i);
        Row& r = row(s);
        const bool wired = plant_has_sensor(plant_, s);
        const bool filtered = enum_value<LowPassKind>(r.filter) != LowPassKind::None;
        for (QWidget* w : std::initializer_list<QWidget*>{
                 r.filter_label, r.filter, r.cutoff, r.sensed, r.own, r.measurement, r.process})
            w->setVisible(wired);
        r.filter->setEnabled(!running_);
        r.cutoff->setEnabled(!running_ && filtered);
        r.cutoff->setToolTip("in (0, " + nyquist +
                             ") Hz: below the Nyquist frequency 1/(2T) at T = " +
                             app::number_text(period_s_) + " s");
        r.sensed->setEnabled(!running_);
        r.own->setEnabled(!running_ && r.sensed->isChecked());
        r.measurement->setEnabled(!running_ && r.sensed->isChecked() && r.own->isChecked());
        r.process->setEnabled(!running_);
    }
}

}  // namespace hil::ui
