#pragma once

#include <QStringList>
#include <QWidget>

class QLabel;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace hil::ui {

class RunHistory;

// The Runs dock: the run history (label, outcome, rows, error metrics, exported or not), how many
// runs to keep, and the recordings folder. Selecting a run and "Export…" copies its CSV; the
// window does the asking and the files. A run's label is the user's to type (double-click or F2
// on it); an overlaid run's label is bold, in its overlay's colour, and its Overlay button reads
// Remove overlay.
class RunsPanel : public QWidget {
    Q_OBJECT
  public:
    explicit RunsPanel(RunHistory& history, QWidget* parent = nullptr);

    void set_folder(const QString& folder);
    void set_overlaid(const QStringList& csv_paths);  // by slot (empty: a free slot)
    int selected() const;                             // history index, -1 for none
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
    void overlay_requested(int index);  // overlay that run, or remove its overlay if it has one
    void rename_requested(int index, const QString& label);
    void open_csv_requested();  // a run's CSV from disk, as an overlay
    void clear_overlay_requested();
    void keep_requested(int runs);
    void folder_requested();

  private:
    void refresh();
    void update_overlay_button();

    RunHistory& history_;
    QTableWidget* table_;
    QSpinBox* keep_;
    QPushButton* export_;
    QPushButton* overlay_;
    QPushButton* open_csv_;
    QPushButton* no_overlay_;
    QPushButton* folder_button_;
    QLabel* folder_;
    QStringList overlaid_;
    bool refreshing_ = false;
};

}  // namespace hil::ui
