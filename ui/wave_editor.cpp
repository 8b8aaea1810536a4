#include "ui/wave_editor.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QToolButton>

#include "ui/dialog_folder.h"
#include "ui/enum_combo.h"
#include "ui/exact_spin_box.h"
#include "ui/units.h"

namespace hil::ui {

namespace {

ExactSpinBox* spin(QWidget* parent, double per_si, double min, double max, int decimals,
                   const QString& suffix) {
    auto* box = new ExactSpinBox(per_si, parent);
    box->setRange(min, max);
    box->setDecimals(decimals);
    box->setSuffix(" " + suffix);
    return box;
}

}  // namespace

WaveEditor::WaveEditor(const Units& units, QWidget* parent)
    : QWidget(parent), units_(units), form_(new QFormLayout(this)), kind_(new QComboBox(this)) {
    form_->setContentsMargins(0, 0, 0, 0);
    form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    add_enum_items<WaveKind>(kind_,
                             [&](WaveKind k) { return units.allow_csv || k != WaveKind::Table; });
    form_->addRow("Shape", kind_);

    const double a = units.amplitude_max;
    const double k = units.per_si;
    const QString u = units.unit;
    const struct {
        const char* label;
        double per_si, min, max;
        int decimals;
        QString suffix;
    } specs[kFieldCount] = {
        {"Amplitude", k, units.amplitude_min, a, 4, u},
        {"Frequency", 1, kFrequencyRange.min, kFrequencyRange.max, 3, "Hz"},
        {"Phase", kDegPerRad, -360, 360, 2, "deg"},
        {"Offset", k, -a, a, 4, u},
        {"Step at", 1, 0, kDurationRange.max, 3, "s"},
        {"Initial", k, -a, a, 4, u},
        {"From f0", 1, kFrequencyRange.min, kFrequencyRange.max, 3, "Hz"},
        {"To f1", 1, kFrequencyRange.min, kFrequencyRange.max, 3, "Hz"},
        {"Sweep time", 1, kSweepDurationRange.min, kSweepDurationRange.max, 3, "s"},
    };
    for (int f = 0; f < kFieldCount; ++f) {
        fields_[f] = spin(this, specs[f].per_si, specs[f].min, specs[f].max, specs[f].decimals,
                          specs[f].suffix);
        form_->addRow(specs[f].label, fields_[f]);
        fields_[f]->set_label(specs[f].label);
        connect(fields_[f], &ExactSpinBox::edited, this, &WaveEditor::changed);
    }
    file_row_ = new QWidget(this);
    auto* row = new QHBoxLayout(file_row_);
    row->setContentsMargins(0, 0, 0, 0);
    file_ = new QLineEdit(file_row_);
    file_->setPlaceholderText("t_s,theta_deg rows");
    auto* browse = new QToolButton(file_row_);
    browse->setText("…");
    row->addWidget(file_, 1);
    row->addWidget(browse);
    form_->addRow("File", file_row_);
    connect(browse, &QToolButton::clicked, this, [this] {
        const QString from = file_->text().isEmpty() ? dialog_folder("trajectory") : file_->text();
        const QString path = QFileDialog::getOpenFileName(this, "Trajectory CSV", from,
                                                          "CSV (*.csv);;All files (*)");
        remember_dialog_folder("trajectory", path);
        if (!path.isEmpty()) {
            file_->setText(path);
            emit changed();
        }
    });
    connect(file_, &QLineEdit::editingFinished, this, &WaveEditor::changed);
    connect(kind_, &QComboBox::currentIndexChanged, this, [this] {
        show_fields();
        emit changed();
    });
    read(WaveConfig{});
}

void WaveEditor::show_fields() {
    const auto kind = enum_value<WaveKind>(kind_);
    auto visible = [&](Field f) {
        switch (kind) {
            case WaveKind::Sine:
                return f == kAmplitude || f == kFrequency || f == kPhase || f == kOffset;
            case WaveKind::Step:
                return f == kAmplitude || f == kStepTime || f == kInitial;
            case WaveKind::Square:
                return f == kAmplitude || f == kFrequency || f == kOffset;
            case WaveKind::Chirp:
                return f == kAmplitude || f == kF0 || f == kF1 || f == kSweep;
            case WaveKind::Table:
                return false;
        }
        return false;
    };
    for (int f = 0; f < kFieldCount; ++f)
        form_->setRowVisible(fields_[f], visible(static_cast<Field>(f)));
    form_->setRowVisible(file_row_, kind == WaveKind::Table);
}

void WaveEditor::read(const WaveConfig& wave) {
    const WaveShape& w = wave.shape;
    const double si[kFieldCount] = {w.amplitude, w.frequency_hz, w.phase_rad,
                                    w.offset,    w.step_time_s,  w.initial,
                                    w.f0_hz,     w.f1_hz,        w.sweep_duration_s};
    for (int f = 0; f < kFieldCount; ++f) fields_[f]->set_si(si[f]);
    const QSignalBlocker block_kind(kind_);
    const QSignalBlocker block_file(file_);
    set_enum_value(kind_, w.kind);
    file_->setText(QString::fromStdString(wave.table_file));
    show_fields();
}

WaveConfig WaveEditor::wave() const {
    WaveConfig out;
    WaveShape& w = out.shape;
    w.kind = enum_value<WaveKind>(kind_);
    w.amplitude = fields_[kAmplitude]->si();
    w.frequency_hz = fields_[kFrequency]->si();
    w.phase_rad = fields_[kPhase]->si();
    w.offset = fields_[kOffset]->si();
    w.step_time_s = fields_[kStepTime]->si();
    w.initial = fields_[kInitial]->si();
    w.f0_hz = fields_[kF0]->si();
    w.f1_hz = fields_[kF1]->si();
    w.sweep_duration_s = fields_[kSweep]->si();
    if (w.kind == WaveKind::Table) out.table_file = file_->text().toStdString();
    return out;
}

void WaveEditor::set_running(bool running) {
    kind_->setEnabled(!running);
    file_row_->setEnabled(!running);
}

}  // namespace hil::ui
