#include "ui/fault_list_editor.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QHeaderView>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "app/json_reader.h"
#include "app/rig_fields.h"
#include "ui/enum_combo.h"
#include "ui/fault_units.h"

namespace hil::ui {

QJsonValue typed_number(const QString& text) {
    const QString t = text.trimmed();
    if (t.isEmpty()) return QJsonValue(QJsonValue::Undefined);
    bool ok = false;
    const double v = QLocale::c().toDouble(t, &ok);
    return ok && std::isfinite(v) ? QJsonValue(v) : QJsonValue(t);
}

namespace {

QString number_or_empty(double v) { return std::isfinite(v) ? app::number_text(v) : QString(); }

}  // namespace

FaultListEditor::FaultListEditor(QWidget* parent)
    : QWidget(parent),
      table_(new QTableWidget(0, kColumnCount, this)),
      at_(new QLineEdit(this)),
      target_(new QComboBox(this)),
      kind_(new QComboBox(this)),
      value_(new QLineEdit(this)),
      value_rule_(new QLabel(this)),
      until_(new QLineEdit(this)),
      add_(new QPushButton("Add", this)),
      apply_(new QPushButton("Change row", this)),
      remove_(new QPushButton("Remove", this)),
      inject_(new QPushButton("Inject now", this)),
      message_(new QLabel(this)) {
    table_->setObjectName("faults_table");
    table_->setHorizontalHeaderLabels({"at [s]", "target", "kind", "value", "until [s]"});
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);  // edited through the form
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    // Room for five rows: the dock is short on a small screen, and the table scrolls beyond.
    const int row_px = table_->fontMetrics().height() + 6;
    table_->setMinimumHeight(4 * row_px);
    table_->setMaximumHeight(7 * row_px);
    at_->setObjectName("fault_at");
    at_->setPlaceholderText("0 s");
    until_->setObjectName("fault_until");
    until_->setPlaceholderText("never (holds to the end)");
    value_->setObjectName("fault_value");
    value_rule_->setObjectName("fault_value_rule");
    value_rule_->setWordWrap(true);
    value_rule_->setStyleSheet("color: #555;");
    add_enum_items<FaultTarget>(target_);
    message_->setObjectName("faults_message");
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    message_->hide();
    add_->setToolTip("add the form's fault to the scheduled faults");
    apply_->setToolTip("replace the selected row with the form's fault");
    remove_->setToolTip("remove the selected row");
    inject_->setToolTip(
        "while running: the form's fault takes effect at the loop's next period and holds to "
        "the end of the run (logged in the CSV as a change)");

    auto* form = new QFormLayout;
    form->setContentsMargins(0, 0, 0, 0);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    form->addRow("At [s]", at_);
    form->addRow("Target", target_);
    form->addRow("Kind", kind_);
    form->addRow("Value", value_);
    form->addRow(value_rule_);
    form->addRow("Until [s]", until_);
    auto* buttons = new QGridLayout;
    buttons->addWidget(add_, 0, 0);
    buttons->addWidget(apply_, 0, 1);
    buttons->addWidget(remove_, 0, 2);
    buttons->addWidget(inject_, 1, 0, 1, 3);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(table_);
    layout->addLayout(form);
    layout->addLayout(buttons);
    layout->addWidget(message_);

    connect(target_, &QComboBox::currentIndexChanged, this, [this] {
        fill_kinds();
        show_value_rule();
    });
    connect(kind_, &QComboBox::currentIndexChanged, this, &FaultListEditor::show_value_rule);
    connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
        if (table_->currentRow() >= 0) load_form(table_->currentRow());
        update_buttons();
    });
    connect(add_, &QPushButton::clicked, this, [this] {
        if (faults_.count == kMaxFaults) {
            show_message(QString("Not added: the list has %1 faults, at most %1 are allowed")
                             .arg(kMaxFaults),
                         true);
            return;
        }
        const auto fault = form_fault(static_cast<int>(faults_.count), false);
        if (!fault) return;
        faults_.add(*fault);
        fill_table();
        table_->selectRow(static_cast<int>(faults_.count) - 1);
        show_message(QString("faults[%1] added").arg(faults_.count - 1), false);
        emit changed();
    });
    connect(apply_, &QPushButton::clicked, this, [this] {
        const int row = table_->currentRow();
        if (row < 0 || row >= static_cast<int>(faults_.count)) return;
        const auto fault = form_fault(row, false);
        if (!fault) return;
        faults_.items[static_cast<std::size_t>(row)] = *fault;
        fill_table();
        table_->selectRow(row);
        show_message(QString("faults[%1] changed").arg(row), false);
        emit changed();
    });
    connect(remove_, &QPushButton::clicked, this, [this] {
        const int row = table_->currentRow();
        if (row < 0 || row >= static_cast<int>(faults_.count)) return;
        FaultList kept;
        for (std::size_t i = 0; i < faults_.count; ++i)
            if (static_cast<int>(i) != row) kept.add(faults_.items[i]);
        faults_ = kept;
        fill_table();
        show_message(QString("faults[%1] removed").arg(row), false);
        emit changed();
    });
    connect(inject_, &QPushButton::clicked, this, [this] {
        // The index it will have in the run is the window's to say; the form is checked as a row.
        const auto fault = form_fault(static_cast<int>(faults_.count), true);
        if (!fault) return;
        // The form now holds the injected fault, not the selected row's: let go of the row, so
        // that Change row cannot overwrite it with the injected values later.
        table_->clearSelection();
        table_->setCurrentCell(-1, -1);
        update_buttons();
        emit inject_requested(*fault);
    });
    fill_kinds();
    show_value_rule();
    update_buttons();
}

