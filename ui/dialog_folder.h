#pragma once

#include <QString>

namespace hil::ui {

// Where a file dialog opens: the folder the user last took a file of this kind from or to
// (kept in QSettings, "dialogs/KIND"), else the home folder; never the process's working
// folder, which for a launcher is wherever it was started. KIND: "config", "export",
// "trajectory".
QString dialog_folder(const QString& kind);
// The dialog's start: that folder with a suggested file name.
QString dialog_start(const QString& kind, const QString& file_name);
// Remembers the folder of a path the user chose, for the next dialog of that kind.
void remember_dialog_folder(const QString& kind, const QString& chosen_path);

}  // namespace hil::ui
