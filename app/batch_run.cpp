#include "batch_run.h"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <system_error>
#include <thread>

#include "adaptation_summary.h"
#include "comedi_report.h"
#include "csv_writer.h"
#include "daq/comedi_signal_path.h"
#include "daq_setup.h"
#include "step_response_summary.h"

namespace hil::app {

namespace {

// A thread that could not be created, in words (EAGAIN is the usual one: RLIMIT_NPROC).
std::string thread_failure(const std::system_error& error, const char* which) {
    std::string text = std::string("cannot start the ") + which + " thread: " + error.what();
    if (error.code().value() == EAGAIN) {
        text +=
            " (the limit on processes and threads of this user, RLIMIT_NPROC / ulimit -u, "
            "is reached, or memory is short)";
    }
    return text;
}

}  // namespace

rt::EngineOptions engine_options(const RunConfig& config, bool paced) {
    rt::EngineOptions options;
    options.rt.period_ns = std::llround(config.control_period_s * 1e9);
    options.rt.paced = paced;
    options.rt.priority = config.realtime.priority;
    options.rt.cpu = config.realtime.cpu;
    options.periods = period_count(config);
    options.t_ss_s = config.t_ss_s;
    return options;
}

void settle_board(RunSummary& s, rt::RunEngine& engine) {
    auto* board = dynamic_cast<daq::ComediSignalPath*>(&engine.signal_path());
    if (!board) return;
    s.comedi = board->io().report();
    s.comedi->outputs_safe = board->io().write_safe();  // (again at its destruction)
}

RunSummary run_batch(const RunConfig& config, const std::string& csv_path, bool paced,
                     const std::atomic<bool>* interrupt, const Progress& progress) {
    rt::EngineOptions options = engine_options(config, paced);
    const bool want_csv = !csv_path.empty();
    // A step reference's response is measured off the RT thread, from the recorder's samples.
    const bool want_step = reports_step_metrics(config);
    AdaptationAccumulator adaptation(config);
    options.record = want_csv || want_step || adaptation.active();
    options.external_stop = interrupt;
    rt::RunEngine engine(make_wired_setup(config), options);
    CsvWriter csv;
    StepResponseAccumulator step;
    csv.add_columns_for(config);
    if (want_csv) {
        // Created before the run, so a bad path fails before any work; the status line says
        // whether the run was real-time (known once the RT thread exists).
        RunSummary failed;
        failed.paced = paced;
        if (!csv.open(csv_path, &failed.message)) {
            failed.outcome = RunOutcome::CsvFailed;
            return failed;
        }
        if (auto* board = dynamic_cast<daq::ComediSignalPath*>(&engine.signal_path()))
            csv.comment("# " + comedi_csv_comment(board->io().board().info()));
    }
    try {
        engine.start();
    } catch (const std::system_error& error) {
        RunSummary failed;
        failed.paced = paced;
        failed.outcome = RunOutcome::Failed;
        failed.message = thread_failure(error, "control loop's");
        if (want_csv) {
            failed.engine.recorder.continuous = true;               // no row was made, none lost
            csv.write_header(&controller_info(config.controller));  // the CSV stays, with no rows
            settle_csv(failed, csv);
        }
        return failed;
    }
    auto summarize = [&](rt::EngineResult result, std::string_view stopped) {
        RunSummary s =
            summarize_run(config, paced, std::move(result), want_csv ? &csv : nullptr, stopped);
        if (want_step) s.step = step.result();
        if (adaptation.active()) s.adaptation = adaptation.json();
        settle_board(s, engine);
        return s;
    };
    if (options.record) {
        if (want_csv && paced) csv.comment("# " + engine.rt_status().text());
        if (want_csv) csv.write_header(&controller_info(config.controller));
        try {
            engine.attach_recorder([&](const Sample& sample) {
                if (want_step) step.add(sample);
                if (adaptation.active()) adaptation.add(sample);
                if (want_csv) csv.write(sample);
            });
        } catch (const std::system_error& error) {
            engine.request_stop();
            RunSummary failed = summarize(engine.wait(), "");
            failed.outcome = RunOutcome::Failed;
            failed.message = thread_failure(error, "CSV recorder");
            return failed;
        }
    }
    while (progress && engine.running()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(250));
        progress(engine.periods_done(), options.periods);
    }
    return summarize(engine.wait(), "stopped before the end of the run");
}

}  // namespace hil::app
