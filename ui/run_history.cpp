#include "ui/run_history.h"

#include <QFile>
#include <QSettings>
#include <algorithm>

namespace hil::ui {

RunHistory::RunHistory(QObject* parent) : QObject(parent) {
    capacity_ =
        std::clamp(QSettings().value("runs/keep", kDefaultCapacity).toInt(), 1, kMaxCapacity);
}

void RunHistory::set_capacity(int runs) {
    capacity_ = std::clamp(runs, 1, kMaxCapacity);
    QSettings().setValue("runs/keep", capacity_);
    emit changed();
}

int RunHistory::recorded() const {
    return static_cast<int>(
        std::count_if(runs_.begin(), runs_.end(), [](const RunRecord& r) { return !r.from_disk; }));
}

int RunHistory::would_drop(int extra) const {
    int over = recorded() + extra - capacity_;
    for (int i = 0; i < size() && over > 0; ++i) {
        if (runs_[i].from_disk) continue;
        if (!runs_[i].exported) return i;
        --over;
    }
    return -1;
}

void RunHistory::make_room(int extra) {
    while (recorded() + extra > capacity_) {
        const auto oldest = std::find_if(runs_.begin(), runs_.end(),
                                         [](const RunRecord& r) { return !r.from_disk; });
        if (oldest == runs_.end()) break;
        remove(static_cast<int>(oldest - runs_.begin()));
    }
}

void RunHistory::add(const RunRecord& record) {
    runs_.append(record);
    emit changed();
}

void RunHistory::remove(int index) {
    if (index < 0 || index >= size()) return;
    if (!runs_[index].from_disk) QFile::remove(runs_[index].csv_path);
    runs_.removeAt(index);
    emit changed();
}

void RunHistory::mark_exported(const QString& csv_path) {
    const int i = index_of(csv_path);
    if (i < 0) return;
    runs_[i].exported = true;
    emit changed();
}

int RunHistory::index_of(const QString& csv_path) const {
    for (int i = 0; i < size(); ++i) {
        if (runs_[i].csv_path == csv_path) return i;
    }
    return -1;
}

void RunHistory::rename(int index, const QString& label) {
    runs_[index].label = label;
    emit changed();
}

}  // namespace hil::ui
