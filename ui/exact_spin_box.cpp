#include "ui/exact_spin_box.h"

#include <QLocale>
#include <QSignalBlocker>
#include <cmath>

namespace hil::ui {

namespace {

constexpr int kExactDecimals = 15;  // QDoubleSpinBox rounds to its decimals: keep them all

// 12 significant digits: what was typed shows as typed, and 10° held in rad shows as 10.
QString shortest(double value) { return QLocale::c().toString(value, 'g', 12); }

}  // namespace

ExactSpinBox::ExactSpinBox(double per_si, QWidget* parent)
    : QDoubleSpinBox(parent), per_si_(per_si) {
    QDoubleSpinBox::setDecimals(kExactDecimals);
    setKeyboardTracking(false);
    setAccelerated(true);
    setCorrectionMode(QAbstractSpinBox::CorrectToPreviousValue);
    connect(this, &QDoubleSpinBox::valueChanged, this, [this] {
        if (!wheeling_) commit();  // a wheel step waits for Enter or leaving the field
    });
    connect(this, &QAbstractSpinBox::editingFinished, this, &ExactSpinBox::commit);
}

void ExactSpinBox::commit() {
    const double v = value();
    if (v == last_edited_) return;  // Enter on an unchanged (or refused) value
    last_edited_ = v;
    emit edited();
}

void ExactSpinBox::wheelEvent(QWheelEvent* event) {
    wheeling_ = true;
    QDoubleSpinBox::wheelEvent(event);
    wheeling_ = false;
}

void ExactSpinBox::set_si(double si) {
    const QSignalBlocker block(this);
    si_ = si;
    setValue(si * per_si_);
    shown_ = value();
    last_edited_ = shown_;
}

double ExactSpinBox::si() const { return value() == shown_ ? si_ : value() / per_si_; }

QString ExactSpinBox::plain(const QString& text) const {
    QString t = text;
    if (!prefix().isEmpty() && t.startsWith(prefix())) t.remove(0, prefix().size());
    if (!suffix().isEmpty() && t.endsWith(suffix())) t.chop(suffix().size());
    return t.trimmed();
}

bool ExactSpinBox::parse(const QString& text, double* value) const {
    const QString t = plain(text);
    bool ok = false;
    *value = QLocale::c().toDouble(t, &ok);
    if (!ok) *value = locale().toDouble(t, &ok);
    return ok && std::isfinite(*value);
}

QValidator::State ExactSpinBox::validate(QString& text, int&) const {
    double v = 0;
    if (parse(text, &v) && v >= minimum() && v <= maximum() && (!integer_ || v == std::floor(v)))
        return QValidator::Acceptable;
    // Anything else may be on its way to a number, or is refused when committed: never dropped.
    return QValidator::Intermediate;
}

void ExactSpinBox::fixup(QString& input) const {
    const QString typed = plain(input);
    if (typed.isEmpty() || typed == plain(textFromValue(value()))) return;
    double v = 0;
    const QString name = label_.isEmpty() ? objectName() : label_;
    const QString unit = unit_.isEmpty() ? suffix().trimmed() : unit_;
    const QString range =
        QString("[%1, %2]%3")
            .arg(shortest(minimum()), shortest(maximum()), unit.isEmpty() ? QString() : " " + unit);
    const QString why = !parse(input, &v) ? QString("\"%1\" is not a number").arg(typed)
                        : v >= minimum() && v <= maximum()
                            ? QString("%1 is not a whole number in %2").arg(typed, range)
                            : QString("%1 is outside %2").arg(typed, range);
    // fixup() is const by Qt's signature; the message is for the window, the field is unchanged.
    emit const_cast<ExactSpinBox*>(this)->refused(
        QString("Refused, %1 stays %2%3: %4 (nothing was applied)")
            .arg(name.isEmpty() ? QString("the value") : name, textFromValue(value()),
                 unit.isEmpty() ? QString() : " " + unit, why));
}

QString ExactSpinBox::textFromValue(double value) const { return shortest(value); }

double ExactSpinBox::valueFromText(const QString& text) const {
    double v = 0;
    return parse(text, &v) ? v : value();
}

}  // namespace hil::ui
