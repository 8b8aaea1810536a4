#include "ui/parameter_panel.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableView>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "fmi/fmu_plant.h"
#include "ui/parameter_delegate.h"
#include "ui/parameter_table_model.h"

namespace hil::ui {

ParameterPanel::ParameterPanel(QWidget* parent)
    : QWidget(parent),
      model_(new ParameterTableModel(this)),
      view_(new QTableView(this)),
      same_as_plant_(new QCheckBox("Controller model: same as plant", this)),
      message_(new QLabel(this)),
      fmu_label_(new QLabel(this)),
      fmu_table_(new QTableWidget(0, 5, this)) {
    view_->setObjectName("parameter_table");
    view_->setModel(model_);
    view_->setItemDelegate(new ParameterDelegate(model_, view_));
    view_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                           QAbstractItemView::AnyKeyPressed);
    view_->setSelectionBehavior(QAbstractItemView::SelectItems);
    view_->setAlternatingRowColors(false);
    view_->verticalHeader()->hide();
    view_->verticalHeader()->setDefaultSectionSize(view_->fontMetrics().height() + 6);
    auto* header = view_->horizontalHeader();
    header->setSectionResizeMode(QHeaderView::ResizeToContents);
    header->setSectionResizeMode(ParameterTableModel::kDescription, QHeaderView::Stretch);
    header->setMinimumSectionSize(40);
    view_->setWordWrap(false);

    same_as_plant_->setChecked(true);
    same_as_plant_->setToolTip(
        "Off: the controller's own model may differ from the plant (mismatch "
        "tests); edit the \"Controller model\" column");
    auto* defaults = new QPushButton("Table 3 defaults", this);
    defaults->setToolTip("The paper's Table 3 values (docs/model.md §1.1), no overrides");

    message_->setObjectName("parameter_message");
    message_->setWordWrap(true);
    message_->hide();

    fmu_label_->setObjectName("fmu_plant_label");
    fmu_label_->setWordWrap(true);
    fmu_table_->setObjectName("fmu_parameter_table");
    fmu_table_->setHorizontalHeaderLabels(
        {"FMU parameter", "Value", "Unit", "Range", "Description"});
    fmu_table_->verticalHeader()->hide();
    fmu_table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    fmu_table_->horizontalHeader()->setSectionResizeMode(4, QHeaderView::Stretch);
    fmu_table_->setWordWrap(false);
    fmu_label_->hide();
    fmu_table_->hide();
    connect(fmu_table_, &QTableWidget::cellChanged, this, &ParameterPanel::fmu_cell_edited);

    auto* top = new QHBoxLayout;
    top->addWidget(same_as_plant_);
    top->addStretch();
    top->addWidget(defaults);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(fmu_label_);
    layout->addWidget(fmu_table_, 1);
    layout->addLayout(top);
    layout->addWidget(view_, 1);
    layout->addWidget(message_);

    connect(same_as_plant_, &QCheckBox::toggled, this,
            [this](bool on) { model_->set_model_follows_plant(on); });
    connect(defaults, &QPushButton::clicked, this, [this] {
        model_->set_parameters(PlantParameters{}, {});
        same_as_plant_->setChecked(true);
        show_message("Table 3 defaults restored", false);
        emit changed();
    });
    connect(model_, &ParameterTableModel::edit_refused, this,
            [this](const QString& why) { show_message(why, true); });
    connect(model_, &ParameterTableModel::parameters_changed, this, [this] {
        message_->hide();
        emit changed();
    });
}

void ParameterPanel::read(const RunConfig& config) {
    model_->set_parameters(config.plant, config.controller_model_overrides);
    const QSignalBlocker block(same_as_plant_);
    same_as_plant_->setChecked(model_->model_follows_plant());
    message_->hide();
    read_fmu(config);
}

