#include "dialog_folder.h"

#include <QDir>
#include <QFileInfo>
#include <QSettings>

namespace hil::ui {

namespace {

QString key(const QString& kind) { return "dialogs/" + kind; }

}  // namespace

QString dialog_folder(const QString& kind) {
    const QString last = QSettings().value(key(kind)).toString();
    if (!last.isEmpty() && QFileInfo(last).isDir()) return last;
    return QDir::homePath();
}

QString dialog_start(const QString& kind, const QString& file_name) {
    return QDir(dialog_folder(kind)).filePath(file_name);
}

void remember_dialog_folder(const QString& kind, const QString& chosen_path) {
    if (chosen_path.isEmpty()) return;
    QSettings().setValue(key(kind), QFileInfo(chosen_path).absolutePath());
}

}  // namespace hil::ui
