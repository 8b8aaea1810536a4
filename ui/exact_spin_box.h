#pragma once

#include <QDoubleSpinBox>
#include <QString>
#include <limits>

namespace hil::ui {

// A spin box that never changes what was typed. A typed number is taken exactly (no rounding to
// a few decimals, no keystroke dropped because the number on its way would leave the range); one
// outside the range, or not a number, is refused when committed (Enter, leaving the field): the
// field keeps its value, refused() says why with the range in words (as the parameter table
// does), and nothing is reported as edited. The value shows in display units (SI × per_si) in its
// shortest form; si() gives back the exact SI value it was set to until the user changes it, so
// loading a config and saving or running it again rounds nothing the user did not touch.
class ExactSpinBox : public QDoubleSpinBox {
    Q_OBJECT
  public:
    explicit ExactSpinBox(double per_si = 1.0, QWidget* parent = nullptr);

    void set_si(double si);
    double si() const;
    // The name refusals use ("k_2", "Amplitude"); the object name when not set.
    void set_label(const QString& label) { label_ = label; }
    // The unit refusals name where the field shows none (it is by the row's label instead).
    void set_unit(const QString& unit) { unit_ = unit; }
    // Whole numbers only (sub-steps, delays in periods): 2.5 is refused, not rounded.
    void set_integer(bool integer) { integer_ = integer; }
    // Display decimals are not a limit here: every ExactSpinBox keeps what was typed.
    void setDecimals(int) {}

  signals:
    // The user committed a new value (Enter, the arrows, leaving the field; wheel steps only on
    // Enter or leaving the field, so a running loop never gets one per notch): si() has it.
    void edited();
    void refused(const QString& message);

  protected:
    void wheelEvent(QWheelEvent* event) override;
    QValidator::State validate(QString& text, int& pos) const override;
    void fixup(QString& input) const override;
    QString textFromValue(double value) const override;
    double valueFromText(const QString& text) const override;

  private:
    void commit();  // edited() if the value differs from the last one reported
    bool parse(const QString& text, double* value) const;
    QString plain(const QString& text) const;  // without prefix, suffix and spaces

    double per_si_;
    double si_ = 0.0;
    double shown_ = std::numeric_limits<double>::quiet_NaN();
    double last_edited_ = std::numeric_limits<double>::quiet_NaN();
    QString label_;
    QString unit_;
    bool integer_ = false;
    bool wheeling_ = false;  // inside a wheel step: its value waits for the commit
};

}  // namespace hil::ui
