#pragma once

#include <QObject>
#include <QStringList>

class QMenu;

namespace hil::ui {

// The recently opened or saved configs, newest first, kept in QSettings, shown as a menu.
class RecentFiles : public QObject {
    Q_OBJECT
  public:
    static constexpr int kMaxFiles = 8;

    explicit RecentFiles(QMenu* menu, QObject* parent = nullptr);

    void add(const QString& path);
    QStringList files() const;

  signals:
    void open_requested(const QString& path);

  private:
    void rebuild();
    QMenu* menu_;
};

}  // namespace hil::ui
