#include "ui/parameter_table_model.h"

#include <QBrush>
#include <QColor>
#include <QFont>
#include <algorithm>
#include <cmath>

#include "ui/units.h"

namespace hil::ui {

namespace {

QString text_of(std::string_view s) {
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

QString derived_text(double value) {
    return std::isfinite(value) ? QString::number(value, 'g', 6) : QString::fromUtf8("—");
}

QString value_text(double value, int role) {
    return role == Qt::EditRole ? shortest_text(value) : QString::number(value, 'g', 6);
}

int primary_count() { return static_cast<int>(parameter_table().size()); }

}  // namespace

ParameterTableModel::ParameterTableModel(QObject* parent) : QAbstractTableModel(parent) {}

int ParameterTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : primary_count() + static_cast<int>(derived_table().size());
}

int ParameterTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : kColumnCount;
}

bool ParameterTableModel::is_derived_row(int row) const { return row >= primary_count(); }

int ParameterTableModel::row_of(std::string_view key) const {
    const auto table = parameter_table();
    for (int i = 0; i < primary_count(); ++i) {
        if (table[static_cast<std::size_t>(i)].key == key) return i;
    }
    const auto derived = derived_table();
    for (std::size_t i = 0; i < derived.size(); ++i) {
        if (derived[i].key == key) return primary_count() + static_cast<int>(i);
    }
    return -1;
}

double ParameterTableModel::model_value(const ParameterInfo& info) const {
    for (const auto& [key, value] : overrides_) {
        if (key == info.key) return value;
    }
    return plant_.*info.member;
}

PlantParameters ParameterTableModel::controller_model() const {
    PlantParameters model = plant_;
    for (const auto& [key, value] : overrides_) {
        if (const ParameterInfo* info = find_parameter(key)) model.*info->member = value;
    }
    return model;
}

QVariant ParameterTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid()) return {};
    const int row = index.row();
    const int column = index.column();
    if (is_derived_row(row)) {
        const DerivedInfo& info = derived_table()[static_cast<std::size_t>(row - primary_count())];
        const bool previewing = preview_plant_ || preview_model_;
        if (role == Qt::DisplayRole) {
            switch (column) {
                case kSymbol:
                    return text_of(info.symbol);
                case kPlant:
                    return derived_text(derive(preview_plant_.value_or(plant_)).*info.member);
                case kModel:
                    return derived_text(derive(preview_model_.value_or(controller_model())).*
                                        info.member);
                case kUnit:
                    return text_of(info.unit);
                case kDescription:
                    return "derived: " + text_of(info.formula);
            }
        }
        if (role == Qt::BackgroundRole) return QBrush(QColor(236, 238, 242));
        if (role == Qt::ForegroundRole && previewing && (column == kPlant || column == kModel)) {
            return QBrush(QColor(20, 90, 200));  // what the typed value would give
        }
        if (role == Qt::ToolTipRole) return "derived (read-only): " + text_of(info.formula);
        return {};
    }
    const ParameterInfo& info = parameter_table()[static_cast<std::size_t>(row)];
    const bool overridden = std::any_of(overrides_.begin(), overrides_.end(),
                                        [&](const auto& o) { return o.first == info.key; });
    switch (role) {
        case Qt::DisplayRole:
        case Qt::EditRole:
            switch (column) {
                case kSymbol:
                    return text_of(info.symbol);
                // Shown to 6 digits; the editor (and the tooltip) hold the exact value.
                case kPlant:
                    return value_text(plant_.*info.member, role);
                case kModel:
                    return value_text(model_value(info), role);
                case kUnit:
                    return text_of(info.unit);
                case kDescription:
                    return text_of(info.description);
            }
            return {};
        case Qt::ToolTipRole:
            return QString("%1 (%2) = %6 %5; allowed [%3, %4] %5")
                .arg(text_of(info.key), text_of(info.description), shortest_text(info.min),
                     shortest_text(info.max), text_of(info.unit),
                     shortest_text(column == kModel ? model_value(info) : plant_.*info.member));
        case Qt::ForegroundRole:
            if (column == kModel && follows_plant_) return QBrush(QColor(140, 140, 140));
            return {};
        case Qt::FontRole:
            if (column == kModel && overridden) {
                QFont bold;
                bold.setBold(true);
                return bold;
            }
            return {};
    }
    return {};
}

Qt::ItemFlags ParameterTableModel::flags(const QModelIndex& index) const {
    if (!index.isValid()) return Qt::NoItemFlags;
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    if (is_derived_row(index.row()) || !editable_) return f;
    if (index.column() == kPlant || (index.column() == kModel && !follows_plant_))
        f |= Qt::ItemIsEditable;
    return f;
}

