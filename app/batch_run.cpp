#include "batch_run.h"

#include <chrono>

#include "core/format.h"
#include "core/simulation.h"
#include "csv_writer.h"
#include "daq_setup.h"

namespace hil::app {

const char* controller_name(ControllerKind kind) {
    switch (kind) {
        case ControllerKind::Pid: return "pid";
        case ControllerKind::OpenLoop: return "open_loop";
        case ControllerKind::Backstepping: break;
    }
    return "backstepping";
}

const char* plant_model_name(PlantKind kind) {
    return kind == PlantKind::Reduced ? "reduced" : "two_chamber";
}

RunSummary run_batch(const RunConfig& config, const std::string& csv_path) {
    RunSummary summary;
    CsvWriter csv;
    if (!csv_path.empty() && !csv.open(csv_path, {}, &summary.message)) {
        summary.outcome = RunOutcome::CsvFailed;
        return summary;
    }
    Simulation simulation(make_wired_setup(config));
    MetricsAccumulator metrics(config.control_period_s, config.t_ss_s);
    const std::uint64_t periods = period_count(config);
    const auto start = std::chrono::steady_clock::now();
    Sample sample;
    for (std::uint64_t k = 0; k < periods; ++k) {
        const StepStatus status = simulation.step(sample);
        if (status != StepStatus::NonFiniteCommand) {
            metrics.add(sample);
            if (csv.is_open()) csv.write(sample);
        }
        if (status != StepStatus::Ok) {
            summary.outcome = RunOutcome::NonFinite;
            summary.message = simulation.failure_message();
            break;
        }
    }
    summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    summary.metrics = metrics.result();
    summary.periods = summary.metrics.samples;
    summary.sim_time_s = static_cast<double>(summary.periods) * config.control_period_s;
    summary.realtime_factor = summary.wall_time_s > 0 ? summary.sim_time_s / summary.wall_time_s : 0.0;
    summary.csv_rows = csv.rows();
    std::string csv_error;
    if (!csv.close(&csv_error) && summary.outcome == RunOutcome::Completed) {
        summary.outcome = RunOutcome::CsvFailed;
        summary.message = csv_error;
    }
    return summary;
}

std::string summary_json(const RunConfig& config, const RunSummary& s) {
    const char* status = s.outcome == RunOutcome::Completed  ? "ok"
                         : s.outcome == RunOutcome::NonFinite ? "non_finite"
                                                              : "csv_failed";
    std::string message;
    for (char c : s.message) {
        if (c == '"' || c == '\\') message += '\\';
        message += c;
    }
    const RunMetrics& m = s.metrics;
    return format(
        "{\"status\":\"%s\",\"message\":\"%s\",\"controller\":\"%s\",\"plant_model\":\"%s\","
        "\"rms_error_deg\":%s,\"max_error_deg\":%s,\"ss_max_error_deg\":%s,\"endstop_hits\":%llu,"
        "\"clipped_time_s\":%s,\"periods\":%llu,\"sim_time_s\":%s,\"wall_time_s\":%s,"
        "\"realtime_factor\":%s,\"realtime\":false}",
        status, message.c_str(), controller_name(config.controller),
        plant_model_name(config.plant_model), shortest(m.rms_error_deg).c_str(),
        shortest(m.max_error_deg).c_str(), shortest(m.ss_max_error_deg).c_str(),
        static_cast<unsigned long long>(m.endstop_hits), shortest(m.clipped_time_s).c_str(),
        static_cast<unsigned long long>(s.periods), shortest(s.sim_time_s).c_str(),
        shortest(s.wall_time_s).c_str(), shortest(s.realtime_factor).c_str());
}

}  // namespace hil::app
