#include "ui/safety_editor.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QVBoxLayout>
#include <cmath>

#include "app/config_wave.h"
#include "app/json_reader.h"
#include "ui/enum_combo.h"
#include "ui/fault_list_editor.h"
#include "ui/fault_units.h"

namespace hil::ui {

namespace {

// The config's keys, in Field order, with what each rule watches.
const struct {
    const char* key;
    const char* label;
    const char* tip;
} kFields[SafetyEditor::kCount] = {
    {"theta_margin_deg", "θ margin [deg]", "fires when θ comes this close to an end stop"},
    {"max_speed_rad_s", "max |θ̇| [rad/s]", "fires when |θ̇| exceeds it"},
    {"max_error_deg", "max |θ − θ_d| [deg]", "fires when the error exceeds it (once armed)"},
    {"arm_after_s", "arm error after [s]", "the error rule is armed from this time on"},
    {"pressure_min_Pa", "p min [MPa]",
     "fires when p1 or p2 (p_L reduced) reads below it; typed in MPa, the config keeps Pa"},
    {"pressure_max_Pa", "p max [MPa]",
     "fires when p1 or p2 (p_L reduced) reads above it; typed in MPa, the config keeps Pa"},
};

bool is_pressure(int f) {
    return f == SafetyEditor::kPressureMin || f == SafetyEditor::kPressureMax;
}
constexpr double kPaPerMpa = 1e6;  // exact: shown = Pa / 1e6, taken = MPa * 1e6

// The limits as a saved config writes them (app::write_rig): degrees, Pa, rad/s (the editor
// shows the pressures in MPa).
QJsonObject rig_json(const SafetyLimits& limits) {
    RunConfig c;
    c.safety = limits;
    QJsonObject top;
    app::write_rig(c, top);
    return top;
}

}  // namespace

SafetyEditor::SafetyEditor(QWidget* parent)
    : QWidget(parent),
      enabled_(new QCheckBox("Safety monitor on", this)),
      reaction_(new QComboBox(this)),
      message_(new QLabel(this)) {
    enabled_->setObjectName("safety_enabled");
    add_enum_items<SafetyReaction>(reaction_);
    reaction_->setObjectName("safety_reaction");
    message_->setObjectName("safety_message");
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    message_->setStyleSheet("color: #8a0000; font-weight: bold;");
    message_->hide();
    auto* form = new QFormLayout;
    form->setContentsMargins(0, 0, 0, 0);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    for (int f = 0; f < kCount; ++f) {
        fields_[f] = new QLineEdit(this);
        fields_[f]->setObjectName(QString("safety_") + kFields[f].key);
        fields_[f]->setToolTip(kFields[f].tip);
        fields_[f]->setPlaceholderText(f == kArmAfter ? "0" : "off");
        form->addRow(kFields[f].label, fields_[f]);
        connect(fields_[f], &QLineEdit::editingFinished, this, &SafetyEditor::commit);
    }
    form->addRow("Reaction", reaction_);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(enabled_);
    layout->addLayout(form);
    layout->addWidget(message_);
    connect(enabled_, &QCheckBox::toggled, this, &SafetyEditor::commit);
    connect(reaction_, &QComboBox::currentIndexChanged, this, &SafetyEditor::commit);
    read(SafetyLimits{});
}

QJsonObject SafetyEditor::typed(app::ConfigErrors& errors) const {
    QJsonObject o{{"reaction", app::qt_name(enum_value<SafetyReaction>(reaction_))}};
    // The pressures are typed in MPa: checked there, so a refusal speaks the unit typed.
    const Range range = plant_ == PlantKind::Reduced ? kPressureChangeRange : kPressureRange;
    const Range shown{range.min / kPaPerMpa, range.max / kPaPerMpa};
    double mpa[kCount] = {};
    for (int f = 0; f < kCount; ++f) {
        const QJsonValue v = typed_number(fields_[f]->text());
        if (v.isUndefined()) continue;
        if (!is_pressure(f) || !v.isDouble()) {
            o[kFields[f].key] = v;
        } else if (!shown.contains(v.toDouble())) {
            // Named as the form shows it: the config key says Pa, the value typed is MPa.
            errors.add(QString("safety ") + kFields[f].label,
                       "value " + app::number_text(v.toDouble()) +
                           " MPa is outside the allowed range " + shown_range_text(shown, "MPa"));
        } else {
            mpa[f] = v.toDouble();
            o[kFields[f].key] = mpa[f] * kPaPerMpa;
        }
    }
    if (o.contains("pressure_min_Pa") && o.contains("pressure_max_Pa") &&
        !(mpa[kPressureMin] < mpa[kPressureMax]))
        errors.add("safety",
                   "p min = " + app::number_text(mpa[kPressureMin]) +
                       " MPa is not below p max = " + app::number_text(mpa[kPressureMax]) +
                       " MPa: every pressure would trip the monitor");
    return o;
}

void SafetyEditor::commit() {
    SafetyLimits next;  // off
    if (enabled_->isChecked()) {
        app::ConfigErrors errors("Refused");
        const QJsonObject safety = typed(errors);
        RunConfig parsed;
        parsed.plant_model = plant_;
        if (errors.empty()) {
            app::ObjectReader top(QJsonObject{{"safety", safety}}, {}, errors);
            app::read_rig(top, parsed, QDir::currentPath());
        }
        if (!errors.empty()) {
            message_->setText(errors.lines().join("\n") + " (the monitor keeps its limits)");
            message_->show();
            emit refused(errors.lines().join("\n"));
            const QSignalBlocker block(enabled_);
            const QSignalBlocker block_reaction(reaction_);
            enabled_->setChecked(limits_.enabled);
            for (int f = 0; f < kCount; ++f) fields_[f]->setText(accepted_[f]);
            set_enum_value(reaction_, limits_.reaction);
            return;
        }
        next = parsed.safety;
    }
    for (int f = 0; f < kCount; ++f) accepted_[f] = fields_[f]->text();
    message_->hide();
    const bool same = rig_json(next) == rig_json(limits_);
    limits_ = next;
    for (QLineEdit* field : fields_) field->setEnabled(limits_.enabled);
    reaction_->setEnabled(limits_.enabled);
    if (!same) emit changed();
}

void SafetyEditor::read(const SafetyLimits& limits) {
    limits_ = limits;
    show_limits();
    message_->hide();
}

void SafetyEditor::show_limits() {
    SafetyLimits shown = limits_;
    shown.enabled = true;
    const QJsonObject o = rig_json(shown)["safety"].toObject();
    const QSignalBlocker block_enabled(enabled_);
    const QSignalBlocker block_reaction(reaction_);
    enabled_->setChecked(limits_.enabled);
    for (int f = 0; f < kCount; ++f) {
        const QJsonValue v = o.value(kFields[f].key);
        const double shown = is_pressure(f) ? v.toDouble() / kPaPerMpa : v.toDouble();
        fields_[f]->setText(v.isDouble() && !(f == kArmAfter && v.toDouble() == 0.0)
                                ? app::number_text(shown)
                                : QString());
        fields_[f]->setEnabled(limits_.enabled);
        accepted_[f] = fields_[f]->text();
    }
    set_enum_value(reaction_, limits_.reaction);
    reaction_->setEnabled(limits_.enabled);
}

void SafetyEditor::set_running(bool running) {
    enabled_->setEnabled(!running);
    for (QLineEdit* field : fields_) field->setEnabled(!running && limits_.enabled);
    reaction_->setEnabled(!running && limits_.enabled);
}

}  // namespace hil::ui