void FaultListEditor::read(const FaultList& faults) {
    faults_ = faults;
    fill_table();
    message_->hide();
}

void FaultListEditor::set_running(bool running) {
    running_ = running;
    update_buttons();
}

void FaultListEditor::update_buttons() {
    const bool selected = table_->currentRow() >= 0 && !table_->selectedItems().isEmpty();
    add_->setEnabled(!running_);
    apply_->setEnabled(!running_ && selected);
    remove_->setEnabled(!running_ && selected);
    inject_->setEnabled(running_);
}

void FaultListEditor::fill_table() {
    const QSignalBlocker block(table_);
    table_->clearContents();
    table_->setRowCount(static_cast<int>(faults_.count));
    for (std::size_t i = 0; i < faults_.count; ++i) {
        const FaultSpec& f = faults_.items[i];
        const QString cells[kColumnCount] = {
            app::number_text(f.at_s), app::qt_name(f.target), app::qt_name(f.kind),
            app::fault_takes_value(f.kind, f.target)
                ? (shown_value(f) + " " + shown_value_unit(f.kind, f.target).unit).trimmed()
                : "–",
            number_or_empty(f.until_s)};
        for (int c = 0; c < kColumnCount; ++c)
            table_->setItem(static_cast<int>(i), c, new QTableWidgetItem(cells[c]));
    }
    table_->clearSelection();
    table_->setCurrentCell(-1, -1);
    update_buttons();
}

void FaultListEditor::fill_kinds() {
    const FaultTarget target = enum_value<FaultTarget>(target_);
    const FaultKind before = enum_value<FaultKind>(kind_);
    const QSignalBlocker block(kind_);
    kind_->clear();
    add_enum_items<FaultKind>(kind_, [target](FaultKind k) { return fits(target, k); });
    set_enum_value(kind_, before);
}

void FaultListEditor::show_value_rule() {
    const FaultKind kind = enum_value<FaultKind>(kind_);
    const FaultTarget target = enum_value<FaultTarget>(target_);
    const app::FaultValueRule rule = app::fault_value_rule(kind, target);
    value_->setEnabled(rule.needed);
    if (!rule.needed) {
        value_rule_->setText("this kind takes no value");
        return;
    }
    const ShownUnit u = shown_value_unit(kind, target);
    const Range shown{rule.range.min * u.scale, rule.range.max * u.scale};
    value_rule_->setText("value in " + shown_range_text(shown, u.unit) + " (" + rule.meaning +
                         (u.scale != 1.0 ? "; the config keeps " + rule.unit : QString()) + ")");
}

void FaultListEditor::load_form(int row) {
    if (row < 0 || row >= static_cast<int>(faults_.count)) return;
    const FaultSpec& f = faults_.items[static_cast<std::size_t>(row)];
    at_->setText(app::number_text(f.at_s));
    set_enum_value(target_, f.target);
    set_enum_value(kind_, f.kind);
    value_->setText(app::fault_takes_value(f.kind, f.target) ? shown_value(f) : QString());
    until_->setText(number_or_empty(f.until_s));
}

std::optional<FaultSpec> FaultListEditor::form_fault(int index, bool injected) {
    const FaultTarget target = enum_value<FaultTarget>(target_);
    const FaultKind kind = enum_value<FaultKind>(kind_);
    QJsonObject item{{"target", app::qt_name(target)}, {"kind", app::qt_name(kind)}};
    auto put = [&item](const char* key, const QLineEdit* field) {
        const QJsonValue v = typed_number(field->text());
        if (!v.isUndefined()) item[key] = v;
    };
    if (!injected) {
        put("at_s", at_);
        put("until_s", until_);
    }
    app::ConfigErrors errors(injected ? "Not injected" : "Refused");
    const QString path = QString("faults[%1]").arg(index);
    if (app::fault_takes_value(kind, target)) {
        // Typed in the shown unit: checked there (the message in that unit), then taken to SI.
        const ShownUnit u = shown_value_unit(kind, target);
        const app::FaultValueRule rule = app::fault_value_rule(kind, target);
        const Range shown{rule.range.min * u.scale, rule.range.max * u.scale};
        const QJsonValue typed = typed_number(value_->text());
        if (typed.isDouble() && !shown.contains(typed.toDouble()))
            errors.add(path + ".value", "value " + app::number_text(typed.toDouble()) + " " +
                                            u.unit + " is outside the allowed range " +
                                            shown_range_text(shown, u.unit) + " (" + rule.meaning +
                                            ")");
        else if (typed.isDouble())
            item["value"] = typed.toDouble() * u.to_si;
        else if (!typed.isUndefined())
            item["value"] = typed;
    }
    FaultList out;
    if (errors.empty()) app::read_fault(item, path, plant_, errors, out);
    if (!errors.empty()) {
        show_message(errors.lines().join("\n") + " (nothing was changed)", true);
        emit refused(errors.lines().join("\n"));
        return std::nullopt;
    }
    return out.items[0];
}

void FaultListEditor::show_message(const QString& text, bool error) {
    message_->setStyleSheet(error ? "color: #8a0000; font-weight: bold;" : "color: #1d5e1d;");
    message_->setText(text);
    message_->show();
}

}  // namespace hil::ui
