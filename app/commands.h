#pragma once

#include <QStringList>

namespace hil::app {

// Exit statuses of the command line (README "Exit status").
// kExitLinkLost: a split HIL node whose peer went away (peer_lost) or whose watchdog tripped and
// stayed tripped (watchdog_tripped).
enum ExitStatus {
    kExitOk = 0,
    kExitFailure = 1,
    kExitBadInput = 2,
    kExitNonFinite = 3,
    kExitSafetyStop = 4,  // the safety monitor's `stop` ended the run; the CSV is kept
    kExitLinkLost = 5,    // split HIL: watchdog_tripped or peer_lost
};

int batch_command(const QStringList& args);  // hilbench --batch [CONFIG] [--csv OUT] [--set k=v]...
int paper_command(const QStringList& args);  // hilbench paper
int bench_command(const QStringList& args);  // hilbench bench [--periods N]
int study_command(const QStringList& args);  // hilbench study noise [--set k=v]...
int timer_test_command(const QStringList& args);  // hilbench timer-test [--period 1ms] [--wave ...]
int plant_node_command(const QStringList& args);  // hilbench plant-node CONFIG [...]
int controller_node_command(const QStringList& args);  // hilbench controller-node CONFIG [...]
int sweep_command(const QStringList& args);            // hilbench sweep SPEC.json [--jobs N] [...]
int bench_sweep(const QStringList& args);              // hilbench bench --sweep [--runs N]
int merge_command(const QStringList& args);            // hilbench merge OUT.csv SHARD.csv...
int tune_command(const QStringList& args);             // hilbench tune CONFIG --objective ... [...]
void print_usage();

}  // namespace hil::app
