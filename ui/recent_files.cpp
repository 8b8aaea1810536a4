#include "ui/recent_files.h"

#include <QFileInfo>
#include <QMenu>
#include <QSettings>

namespace hil::ui {

namespace {
const char* kKey = "recent_configs";
}

RecentFiles::RecentFiles(QMenu* menu, QObject* parent) : QObject(parent), menu_(menu) { rebuild(); }

QStringList RecentFiles::files() const { return QSettings().value(kKey).toStringList(); }

void RecentFiles::add(const QString& path) {
    if (path.startsWith(":")) return;  // built-in presets have their own menu
    const QString absolute = QFileInfo(path).absoluteFilePath();
    QStringList list = files();
    list.removeAll(absolute);
    list.prepend(absolute);
    while (list.size() > kMaxFiles) list.removeLast();
    QSettings().setValue(kKey, list);
    rebuild();
}

void RecentFiles::rebuild() {
    menu_->clear();
    const QStringList list = files();
    for (const QString& path : list) {
        QAction* action = menu_->addAction(QFileInfo(path).fileName() + "   (" +
                                           QFileInfo(path).absolutePath() + ")");
        connect(action, &QAction::triggered, this, [this, path] { emit open_requested(path); });
    }
    if (list.isEmpty()) menu_->addAction("(none yet)")->setEnabled(false);
    menu_->addSeparator();
    connect(menu_->addAction("Clear the list"), &QAction::triggered, this, [this] {
        QSettings().remove(kKey);
        rebuild();
    });
}

}  // namespace hil::ui
