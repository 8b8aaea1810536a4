#include "ui/controller_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>

#include "app/json_reader.h"
#include "ui/dialog_folder.h"
#include "ui/enum_combo.h"
#include "ui/exact_spin_box.h"
#include "ui/units.h"
#include "ui/wave_editor.h"

namespace hil::ui {

using app::qt_text;

ControllerPanel::ControllerPanel(QWidget* parent)
    : QWidget(parent), form_(new QFormLayout), kind_(new QComboBox(this)) {
    add_enum_items<ControllerKind>(kind_);
    form_->addRow("Controller", kind_);
    auto* buttons = new QHBoxLayout;
    for (const ControllerInfo& row : controller_table()) {
        for (const GainInfo& gain : row.gains) {
            auto* box = new ExactSpinBox(1.0, this);
            box->setRange(gain.range.min, gain.range.max);
            box->setDecimals(3);
            box->setSuffix(" " + qt_text(gain.unit));
            box->setObjectName(qt_text(row.json_name) + "." + qt_text(gain.key));
            gains_.push_back({row.kind, gain.key, gain.member, box});
            form_->addRow(qt_text(gain.symbol), box);
            connect(box, &ExactSpinBox::edited, this, [this] {
                emit gains_changed();
                emit changed();
            });
        }
        for (const GainPreset& preset : row.presets) {
            auto* button = new QPushButton(qt_text(preset.name), this);
            button->setToolTip(qt_text(preset.tip));
            buttons->addWidget(button);
            presets_.push_back({row.kind, preset.values, button});
        }
    }
    for (const PresetButton& preset : presets_) {
        connect(preset.button, &QPushButton::clicked, this,
                [this, preset] { apply_preset(preset); });
    }

    stimulus_ = new WaveEditor(
        {"mA", kMaPerA, kStimulusRange.min * kMaPerA, kStimulusRange.max * kMaPerA, false}, this);
    stimulus_->setToolTip("open loop: u is this waveform (before the ±i_max clip)");
    form_->addRow(stimulus_);
    connect(stimulus_, &WaveEditor::changed, this, &ControllerPanel::changed);

    // controller.derivatives: a controller row that uses_derivatives shows these.
    derivatives_ = new QComboBox(this);
    derivatives_->setObjectName("controller.derivatives");
    add_enum_items<DerivativeKind>(derivatives_);
    derivatives_->setToolTip(
        "how backstepping gets the derivatives of x_3d, x_4d, x_5d: backward differences "
        "(docs/model.md §4.4) or command filters with compensating signals (Farrell et al. 2009)");
    form_->addRow("Derivatives", derivatives_);
    const auto filter_box = [this](const char* key, const char* unit, const Range& range) {
        auto* box = new ExactSpinBox(1.0, this);
        box->setRange(range.min, range.max);
        box->setSuffix(unit);
        box->setObjectName(QString("controller.command_filter.") + key);
        box->set_label(key);
        connect(box, &ExactSpinBox::edited, this, &ControllerPanel::changed);
        return box;
    };
    cf_omega_ = filter_box("omega_rad_s", " rad/s", kCommandFilterOmegaRange);
    cf_zeta_ = filter_box("zeta", "", kCommandFilterZetaRange);
    form_->addRow("Filter ω_n", cf_omega_);
    form_->addRow("Filter ζ", cf_zeta_);
    cf_compensation_ = new QCheckBox("Compensating signals ξ", this);
    cf_compensation_->setObjectName("controller.command_filter.compensation");
    cf_compensation_->setToolTip(
        "feed Farrell's compensating signals back (docs/noise-robust-control.md: with Table 6 "
        "at T = 1 ms they hold the valve current in saturation; off is dynamic surface control)");
    form_->addRow(cf_compensation_);
    connect(cf_compensation_, &QCheckBox::toggled, this, &ControllerPanel::changed);
    connect(derivatives_, &QComboBox::currentIndexChanged, this, [this] {
        show_rows();
        emit changed();
    });

    add_recording_rows();

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(buttons);
    layout->addLayout(form_);
    layout->addStretch();
    connect(kind_, &QComboBox::currentIndexChanged, this, [this] {
        show_rows();
        emit changed();
    });
    show_rows();
}

// controller.replay: the recording whose column the replay controller plays back as u. The
// window checks it (rows, t_s, ±i_max) as --batch would, when it is chosen and at Start.
void ControllerPanel::add_recording_rows() {
    recording_row_ = new QWidget(this);
    auto* row = new QHBoxLayout(recording_row_);
    row->setContentsMargins(0, 0, 0, 0);
    recording_ = new QLineEdit(recording_row_);
    recording_->setObjectName("controller.replay.path");
    recording_->setPlaceholderText("a recording's CSV (t_s, u_A)");
    recording_->setToolTip(
        "the CSV whose u column is played back as the valve command "
        "(docs/identify.md: Replay)");
    auto* browse = new QToolButton(recording_row_);
    browse->setText("…");
    browse->setToolTip("choose the recording");
    row->addWidget(recording_, 1);
    row->addWidget(browse);
    form_->addRow("Recording", recording_row_);
    recording_column_ = new QLineEdit("u_A", this);
    recording_column_->setObjectName("controller.replay.column");
    recording_column_->setToolTip("the column of u in amperes (the project's CSV: u_A)");
    form_->addRow("u column", recording_column_);
    connect(browse, &QToolButton::clicked, this, [this] {
        const QString from =
            recording_->text().isEmpty() ? dialog_folder("recording") : recording_->text();
        const QString path = QFileDialog::getOpenFileName(this, "Recording to replay", from,
                                                          "CSV (*.csv);;All files (*)");
        if (path.isEmpty()) return;
        remember_dialog_folder("recording", path);
        recording_->setText(path);
        emit changed();
        emit recording_chosen();
    });
    for (QLineEdit* edit : {recording_, recording_column_}) {
        connect(edit, &QLineEdit::editingFinished, this, [this, edit] {
            if (!edit->isModified()) return;
            edit->setModified(false);
            emit changed();
            emit recording_chosen();
        });
    }
}

ExactSpinBox* ControllerPanel::gain(ControllerKind kind, std::string_view key) const {
    for (const GainField& field : gains_) {
        if (field.kind == kind && field.key == key) return field.box;
    }
    return nullptr;
}

QPushButton* ControllerPanel::table_button(int table) const {
    // The built-in rows' presets in table order: Table 4 (PID), Table 5, Table 6.
    return presets_[static_cast<std::size_t>(std::clamp(table - 4, 0, 2))].button;
}

int ControllerPanel::gains_height_hint() const {
    std::size_t most = 0;
    for (const ControllerInfo& row : controller_table()) most = std::max(most, row.gains.size());
    const int spacing = std::max(form_->verticalSpacing(), 0);
    const int row = std::max(kind_->sizeHint().height(), gains_.front().box->sizeHint().height());
    return layout()->contentsMargins().top() + presets_.front().button->sizeHint().height() +
           std::max(layout()->spacing(), 0) + static_cast<int>(most + 1) * (row + spacing);
}

void ControllerPanel::apply_preset(const PresetButton& preset) {
    if (!running_) set_enum_value(kind_, preset.kind);
    for (const GainField& field : gains_) {
        if (field.kind == preset.kind) field.box->set_si(preset.values[field.member]);
    }
    emit gains_changed();
    emit changed();
}

void ControllerPanel::show_rows() {
    const ControllerKind kind = enum_value<ControllerKind>(kind_);
    for (const GainField& field : gains_) form_->setRowVisible(field.box, field.kind == kind);
    const ControllerInfo* info = find_controller(kind);
    form_->setRowVisible(stimulus_, info && info->uses_stimulus);
    form_->setRowVisible(recording_row_, info && info->uses_replay);
    form_->setRowVisible(recording_column_, info && info->uses_replay);
    const bool derivatives = info && info->uses_derivatives;
    const bool filtered = enum_value<DerivativeKind>(derivatives_) == DerivativeKind::CommandFilter;
    form_->setRowVisible(derivatives_, derivatives);
    form_->setRowVisible(cf_omega_, derivatives && filtered);
    form_->setRowVisible(cf_zeta_, derivatives && filtered);
    form_->setRowVisible(cf_compensation_, derivatives && filtered);
    set_running(running_);
}

void ControllerPanel::read(const RunConfig& config) {
    const QSignalBlocker block(kind_);
    set_enum_value(kind_, config.controller);
    for (const GainField& field : gains_) {
        field.box->set_si(config.gains.get(field.kind)[field.member]);
    }
    stimulus_->read(config.stimulus);
    {
        const QSignalBlocker block_derivatives(derivatives_);
        set_enum_value(derivatives_, config.derivatives.kind);
    }
    cf_omega_->set_si(config.derivatives.command_filter.omega_rad_s);
    cf_zeta_->set_si(config.derivatives.command_filter.zeta);
    {
        const QSignalBlocker block_compensation(cf_compensation_);
        cf_compensation_->setChecked(config.derivatives.command_filter.compensation);
    }
    recording_->setText(QString::fromStdString(config.replay.path));
    recording_column_->setText(QString::fromStdString(config.replay.column));
    show_rows();
}

void ControllerPanel::write(RunConfig& config) const {
    config.controller = enum_value<ControllerKind>(kind_);
    for (const GainField& field : gains_)
        config.gains.edit(field.kind)[field.member] = field.box->si();
    config.stimulus = stimulus_->wave();
    config.derivatives.kind = enum_value<DerivativeKind>(derivatives_);
    config.derivatives.command_filter = {cf_omega_->si(), cf_zeta_->si(),
                                         cf_compensation_->isChecked()};
    if (config.replay.path != recording_->text().toStdString() ||
        config.replay.column != recording_column_->text().toStdString()) {
        config.replay = ReplayConfig{};  // another file: its track is read when checked
        config.replay.path = recording_->text().toStdString();
        config.replay.column = recording_column_->text().toStdString();
    }
}

void ControllerPanel::set_running(bool running) {
    running_ = running;
    const ControllerKind kind = enum_value<ControllerKind>(kind_);
    kind_->setEnabled(!running);
    for (const PresetButton& preset : presets_) {
        preset.button->setEnabled(!running || kind == preset.kind);
    }
    stimulus_->setEnabled(!running);  // the open-loop stimulus is not a live setting
    recording_row_->setEnabled(!running);
    recording_column_->setEnabled(!running);
    for (QWidget* w : {static_cast<QWidget*>(derivatives_), static_cast<QWidget*>(cf_omega_),
                       static_cast<QWidget*>(cf_zeta_), static_cast<QWidget*>(cf_compensation_)})
        w->setEnabled(!running);  // the controller is built with them: not live either
}

}  // namespace hil::ui
