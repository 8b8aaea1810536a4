#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "app/run_config.h"
#include "core/metrics.h"
#include "core/step_response.h"
#include "daq/comedi_io.h"
#include "json_fields.h"
#include "rig_summary.h"
#include "rt_worker/run_engine.h"

namespace hil::app {

class CsvWriter;

// Failed: the run could not start or go on for a reason outside the physics (no thread could
// be created, ...); the message says which. SafetyStop: the safety monitor's `stop` ended
// the run (status safety_stop, exit 4).
enum class RunOutcome {
    Completed,
    NonFinite,
    CsvFailed,
    Interrupted,
    Failed,
    SafetyStop,
    DaqFailed,
    PlantFailed
};
// The summary's status: ok, non_finite, csv_failed, interrupted, failed, safety_stop, daq_failed,
// plant_failed.
const char* status_name(RunOutcome outcome);

// How a run went: built once by summarize_run (for --batch and the window alike) and written
// by summary_fields. To report something new: a member here, filled in summarize_run (or by
// the caller that knows it), and one line in summary_fields.
struct RunSummary {
    RunOutcome outcome = RunOutcome::Completed;
    std::string message;  // why the run stopped early, if it did
    // The "status" word instead of the outcome's (the split HIL nodes' watchdog_tripped,
    // peer_lost).
    const char* status = nullptr;
    rt::EngineResult engine;
    RigParts rig_parts = RigParts::all;  // a split HIL node: its half of the rig's fields
    bool paced = false;
    bool csv = false;            // a CSV was asked for
    std::uint64_t csv_rows = 0;  // complete rows that reached the file
    double sim_time_s = 0.0;
    double realtime_factor = 0.0;  // simulated seconds per wall-clock second
    // A step or square reference's step response (app/step_response_summary.h), from every recorded
    // sample; reported as "step_metrics".
    std::optional<StepResponse> step;
    // An adaptive controller's estimates (app/adaptation_summary.h), reported as "adaptation".
    std::optional<std::string> adaptation;
    // A run on a Comedi board: which board, its wires' counters, the insnlists' cost.
    std::optional<daq::ComediReport> comedi;
    const RunMetrics& metrics() const { return engine.metrics; }
};

// The summary of an ended engine run: its outcome and message (a failure names the state; a
// stop says `stopped_message`), the rates, and the CSV's fate: `csv` (null when nothing was
// recorded) is closed here: csv_rows are the rows on disk, csv_continuous is false when rows
// were lost (ring or disk), and a CSV failure wins over an interruption or a non-finite state
// (status csv_failed, the message keeps both).
RunSummary summarize_run(const RunConfig& config, bool paced, rt::EngineResult engine,
                         CsvWriter* csv, std::string_view stopped_message);

// The CSV part of summarize_run, for callers that build the rest themselves (the plant node).
void settle_csv(RunSummary& summary, CsvWriter& csv);

// The simulated time and realtime factor from the engine's periods and wall time.
void set_rates(const RunConfig& config, RunSummary& summary);

// The summary's fields in --batch's order; the split HIL nodes add theirs after these.
JsonFields summary_fields(const RunConfig& config, const RunSummary& summary);

// The summary as one line of JSON (timing statistics added when paced).
std::string summary_json(const RunConfig& config, const RunSummary& summary);

}  // namespace hil::app
