#pragma once

#include <QDateTime>
#include <QList>
#include <QObject>
#include <QString>
#include <optional>

#include "app/batch_run.h"
#include "app/run_config.h"

namespace hil::ui {

// One run the window keeps: where its CSV is, what it ran and how it went. A CSV opened from disk
// (for an overlay) is a record too, without a summary, and its file is never deleted.
struct RunRecord {
    QString csv_path;
    QString label;  // "Run 3 · 14:02:11 · backstepping"
    QDateTime started;
    std::optional<RunConfig> config;
    std::optional<app::RunSummary> summary;
    // A CSV from disk (no summary): its error figures computed from its rows.
    std::optional<RunMetrics> disk_metrics;
    bool exported = false;
    bool from_disk = false;
};

// The last N runs (N = capacity, default 5, remembered in QSettings "runs/keep"), oldest first.
// Making room deletes the oldest run's recording; the window asks first when that run was never
// exported (would_drop() tells which one). CSVs opened from disk do not count against N.
class RunHistory : public QObject {
    Q_OBJECT
  public:
    static constexpr int kDefaultCapacity = 5;
    static constexpr int kMaxCapacity = 100;

    explicit RunHistory(QObject* parent = nullptr);

    int capacity() const { return capacity_; }
    void set_capacity(int runs);  // 1..kMaxCapacity; call make_room() after, if it shrank
    const QList<RunRecord>& runs() const { return runs_; }
    int size() const { return static_cast<int>(runs_.size()); }
    int recorded() const;  // runs of the window (not opened from disk)

    // The index of the run that `extra` more runs would drop, if that run was not exported; -1.
    int would_drop(int extra = 1) const;
    // Drops the oldest recorded runs until `extra` more fit; deletes their files.
    void make_room(int extra = 1);
    void add(const RunRecord& record);
    void remove(int index);  // deletes the file of a recorded run
    void mark_exported(const QString& csv_path);
    void rename(int index, const QString& label);
    int index_of(const QString& csv_path) const;

  signals:
    void changed();

  private:
    QList<RunRecord> runs_;
    int capacity_ = kDefaultCapacity;
};

}  // namespace hil::ui
