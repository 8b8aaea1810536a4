#pragma once

#include <QStyledItemDelegate>

namespace hil::ui {

class ParameterTableModel;

// The cell editor of the parameter table: a line edit whose every keystroke previews the derived
// values (ParameterTableModel::preview); committing hands the text to setData, which refuses a
// bad value and leaves the cell unchanged.
class ParameterDelegate : public QStyledItemDelegate {
    Q_OBJECT
  public:
    ParameterDelegate(ParameterTableModel* model, QObject* parent);

    QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& option,
                          const QModelIndex& index) const override;
    void setEditorData(QWidget* editor, const QModelIndex& index) const override;
    void setModelData(QWidget* editor, QAbstractItemModel* model,
                      const QModelIndex& index) const override;
    void destroyEditor(QWidget* editor, const QModelIndex& index) const override;

  private:
    ParameterTableModel* model_;
};

}  // namespace hil::ui
