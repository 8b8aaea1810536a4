#pragma once

#include <QString>
#include <QWidget>

#include "core/run_config.h"

class QComboBox;
class QFormLayout;
class QLineEdit;

namespace hil::ui {

class ExactSpinBox;

// Edits one waveform (WaveConfig) in display units: the reference θ_d in degrees (with a CSV
// trajectory file as a fifth kind) or an open-loop stimulus in mA. The shown fields follow the
// kind; spin boxes are bounded by the config's ranges and report a change on Enter, arrows or
// leaving the field (not per keystroke), so a running loop gets whole values.
class WaveEditor : public QWidget {
    Q_OBJECT
  public:
    struct Units {
        QString unit;          // "deg", "mA"
        double per_si;         // display value = SI value × per_si
        double amplitude_min;  // display units
        double amplitude_max;
        bool allow_csv;
    };
    enum Field {
        kAmplitude,
        kFrequency,
        kPhase,
        kOffset,
        kStepTime,
        kInitial,
        kF0,
        kF1,
        kSweep,
        kFieldCount
    };

    WaveEditor(const Units& units, QWidget* parent = nullptr);

    void read(const WaveConfig& wave);
    WaveConfig wave() const;  // a csv kind carries only the file name (the loader reads it)
    // While running only the values may change, not the kind.
    void set_running(bool running);

    QComboBox* kind() const { return kind_; }
    ExactSpinBox* field(Field f) const { return fields_[f]; }
    QLineEdit* file() const { return file_; }

  signals:
    void changed();

  private:
    void show_fields();

    Units units_;
    QFormLayout* form_;
    QComboBox* kind_;
    ExactSpinBox* fields_[kFieldCount];
    QLineEdit* file_;
    QWidget* file_row_;
};

}  // namespace hil::ui
