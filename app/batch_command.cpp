#include <unistd.h>

#include <QFileInfo>
#include <cstdio>
#include <optional>

#include "batch_run.h"
#include "cli_args.h"
#include "commands.h"
#include "config_json.h"
#include "daq/comedi_board.h"
#include "stop_signals.h"

namespace hil::app {

namespace {

struct BatchArgs {
    QString config_path;  // empty: the paper_backstepping_2 preset
    QString csv_path;
    bool paced = false;  // --realtime
    QStringList sets;
};

// --batch's arguments in order, or nullopt after saying what is wrong with them.
std::optional<BatchArgs> parse_batch_args(const QStringList& args) {
    BatchArgs a;
    const CliArgs parsed = parse_cli(args, {{"--realtime"}, {"--csv", "--set"}, true});
    for (const CliItem& item : parsed.items) {
        if (item.name == "--realtime") {
            a.paced = true;
        } else if (item.name == "--csv") {
            if (item.value.isEmpty()) {
                error_line("--csv \"\": expected a file name for the CSV");
                return std::nullopt;
            }
            a.csv_path = item.value;
        } else if (item.name == "--set") {
            a.sets.append(item.value);  // an empty one is refused with the config, naming it
        } else if (a.config_path.isEmpty()) {
            a.config_path = config_argument(item.value);
        } else {
            error_line("only one CONFIG file may be given; got " + a.config_path + " and " +
                       item.value);
            return std::nullopt;
        }
    }
    if (parsed.error) {
        if (parsed.error->kind == CliError::MissingValue)
            error_line(parsed.error->arg + " needs a value");
        else
            error_line("unknown option " + parsed.error->arg +
                       " for --batch (allowed: --csv FILE, --set key=value, --realtime)");
        return std::nullopt;
    }
    return a;
}

// Runs the config to its end or a signal, writing csv_path where given. Progress on a terminal
// only, on stderr, so scripts reading stdout see one JSON line.
RunSummary run_with_progress(const RunConfig& config, const BatchArgs& a) {
    bool shown = false;
    const auto progress = [&shown](std::uint64_t done, std::uint64_t total) {
        std::fprintf(stderr, "\r  %5.1f%%  %llu of %llu periods",
                     100.0 * double(done) / double(total ? total : 1),
                     static_cast<unsigned long long>(done), static_cast<unsigned long long>(total));
        shown = true;
    };
    const RunSummary summary =
        run_batch(config, a.csv_path.toStdString(), a.paced, &stop_signal_received(),
                  isatty(STDERR_FILENO) ? Progress(progress) : Progress());
    if (shown) std::fprintf(stderr, "\n");
    return summary;
}

// The exit status of the run's outcome, and the line saying why where it did not complete
// (and what the CSV at csv_path keeps).
// A run the rig ended (the safety monitor, a board, an FMU plant): why, and the rows kept.
QString ended_keeping_rows(const RunSummary& summary, const QString& csv_path) {
    return QString::fromStdString(summary.message) +
           (csv_path.isEmpty()
                ? QString()
                : QString("; %1 keeps its %2 rows").arg(csv_path).arg(summary.csv_rows));
}

int outcome_status(const RunSummary& summary, const QString& csv_path) {
    switch (summary.outcome) {
        case RunOutcome::Completed:
            return kExitOk;
        case RunOutcome::NonFinite:
            error_line(QString::fromStdString(summary.message) +
                       (csv_path.isEmpty() ? QString()
                                           : QString("; %1 keeps the %2 rows before it")
                                                 .arg(csv_path)
                                                 .arg(summary.csv_rows)));
            return kExitNonFinite;
        case RunOutcome::Interrupted:
            error_line("interrupted by a signal after " + QString::number(summary.engine.periods) +
                       " periods");
            return kExitOk;
        case RunOutcome::CsvFailed:
        case RunOutcome::Failed:
            error_line(QString::fromStdString(summary.message));
            return kExitFailure;
        case RunOutcome::SafetyStop:
            error_line(ended_keeping_rows(summary, csv_path));
            return kExitSafetyStop;
        case RunOutcome::DaqFailed:
            error_line(ended_keeping_rows(summary, csv_path));
            return kExitDaqFailed;
        case RunOutcome::PlantFailed:
            error_line(ended_keeping_rows(summary, csv_path));
            return kExitPlantFailed;
    }
    return kExitFailure;
}

}  // namespace

int batch_command(const QStringList& args) {
    auto a = parse_batch_args(args);
    if (!a) return kExitBadInput;
    if (a->config_path.isEmpty()) a->config_path = preset_path("paper_backstepping_2");
    QStringList errors;
    const auto config = load_config(a->config_path, a->sets, &errors);
    if (!config) {
        for (const QString& line : errors) error_line(line);
        return kExitBadInput;
    }
    if (!a->csv_path.isEmpty() && QFileInfo(a->csv_path).isDir()) {
        error_line("--csv " + a->csv_path + ": is a directory, expected a file name");
        return kExitBadInput;
    }
    RunSummary summary;
    try {
        summary = run_with_progress(*config, *a);
    } catch (const daq::ComediError& error) {  // the board: before any file is made
        error_line(QString::fromStdString(error.what()));
        return error.bad_input() ? kExitBadInput : kExitFailure;
    }
    if (summary.outcome == RunOutcome::CsvFailed && !summary.csv) {  // could not create it
        error_line("--csv " + QString::fromStdString(summary.message));
        return kExitBadInput;
    }
    std::printf("%s\n", summary_json(*config, summary).c_str());
    std::fflush(stdout);
    return outcome_status(summary, a->csv_path);
}

}  // namespace hil::app
