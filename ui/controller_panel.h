#pragma once

#include <QWidget>
#include <string_view>
#include <vector>

#include "app/run_config.h"

class QCheckBox;
class QComboBox;
class QFormLayout;
class QLineEdit;
class QPushButton;

namespace hil::ui {

class ExactSpinBox;
class WaveEditor;

// The Controller dock, built from the controller table: the kind; each controller's gains
// (shown for the chosen kind) with its presets one click away (the paper's Table 4: PID,
// Tables 5 and 6: backstepping); the open-loop stimulus. While a run goes on the gains stay
// editable (the window posts them to the loop's mailbox, taking effect at the next period);
// the kind, presets of another kind and backstepping's derivatives option (with its command
// filter's ω_n and ζ) wait for the next run.
class ControllerPanel : public QWidget {
    Q_OBJECT
  public:
    explicit ControllerPanel(QWidget* parent = nullptr);

    void read(const RunConfig& config);
    void write(RunConfig& config) const;
    void set_running(bool running);

    QComboBox* kind() const { return kind_; }
    // The field of one gain of one controller (null if the table has none such).
    ExactSpinBox* gain(ControllerKind kind, std::string_view key) const;
    QPushButton* table_button(int table) const;  // the paper's Table 4, 5 or 6
    // The height that shows the presets, the kind and every gain of the controller with the most.
    int gains_height_hint() const;
    WaveEditor* stimulus() const { return stimulus_; }
    // Backstepping's derivatives (controller.derivatives) and its command filter's ω_n, ζ.
    QComboBox* derivatives() const { return derivatives_; }
    ExactSpinBox* command_filter_omega() const { return cf_omega_; }
    ExactSpinBox* command_filter_zeta() const { return cf_zeta_; }
    QCheckBox* command_filter_compensation() const { return cf_compensation_; }
    // The replay controller's recording (controller.replay.path) and its u column.
    QLineEdit* recording() const { return recording_; }
    QLineEdit* recording_column() const { return recording_column_; }

  signals:
    void changed();           // anything (kind, stimulus, gains)
    void gains_changed();     // gains only: a running loop can take these
    void recording_chosen();  // a replay's file or column was set: worth checking now

  private:
    struct GainField {
        ControllerKind kind;
        std::string_view key;
        std::size_t member;
        ExactSpinBox* box;
    };
    struct PresetButton {
        ControllerKind kind;
        GainValues values;
        QPushButton* button;
    };

    void show_rows();
    void apply_preset(const PresetButton& preset);
    void add_recording_rows();

    QFormLayout* form_;
    QComboBox* kind_;
    std::vector<GainField> gains_;
    std::vector<PresetButton> presets_;
    WaveEditor* stimulus_;
    QComboBox* derivatives_;
    ExactSpinBox* cf_omega_;
    ExactSpinBox* cf_zeta_;
    QCheckBox* cf_compensation_;
    QWidget* recording_row_;
    QLineEdit* recording_;
    QLineEdit* recording_column_;
    bool running_ = false;
};

}  // namespace hil::ui
