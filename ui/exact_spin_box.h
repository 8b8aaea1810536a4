#pragma once

#include <QDoubleSpinBox>
#include <QSignalBlocker>
#include <limits>

namespace hil::ui {

// A spin box that shows a value in display units (SI × per_si, rounded to its decimals) but
// gives back the exact SI value it was set to until the user changes it, so loading a config and
// saving or running it again does not round anything the user did not touch. Reports a change
// on Enter, arrows or leaving the field, not per keystroke.
class ExactSpinBox : public QDoubleSpinBox {
  public:
    explicit ExactSpinBox(double per_si = 1.0, QWidget* parent = nullptr)
        : QDoubleSpinBox(parent), per_si_(per_si) {
        setKeyboardTracking(false);
        setAccelerated(true);
    }

    void set_si(double si) {
        const QSignalBlocker block(this);
        si_ = si;
        setValue(si * per_si_);
        shown_ = value();
    }
    double si() const { return value() == shown_ ? si_ : value() / per_si_; }

  private:
    double per_si_;
    double si_ = 0.0;
    double shown_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace hil::ui