void ParameterPanel::write(RunConfig& config) const {
    config.plant = model_->plant();
    config.controller_model_overrides = model_->overrides();
    if (!config.plant_fmu || fmu_table_->isHidden()) return;
    config.plant_fmu->parameters.clear();  // every row's value: what the table shows runs
    for (int row = 0; row < fmu_table_->rowCount(); ++row)
        config.plant_fmu->parameters.emplace_back(
            fmu_table_->item(row, 0)->text().toStdString(),
            fmu_table_->item(row, 1)->data(Qt::UserRole).toDouble());
}

void ParameterPanel::read_fmu(const RunConfig& config) {
    const auto* fmu = dynamic_cast<const fmi::FmuPlantFactory*>(config.external_plant.get());
    fmu_label_->setVisible(fmu);
    fmu_table_->setVisible(fmu);
    if (!fmu) return;
    fmu_label_->setText("The plant is the FMU " + QString::fromStdString(fmu->label()) +
                        ": its parameters here (taken at the next Start). Table 3 below is the "
                        "controller's model.");
    const QSignalBlocker block(fmu_table_);
    filling_fmu_ = true;
    const auto parameters = fmu->parameters();
    fmu_table_->setRowCount(int(parameters.size()));
    for (int row = 0; row < int(parameters.size()); ++row) {
        const fmi::ScalarVariable& v = *parameters[std::size_t(row)];
        double value = v.start.value_or(0.0);
        for (const auto& [name, given] : config.plant_fmu->parameters)
            if (name == v.name) value = given;
        auto cell = [&](int column, const QString& text, bool editable) {
            auto* item = new QTableWidgetItem(text);
            if (!editable) item->setFlags(item->flags() & ~Qt::ItemIsEditable);
            fmu_table_->setItem(row, column, item);
            return item;
        };
        cell(0, QString::fromStdString(v.name), false);
        cell(1, QString::number(value, 'g', 10), v.type == "Real")->setData(Qt::UserRole, value);
        cell(2, QString::fromStdString(v.unit), false);
        cell(3,
             QString("[%1, %2]")
                 .arg(v.min ? QString::number(*v.min, 'g', 6) : QString("-inf"),
                      v.max ? QString::number(*v.max, 'g', 6) : QString("inf")),
             false);
        cell(4, QString::fromStdString(v.description), false);
    }
    filling_fmu_ = false;
}

// A typed value is taken exactly or refused in words (the value stays as it was).
void ParameterPanel::fmu_cell_edited(int row, int column) {
    if (filling_fmu_ || column != 1) return;
    QTableWidgetItem* item = fmu_table_->item(row, 1);
    const QString name = fmu_table_->item(row, 0)->text();
    const QString range = fmu_table_->item(row, 3)->text();
    bool ok = false;
    const double value = item->text().trimmed().toDouble(&ok);
    const QStringList bounds = range.mid(1, range.size() - 2).split(", ");
    const double low = bounds.value(0).toDouble(), high = bounds.value(1).toDouble();
    const bool inside = ok && std::isfinite(value) && (bounds.value(0) == "-inf" || value >= low) &&
                        (bounds.value(1) == "inf" || value <= high);
    const QSignalBlocker block(fmu_table_);
    if (!inside) {
        show_message(QString("%1 = \"%2\" refused: a number in %3 %4 (the FMU's range)")
                         .arg(name, item->text(), range, fmu_table_->item(row, 2)->text()),
                     true);
        item->setText(QString::number(item->data(Qt::UserRole).toDouble(), 'g', 10));
        return;
    }
    item->setData(Qt::UserRole, value);
    message_->hide();
    emit changed();
}

void ParameterPanel::show_message(const QString& text, bool error) {
    message_->setText(text);
    message_->setStyleSheet(error ? "QLabel { color: #a00000; background: #fde8e8; padding: 4px; }"
                                  : "QLabel { color: #205020; padding: 4px; }");
    message_->show();
}

}  // namespace hil::ui
