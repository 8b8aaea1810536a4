#pragma once

#include <QWidget>

#include "core/run_config.h"

class QComboBox;
class QFormLayout;
class QPushButton;

namespace hil::ui {

class ExactSpinBox;
class WaveEditor;

// The Controller dock: PID, backstepping or open loop; the gains with the paper's presets one
// click away (Table 4: PID, Tables 5 and 6: backstepping); the open-loop stimulus. While a run
// goes on the gains stay editable (the window posts them to the loop's mailbox, taking effect
// at the next period); the kind, and presets of another kind, wait for the next run.
class ControllerPanel : public QWidget {
    Q_OBJECT
  public:
    enum Gain { kP, kI, kD, k1, k2, k3, k4, k5, kGainCount };

    explicit ControllerPanel(QWidget* parent = nullptr);

    void read(const RunConfig& config);
    void write(RunConfig& config) const;
    void set_running(bool running);

    QComboBox* kind() const { return kind_; }
    ExactSpinBox* gain(Gain g) const { return gains_[g]; }
    QPushButton* table_button(int table) const;  // 4, 5 or 6
    WaveEditor* stimulus() const { return stimulus_; }

  signals:
    void changed();        // anything (kind, stimulus, gains)
    void gains_changed();  // gains only: a running loop can take these

  private:
    void show_rows();
    void set_backstepping(const BacksteppingGains& gains);

    QFormLayout* form_;
    QComboBox* kind_;
    ExactSpinBox* gains_[kGainCount];
    QPushButton* tables_[3];
    WaveEditor* stimulus_;
    bool running_ = false;
};

}  // namespace hil::ui
