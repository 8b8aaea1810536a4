#pragma once

#include <cstdint>
#include <string>

#include "core/metrics.h"
#include "core/run_config.h"

namespace hil::app {

enum class RunOutcome { Completed, NonFinite, CsvFailed };

struct RunSummary {
    RunOutcome outcome = RunOutcome::Completed;
    std::string message;  // why the run stopped early, if it did
    RunMetrics metrics;
    std::uint64_t periods = 0;
    double sim_time_s = 0.0;
    double wall_time_s = 0.0;
    double realtime_factor = 0.0;  // simulated seconds per wall-clock second
    std::uint64_t csv_rows = 0;
};

// Runs a validated config free-running to its duration, writing the CSV if a path is given.
// A state that turns non-finite stops the run at once; the rows before it stay in the CSV.
RunSummary run_batch(const RunConfig& config, const std::string& csv_path);

// The summary as one line of JSON.
std::string summary_json(const RunConfig& config, const RunSummary& summary);

const char* controller_name(ControllerKind kind);
const char* plant_model_name(PlantKind kind);

}  // namespace hil::app
