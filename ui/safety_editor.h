#pragma once

#include <QJsonObject>
#include <QString>
#include <QWidget>

#include "core/plant_model.h"
#include "core/safety_monitor.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;

namespace hil::app {
class ConfigErrors;
}

namespace hil::ui {

// The config's `safety` monitor: on or off, each rule's limit (empty: the rule is off), when the
// error rule arms, and the reaction. Every field is checked, when committed, by the config
// reader itself (app::read_rig on {"safety": ...}): a value is taken as typed or refused with the
// reader's message, and the fields go back to the text last accepted.
class SafetyEditor : public QWidget {
    Q_OBJECT
  public:
    enum Field {
        kThetaMargin,
        kMaxSpeed,
        kMaxError,
        kArmAfter,
        kPressureMin,
        kPressureMax,
        kCount
    };

    explicit SafetyEditor(QWidget* parent = nullptr);

    void read(const SafetyLimits& limits);
    const SafetyLimits& limits() const { return limits_; }
    void set_running(bool running);
    // Which pressures the limits bound: p1 and p2 (absolute, ≥ 0) or, reduced, p_L (signed).
    void set_plant_model(PlantKind plant) { plant_ = plant; }

    QCheckBox* enabled() const { return enabled_; }
    QLineEdit* field(Field f) const { return fields_[f]; }
    QComboBox* reaction() const { return reaction_; }
    QLabel* message() const { return message_; }

  signals:
    void changed();
    void refused(const QString& message);

  private:
    void commit();
    void show_limits();
    QJsonObject typed(app::ConfigErrors& errors) const;

    SafetyLimits limits_;
    PlantKind plant_ = PlantKind::TwoChamber;
    QString accepted_[kCount];  // the fields' text as last accepted (what a refusal goes back to)
    QCheckBox* enabled_;
    QLineEdit* fields_[kCount];
    QComboBox* reaction_;
    QLabel* message_;
};

}  // namespace hil::ui
