#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "core/metrics.h"
#include "core/run_config.h"
#include "rt_worker/run_engine.h"

namespace hil::app {

enum class RunOutcome { Completed, NonFinite, CsvFailed, Interrupted };

struct RunSummary {
    RunOutcome outcome = RunOutcome::Completed;
    std::string message;  // why the run stopped early, if it did
    rt::EngineResult engine;
    bool paced = false;
    std::uint64_t csv_rows = 0;
    double sim_time_s = 0.0;
    double realtime_factor = 0.0;  // simulated seconds per wall-clock second
    const RunMetrics& metrics() const { return engine.metrics; }
};

// Runs a validated config through the RT worker's loop (rt::RunEngine) to its duration:
// free-running by default, paced on the SCHED_FIFO thread when `paced`. The CSV, if a path is
// given, is written by the recorder thread from the sample ring. A state that turns
// non-finite stops the run at once; the rows before it stay in the CSV.
// `progress(done, total)` is called about four times a second while the run goes on.
using Progress = std::function<void(std::uint64_t periods_done, std::uint64_t periods_total)>;
RunSummary run_batch(const RunConfig& config, const std::string& csv_path, bool paced = false,
                     const std::atomic<bool>* interrupt = nullptr, const Progress& progress = {});

// The engine options a config asks for (period, priority, CPU, pacing).
rt::EngineOptions engine_options(const RunConfig& config, bool paced);

// The summary as one line of JSON (timing statistics added when paced).
std::string summary_json(const RunConfig& config, const RunSummary& summary);

const char* controller_name(ControllerKind kind);
const char* plant_model_name(PlantKind kind);

}  // namespace hil::app
