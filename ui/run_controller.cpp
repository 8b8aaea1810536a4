#include "ui/run_controller.h"

#include <exception>

namespace hil::ui {

RunController::RunController(QObject* parent) : QObject(parent) {
    timer_.setTimerType(Qt::PreciseTimer);
    timer_.setInterval(1000 / kDefaultTickHz);
    connect(&timer_, &QTimer::timeout, this, &RunController::on_tick);
    batch_.reserve(RunSession::kLiveRingCapacity);
}

RunController::~RunController() { session_.reset(); }

QString RunController::csv_path() const {
    return session_ ? QString::fromStdString(session_->csv_path()) : QString();
}

const app::RunSummary* RunController::summary() const {
    return session_ && session_->finished() ? &session_->summary() : nullptr;
}

bool RunController::start(const RunConfig& config, RunMode mode, QString* error) {
    if (active()) {
        *error = "a run is already going: stop it first";
        return false;
    }
    if (!dir_.isValid()) {
        *error = "no temporary folder for the run's CSV: " + dir_.errorString();
        return false;
    }
    session_.reset();
    checker_ = rt::SequenceChecker{};
    metrics_ = std::make_unique<MetricsAccumulator>(config.control_period_s, config.t_ss_s);
    last_time_s_ = 0.0;
    samples_seen_ = 0;
    ticks_ = 0;
    try {
        session_ =
            std::make_unique<RunSession>(config, mode, dir_.filePath("run.csv").toStdString());
    } catch (const std::exception& failure) {
        *error = QString::fromUtf8(failure.what());
        session_.reset();
        set_state(State::Idle);
        return false;
    }
    timer_.start();
    set_state(State::Running);
    return true;
}

void RunController::pause() {
    if (state_ != State::Running) return;
    session_->pause();
    set_state(State::Paused);
}

void RunController::resume() {
    if (state_ != State::Paused) return;
    session_->resume();
    set_state(State::Running);
}

void RunController::stop() {
    if (!active()) return;
    session_->request_stop();
    end_run();  // waits at most a period, drains what is left, says how it ended
}

void RunController::reset() {
    timer_.stop();
    session_.reset();  // stops and joins a run still going
    metrics_.reset();
    checker_ = rt::SequenceChecker{};
    last_time_s_ = 0.0;
    samples_seen_ = 0;
    set_state(State::Idle);
    emit run_reset();
}

bool RunController::post(const LiveSettings& settings) {
    if (!active()) return false;
    session_->post(settings);
    return true;
}

void RunController::drain() {
    batch_.clear();
    session_->drain([this](const Sample& sample) {
        batch_.push_back(sample);
        checker_.feed(sample);
        metrics_->add(sample);
        last_time_s_ = sample.t_s;
    });
    samples_seen_ += batch_.size();
}

void RunController::on_tick() {
    if (!active()) {
        timer_.stop();
        return;
    }
    ++ticks_;
    if (session_->ended()) {
        end_run();
        return;
    }
    drain();
    emit samples_arrived(batch_);
}

void RunController::end_run() {
    timer_.stop();
    const app::RunSummary& summary = session_->finish();  // joined: every sample is in the ring
    drain();
    emit samples_arrived(batch_);
    checker_.finish(session_->engine().live_ring()->produced());
    set_state(State::Ended);
    emit run_ended(summary);
}

void RunController::set_state(State state) {
    if (state == state_) return;
    state_ = state;
    emit state_changed(state);
}

}  // namespace hil::ui
