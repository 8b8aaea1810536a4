#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "app/run_config.h"
#include "core/metrics.h"
#include "rt_worker/run_engine.h"
#include "run_summary.h"

namespace hil::app {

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

// A run on a board (daq.backend "comedi"), once the engine has ended: the board's report into
// the summary, its outputs written safe once more (outputs_safe says whether they all took).
// Nothing for another backend. --batch and the window both call it.
void settle_board(RunSummary& summary, rt::RunEngine& engine);

}  // namespace hil::app
