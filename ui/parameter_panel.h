#pragma once

#include <QWidget>

#include "app/run_config.h"

class QCheckBox;
class QLabel;
class QTableView;
class QTableWidget;

namespace hil::ui {

class ParameterTableModel;

// The Parameters dock: the table of docs/model.md §1's parameters, the "controller model: same as
// plant" switch, Table 3 defaults, and the message line where a refused cell says why.
class ParameterPanel : public QWidget {
    Q_OBJECT
  public:
    explicit ParameterPanel(QWidget* parent = nullptr);

    void read(const RunConfig& config);
    void write(RunConfig& config) const;

    ParameterTableModel* model() const { return model_; }
    QTableView* view() const { return view_; }
    QCheckBox* same_as_plant() const { return same_as_plant_; }
    QLabel* message() const { return message_; }
    // With plant.model "fmu": the FMU's parameters (name, value, unit, range, description);
    // Table 3's table is then the controller's model. Hidden for the native plants.
    QTableWidget* fmu_table() const { return fmu_table_; }

  signals:
    void changed();  // an accepted edit (the window posts it to a running loop)

  private:
    void show_message(const QString& text, bool error);
    void read_fmu(const RunConfig& config);
    void fmu_cell_edited(int row, int column);

    ParameterTableModel* model_;
    QTableView* view_;
    QCheckBox* same_as_plant_;
    QLabel* message_;
    QLabel* fmu_label_;
    QTableWidget* fmu_table_;
    bool filling_fmu_ = false;
};

}  // namespace hil::ui
