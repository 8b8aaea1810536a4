#pragma once

namespace hil::app {

// The exit statuses of every command; `hilbench --help`, the man page and docs/cli.md list them
// from kExitStatuses below, and tst_app_commands checks that the code returns no other.
enum ExitStatus {
    kExitOk = 0,
    kExitFailure = 1,
    kExitBadInput = 2,
    kExitNonFinite = 3,
    kExitSafetyStop = 4,   // the safety monitor's `stop` ended the run; the CSV is kept
    kExitLinkLost = 5,     // split HIL: watchdog_tripped or peer_lost
    kExitDaqFailed = 6,    // a board's I/O failed mid-run (daq_failed); outputs safe, CSV kept
    kExitPlantFailed = 7,  // an FMU plant refused a step (plant_failed); CSV kept
};

struct ExitStatusInfo {
    ExitStatus code;
    const char* enumerator;  // the name the code returns it by
    const char* meaning;
};

inline constexpr ExitStatusInfo kExitStatuses[] = {
    {kExitOk, "kExitOk", "ok"},
    {kExitFailure, "kExitFailure",
     "failure: the run could not start or its CSV/result could not be written completely "
     "(said in words; what was written is kept)"},
    {kExitBadInput, "kExitBadInput",
     "bad input: a wrong command line, config, --set or file; one line per problem on stderr, "
     "nothing run, no file created"},
    {kExitNonFinite, "kExitNonFinite",
     "the run's state turned non-finite (the message names the state and the time)"},
    {kExitSafetyStop, "kExitSafetyStop", "the safety monitor's stop reaction ended the run"},
    {kExitLinkLost, "kExitLinkLost",
     "split HIL: the peer went away (peer_lost) or the watchdog tripped and stayed tripped "
     "(watchdog_tripped)"},
    {kExitDaqFailed, "kExitDaqFailed",
     "a DAQ board's I/O failed during the run (daq_failed: the errno in words); every output "
     "was set to its safe value and the CSV keeps the rows before it"},
    {kExitPlantFailed, "kExitPlantFailed",
     "an FMU plant's fmi2DoStep returned an error or discard (plant_failed: its message); the "
     "CSV keeps the rows before it"},
};

}  // namespace hil::app
