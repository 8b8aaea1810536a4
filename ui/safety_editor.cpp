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
    {"pressure_min_Pa", "p min [Pa]", "fires when p1 or p2 (p_L reduced) reads below it"},
    {"pressure_max_Pa", "p max [Pa]", "fires when p1 or p2 (p_L reduced) reads above it"},
};

// The limits as a saved config writes them (app::write_rig): degrees, Pa, rad/s.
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

QJsonObject SafetyEditor::typed() const {
    QJsonObject o{{"reaction", app::qt_name(enum_value<SafetyReaction>(reaction_))}};
    for (int f = 0; f < kCount; ++f) {
        const QJsonValue v = typed_number(fields_[f]->text());
        if (!v.isUndefined()) o[kFields[f].key] = v;
    }
    return o;
}

void SafetyEditor::commit() {
    SafetyLimits next;  // off
    if (enabled_->isChecked()) {
        app::ConfigErrors errors("Refused");
        app::ObjectReader top(QJsonObject{{"safety", typed()}}, {}, errors);
        RunConfig parsed;
        app::read_rig(top, parsed, QDir::currentPath());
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
        fields_[f]->setText(v.isDouble() && !(f == kArmAfter && v.toDouble() == 0.0)
                                ? app::number_text(v.toDouble())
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
