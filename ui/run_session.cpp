#include "ui/run_session.h"

#include <cstdio>
#include <stdexcept>

#include "app/daq_setup.h"
#include "app/step_response_summary.h"

namespace hil::ui {

RunSession::RunSession(const RunConfig& config, RunMode mode, const std::string& csv_path)
    : config_(config), mode_(mode), csv_path_(csv_path), fault_count_(config.faults.count) {
    if (config.daq.backend == daq::Backend::Udp) {
        throw std::invalid_argument(
            "the udp DAQ backend is the split HIL: it runs as two processes (hilbench plant-node "
            "and controller-node), not in the window; choose ideal or sim here");
    }
    rt::EngineOptions options = app::engine_options(config, mode.paced);
    if (mode.continuous) options.periods = 0;
    options.record = true;
    options.live_ring_capacity = kLiveRingCapacity;
    options.record_ring_capacity = kRecordRingCapacity;
    engine_ = std::make_unique<rt::RunEngine>(app::make_wired_setup(config), options);
    csv_.add_columns_for(config);
    std::string error;
    if (!csv_.open(csv_path, &error)) throw std::runtime_error("the run's CSV: " + error);
    engine_->start();
    // As run_batch: the status line says whether a paced run was real-time.
    if (mode.paced) csv_.comment("# " + engine_->rt_status().text());
    csv_.write_header(&controller_info(config.controller));
    engine_->attach_recorder([this](const Sample& sample) { record(sample); });
}

void RunSession::post(LiveSettings settings, const std::vector<std::string>& description) {
    settings.generation = ++posted_;
    {
        const std::lock_guard<std::mutex> lock(changes_mutex_);
        for (const std::string& line : description) changes_.emplace_back(posted_, line);
    }
    engine_->post(settings);
}

bool RunSession::inject(const FaultSpec& fault, const std::string& description) {
    if (fault_count_ >= kMaxFaults) return false;
    {
        const std::lock_guard<std::mutex> lock(changes_mutex_);
        injections_.emplace_back(fault_count_, description);
    }
    if (!engine_->inject(fault)) {
        const std::lock_guard<std::mutex> lock(changes_mutex_);
        injections_.pop_back();
        return false;
    }
    ++fault_count_;
    return true;
}

void RunSession::record(const Sample& sample) {
    if (const std::uint32_t began = sample.faults_active & ~written_faults_; began) {
        // An injected fault's first row: its bit comes on (a scheduled one's is no change).
        char time[48];
        std::snprintf(time, sizeof time, "# change: t=%.6g s: ", sample.t_s);
        const std::lock_guard<std::mutex> lock(changes_mutex_);
        while (!injections_.empty() && ((began >> injections_.front().first) & 1u)) {
            csv_.comment(time + injections_.front().second);
            injections_.pop_front();
        }
    }
    written_faults_ = sample.faults_active;
    if (sample.settings_generation != written_gen_) {
        written_gen_ = sample.settings_generation;
        char time[48];
        std::snprintf(time, sizeof time, "# change: t=%.6g s: ", sample.t_s);
        const std::lock_guard<std::mutex> lock(changes_mutex_);
        // Posts the mailbox overwrote before the loop saw them are listed with the one it took.
        while (!changes_.empty() && changes_.front().first <= written_gen_) {
            csv_.comment(time + changes_.front().second);
            changes_.pop_front();
        }
    }
    csv_.write(sample);
    step_.add(sample);
}

RunSession::~RunSession() {
    if (!finished_ && engine_) {
        engine_->request_stop();
        finish();
    }
}

const app::RunSummary& RunSession::finish() {
    if (finished_) return summary_;
    finished_ = true;
    summary_ = app::summarize_run(
        config_, mode_.paced, engine_->wait(), &csv_,
        mode_.continuous ? "stopped (continuous run)" : "stopped before the end of the run");
    if (app::reports_step_metrics(config_)) summary_.step = step_.result();  // as run_batch
    app::settle_board(summary_, *engine_);
    return summary_;
}

}  // namespace hil::ui
