#pragma once

#include <QString>
#include <QWidget>

#include "app/run_config.h"

class QCheckBox;
class QGroupBox;
class QListWidget;

namespace hil::ui {

class ExactSpinBox;
class FaultListEditor;
class SafetyEditor;
class WaveEditor;

// The "Faults" dock (docs/model.md §6): the external torque τ_ext(t) as a waveform, the
// scheduled faults (add, change, remove; "Inject now" while running), the noise faults' seed,
// the safety monitor's limits and reaction, and the run's fault and safety events with their
// times. Reads and writes the config's `disturbance.torque`, `faults`, `faults_seed` and
// `safety`; every other key (`disturbance.supply_pressure`) stays as the config had it.
class FaultsPanel : public QWidget {
    Q_OBJECT
  public:
    explicit FaultsPanel(QWidget* parent = nullptr);

    void read(const RunConfig& config);
    void write(RunConfig& config) const;
    // A running loop cannot take these (they are fixed when it starts): only Inject now works.
    void set_running(bool running);
    void set_plant_model(PlantKind plant);
    // The height that shows the scheduled faults' list and form down to Inject now and the seed.
    int inject_height_hint() const;

    // The events of a run: live from its samples, then the summary's exact list.
    void clear_events();
    void add_event(double t_s, const QString& text);
    void show_report(const FaultReport& faults, const SafetyReport& safety);

    QCheckBox* torque_on() const { return torque_on_; }
    WaveEditor* torque() const { return torque_; }
    FaultListEditor* faults() const { return faults_; }
    ExactSpinBox* seed() const { return seed_; }
    SafetyEditor* safety() const { return safety_; }
    QListWidget* events() const { return events_; }

  signals:
    void changed();
    void inject_requested(const hil::FaultSpec& fault);
    void refused(const QString& message);

  private:
    QGroupBox* torque_box_;
    QGroupBox* faults_box_;
    QCheckBox* torque_on_;
    WaveEditor* torque_;
    FaultListEditor* faults_;
    ExactSpinBox* seed_;
    SafetyEditor* safety_;
    QListWidget* events_;
};

// "faults[2] sensor.theta offset 0.01": how the panel, the event list and the CSV's change log
// name a fault.
QString fault_text(std::size_t index, const FaultSpec& fault);

}  // namespace hil::ui
