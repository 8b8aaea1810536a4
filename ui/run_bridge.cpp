#include "ui/run_bridge.h"

#include <sys/statvfs.h>

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>
#include <exception>

namespace hil::ui {

RunBridge::RunBridge(QObject* parent) : QObject(parent) {
    timer_.setTimerType(Qt::PreciseTimer);
    timer_.setInterval(1000 / rate_.hz());
    connect(&timer_, &QTimer::timeout, this, &RunBridge::on_tick);
}

RunBridge::~RunBridge() { session_.reset(); }

void RunBridge::set_tick_hz(int hz) {
    rate_.hold(hz);
    timer_.setInterval(1000 / rate_.hz());
}

void RunBridge::set_display_hz(int hz) {
    rate_ = FrameRate(hz);
    timer_.setInterval(1000 / rate_.hz());
}

QString RunBridge::csv_path() const {
    return session_ ? QString::fromStdString(session_->csv_path()) : QString();
}

const app::RunSummary* RunBridge::summary() const {
    return session_ && session_->finished() ? &session_->summary() : nullptr;
}

QString RunBridge::default_folder() {
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).filePath("runs");
}

qint64 RunBridge::free_bytes() const {
    // statvfs(3), not QStorageInfo: that looks the folder up in /proc/mounts, which in a chroot
    // or a container lists the host's paths; it then says "invalid" and the disk would never be
    // checked.
    struct statvfs fs {};
    if (::statvfs(QFile::encodeName(folder_).constData(), &fs) != 0) return -1;
    return static_cast<qint64>(fs.f_bavail) * static_cast<qint64>(fs.f_frsize);
}

qint64 RunBridge::csv_bytes() const { return session_ ? QFileInfo(csv_path()).size() : 0; }

std::uint64_t RunBridge::csv_rows_so_far() const {
    if (!session_) return 0;
    return session_->finished() ? session_->summary().csv_rows : session_->engine().recorded_rows();
}

bool RunBridge::start(const RunConfig& config, RunMode mode, QString* error) {
    if (active()) {
        *error = "a run is already going: stop it first";
        return false;
    }
    const QDir dir(folder_);
    if (!dir.mkpath(".")) {
        *error = "cannot create the recordings folder " + folder_;
        return false;
    }
    const qint64 free = free_bytes();
    if (free >= 0 && free < min_free_bytes_) {
        *error = QString(
                     "only %1 MB free on the disk of the recordings folder %2 (at least %3 MB "
                     "needed): free some space or choose another folder")
                     .arg(free / (1024 * 1024))
                     .arg(folder_)
                     .arg(min_free_bytes_ / (1024 * 1024));
        return false;
    }
    const QString stamp = QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss-zzz");
    QString path = dir.filePath("run-" + stamp + ".csv");
    for (int n = 2; QFile::exists(path); ++n)
        path = dir.filePath(QString("run-%1-%2.csv").arg(stamp).arg(n));
    // The new session first: only once it runs is the previous one let go.
    std::unique_ptr<RunSession> fresh;
    try {
        fresh = std::make_unique<RunSession>(config, mode, path.toStdString());
    } catch (const std::exception& failure) {
        *error = QString::fromUtf8(failure.what());
        QFile::remove(path);
        return false;
    }
    session_ = std::move(fresh);
    checker_ = rt::SequenceChecker{};
    metrics_ = std::make_unique<MetricsAccumulator>(config.control_period_s, config.t_ss_s);
    step_ = StepResponseAccumulator{};
    last_time_s_ = 0.0;
    samples_seen_ = 0;
    ticks_ = 0;
    warned_disk_ = false;
    rate_.restart();
    timer_.setInterval(1000 / rate_.hz());
    timer_.start();
    since_tick_.start();
    set_state(State::Running);
    return true;
}

void RunBridge::pause() {
    if (state_ != State::Running) return;
    session_->pause();
    set_state(State::Paused);
}

void RunBridge::resume() {
    if (state_ != State::Paused) return;
    session_->resume();
    set_state(State::Running);
}

void RunBridge::stop() {
    if (!active()) return;
    session_->request_stop();
    end_run();  // waits at most a period, drains what is left, says how it ended
}

void RunBridge::reset() {
    timer_.stop();
    session_.reset();  // stops and joins a run still going
    metrics_.reset();
    step_ = StepResponseAccumulator{};
    checker_ = rt::SequenceChecker{};
    last_time_s_ = 0.0;
    samples_seen_ = 0;
    set_state(State::Idle);
    emit run_reset();
}

bool RunBridge::post(const LiveSettings& settings, const std::vector<std::string>& description) {
    if (!active()) return false;
    session_->post(settings, description);
    return true;
}

void RunBridge::check_disk() {
    const qint64 free = free_bytes();
    if (free < 0) return;
    const auto mb = [](qint64 bytes) { return QString::number(bytes / (1024 * 1024)); };
    if (free < min_free_bytes_) {
        stop();  // the recorder drains and closes the CSV: every row so far is in it
        emit disk_low(QString("The recording was stopped: only %1 MB were free on the disk of %2 "
                              "(the limit is %3 MB). The run's CSV is complete up to the stop (%4 "
                              "rows).")
                          .arg(mb(free), folder_, mb(min_free_bytes_))
                          .arg(csv_rows_so_far()),
                      true);
    } else if (free < 2 * min_free_bytes_ && !warned_disk_) {
        warned_disk_ = true;
        emit disk_low(QString("The disk of %1 is filling: %2 MB free; the recording stops at %3 "
                              "MB. Stop the run, free space, or use a bounded recording.")
                          .arg(folder_, mb(free), mb(min_free_bytes_)),
                      false);
    }
}

void RunBridge::drain() {
    batch_.clear();
    session_->drain([this](const Sample& sample) {
        batch_.push_back(sample);
        checker_.feed(sample);
        metrics_->add(sample);
        step_.add(sample);
        last_time_s_ = sample.t_s;
    });
    samples_seen_ += batch_.size();
}

void RunBridge::on_tick() {
    if (!active()) {
        timer_.stop();
        return;
    }
    ++ticks_;
    if (rate_.tick(static_cast<double>(since_tick_.restart())))
        timer_.setInterval(1000 / rate_.hz());
    if (session_->ended()) {
        end_run();
        return;
    }
    drain();
    emit samples_arrived(batch_);
    if (ticks_ % 20 == 0) check_disk();  // two or three times a second
}

void RunBridge::end_run() {
    timer_.stop();
    const app::RunSummary& summary = session_->finish();  // joined: every sample is in the ring
    drain();
    emit samples_arrived(batch_);
    checker_.finish(session_->engine().live_ring()->produced());
    set_state(State::Ended);
    emit run_ended(summary);
}

void RunBridge::set_state(State state) {
    if (state == state_) return;
    state_ = state;
    emit state_changed(state);
}

}  // namespace hil::ui
