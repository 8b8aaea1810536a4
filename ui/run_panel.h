#pragma once

#include <QWidget>

#include "core/run_config.h"
#include "ui/run_controller.h"
#include "ui/run_session.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace hil::ui {

class ExactSpinBox;

// The Run dock: start, pause, resume, stop, reset; a duration or continuous; real time (paced on
// the RT thread) or free-running; the control period, RK4 sub-steps, plant model and the DAQ
// backend with its card profile. The setup fields are locked while a run goes on.
class RunPanel : public QWidget {
    Q_OBJECT
  public:
    explicit RunPanel(QWidget* parent = nullptr);

    void read(const RunConfig& config);
    void write(RunConfig& config) const;
    RunMode mode() const;
    void set_mode(RunMode mode);
    void set_state(RunController::State state);

    QPushButton* start_button() const { return start_; }
    QPushButton* pause_button() const { return pause_; }
    QPushButton* resume_button() const { return resume_; }
    QPushButton* stop_button() const { return stop_; }
    QPushButton* reset_button() const { return reset_; }
    ExactSpinBox* duration() const { return duration_; }
    QCheckBox* continuous() const { return continuous_; }
    QComboBox* pacing() const { return pacing_; }
    ExactSpinBox* period() const { return period_; }
    QSpinBox* substeps() const { return substeps_; }
    QComboBox* plant_model() const { return plant_model_; }
    QComboBox* daq_backend() const { return daq_backend_; }
    QComboBox* daq_profile() const { return daq_profile_; }
    QLabel* state_label() const { return state_label_; }

  signals:
    void start_requested();
    void pause_requested();
    void resume_requested();
    void stop_requested();
    void reset_requested();
    void changed();

  private:
    QPushButton *start_, *pause_, *resume_, *stop_, *reset_;
    ExactSpinBox* duration_;
    QCheckBox* continuous_;
    QComboBox* pacing_;
    ExactSpinBox* period_;
    QSpinBox* substeps_;
    QComboBox* plant_model_;
    QComboBox* daq_backend_;
    QComboBox* daq_profile_;
    QLabel* state_label_;
    QWidget* setup_;
};

}  // namespace hil::ui