QVariant ParameterTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal) return {};
    if (role == Qt::ToolTipRole && section == kModel) {
        return "the controller's own model of the plant: the plant's values unless overridden "
               "(\"same as plant\" off)";
    }
    if (role != Qt::DisplayRole) return {};
    switch (section) {
        case kSymbol:
            return "Symbol";
        case kPlant:
            return "Plant";
        case kModel:
            return "Ctrl model";
        case kUnit:
            return "Unit";
        case kDescription:
            return "Description";
    }
    return {};
}

QString ParameterTableModel::refusal(const ParameterInfo& info, double value,
                                     bool model_column) const {
    const std::string range = check_range(info, value);
    if (!range.empty()) return QString::fromStdString(range);
    PlantParameters candidate = model_column ? controller_model() : plant_;
    candidate.*info.member = value;
    QStringList problems;
    for (const ParameterProblem& problem : validate(candidate))
        problems << QString::fromStdString(problem.message);
    if (!model_column && follows_plant_ == false) {
        // The controller's model takes the plant's value where it has no override of its own.
        PlantParameters model = controller_model();
        if (std::none_of(overrides_.begin(), overrides_.end(),
                         [&](const auto& o) { return o.first == info.key; })) {
            model.*info.member = value;
        }
        for (const ParameterProblem& problem : validate(model)) {
            problems << "the controller's model: " + QString::fromStdString(problem.message);
        }
    }
    return problems.join("; ");
}

bool ParameterTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (role != Qt::EditRole || !(flags(index) & Qt::ItemIsEditable)) return false;
    clear_preview();
    const ParameterInfo& info = parameter_table()[static_cast<std::size_t>(index.row())];
    const bool model_column = index.column() == kModel;
    const double before = model_column ? model_value(info) : plant_.*info.member;
    double number = 0.0;
    QString why;
    if (!parse_number(value.toString(), &number)) {
        why = QString("%1: \"%2\" is not a number; allowed [%3, %4] %5")
                  .arg(text_of(info.key), value.toString(), shortest_text(info.min),
                       shortest_text(info.max), text_of(info.unit));
    } else {
        why = refusal(info, number, model_column);
    }
    if (!why.isEmpty()) {
        emit edit_refused("Refused, " + text_of(info.key) + " stays " + shortest_text(before) +
                          ": " + why);
        return false;
    }
    if (model_column) {
        std::erase_if(overrides_, [&](const auto& o) { return o.first == info.key; });
        if (number != plant_.*info.member) overrides_.emplace_back(std::string(info.key), number);
    } else {
        plant_.*info.member = number;
    }
    refresh_rows(index.row(), index.row());
    refresh_derived();
    emit parameters_changed();
    return true;
}

void ParameterTableModel::set_parameters(const PlantParameters& plant, const Overrides& overrides) {
    beginResetModel();
    plant_ = plant;
    overrides_ = overrides;
    follows_plant_ = overrides.empty();
    preview_plant_.reset();
    preview_model_.reset();
    endResetModel();
}

void ParameterTableModel::set_model_follows_plant(bool follows) {
    if (follows == follows_plant_) return;
    follows_plant_ = follows;
    if (follows) overrides_.clear();
    refresh_rows(0, rowCount() - 1);
    emit parameters_changed();
}

void ParameterTableModel::preview(const QModelIndex& index, const QString& text) {
    if (!index.isValid() || is_derived_row(index.row())) return;
    const ParameterInfo& info = parameter_table()[static_cast<std::size_t>(index.row())];
    double number = 0.0;
    preview_plant_.reset();
    preview_model_.reset();
    if (parse_number(text, &number)) {
        if (index.column() == kModel) {
            preview_model_ = controller_model();
            preview_model_.value().*info.member = number;
        } else {
            preview_plant_ = plant_;
            preview_plant_.value().*info.member = number;
            if (follows_plant_) preview_model_ = preview_plant_;
        }
    }
    refresh_derived();
}

void ParameterTableModel::clear_preview() {
    if (!preview_plant_ && !preview_model_) return;
    preview_plant_.reset();
    preview_model_.reset();
    refresh_derived();
}

void ParameterTableModel::refresh_rows(int first, int last) {
    emit dataChanged(index(first, 0), index(last, kColumnCount - 1));
}

void ParameterTableModel::refresh_derived() { refresh_rows(primary_count(), rowCount() - 1); }

}  // namespace hil::ui
