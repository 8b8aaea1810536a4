#include "ui/parameter_delegate.h"

#include <QLineEdit>
#include <QPersistentModelIndex>

#include "ui/parameter_table_model.h"

namespace hil::ui {

ParameterDelegate::ParameterDelegate(ParameterTableModel* model, QObject* parent)
    : QStyledItemDelegate(parent), model_(model) {}

QWidget* ParameterDelegate::createEditor(QWidget* parent, const QStyleOptionViewItem&,
                                         const QModelIndex& index) const {
    auto* editor = new QLineEdit(parent);
    editor->setFrame(false);
    const QPersistentModelIndex where(index);
    ParameterTableModel* model = model_;
    connect(editor, &QLineEdit::textEdited, editor, [model, where](const QString& text) {
        if (where.isValid()) model->preview(where, text);
    });
    return editor;
}

void ParameterDelegate::setEditorData(QWidget* editor, const QModelIndex& index) const {
    static_cast<QLineEdit*>(editor)->setText(index.data(Qt::EditRole).toString());
}

void ParameterDelegate::setModelData(QWidget* editor, QAbstractItemModel* model,
                                     const QModelIndex& index) const {
    model->setData(index, static_cast<QLineEdit*>(editor)->text(), Qt::EditRole);
}

void ParameterDelegate::destroyEditor(QWidget* editor, const QModelIndex& index) const {
    model_->clear_preview();
    QStyledItemDelegate::destroyEditor(editor, index);
}

}  // namespace hil::ui
