#pragma once

#include <QWidget>

class QLabel;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace hil::ui {

class RunHistory;

// The Runs dock: the run history (label, outcome, rows, error metrics, exported or not), how many
// runs to keep, and the recordings folder. Selecting a run and "Export…" copies its CSV; the
// window does the asking and the files.
class RunsPanel : public QWidget {
    Q_OBJECT
  public:
    explicit RunsPanel(RunHistory& history, QWidget* parent = nullptr);

    void set_folder(const QString& folder);
    int selected() const;  // history index, -1 for none
    void select(int index);

    QTableWidget* table() const { return table_; }
    QSpinBox* keep() const { return keep_; }
    QPushButton* export_button() const { return export_; }
    QPushButton* overlay_button() const { return overlay_; }
    QPushButton* open_csv_button() const { return open_csv_; }
    QPushButton* no_overlay_button() const { return no_overlay_; }
    QPushButton* folder_button() const { return folder_button_; }
    QLabel* folder_label() const { return folder_; }

  signals:
    void export_requested(int index);
    void overlay_requested(int index);  // draw that run faded under the current one
    void open_csv_requested();          // a run's CSV from disk, as an overlay
    void clear_overlay_requested();
    void keep_requested(int runs);
    void folder_requested();

  private:
    void refresh();

    RunHistory& history_;
    QTableWidget* table_;
    QSpinBox* keep_;
    QPushButton* export_;
    QPushButton* overlay_;
    QPushButton* open_csv_;
    QPushButton* no_overlay_;
    QPushButton* folder_button_;
    QLabel* folder_;
};

}  // namespace hil::ui
