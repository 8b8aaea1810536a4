#pragma once

#include <QStringList>
#include <functional>

#include "exit_status.h"

namespace hil::app {

// The handlers of the commands that run without a window, on a QCoreApplication; each returns
// its ExitStatus. Their usage and summary are rows of the command table (command_table.h).
int batch_command(const QStringList& args);
int paper_command(const QStringList& args);
int bench_command(const QStringList& args);  // bench --sweep goes on to bench_sweep
int bench_sweep(const QStringList& args);
int study_command(const QStringList& args);
// `study adaptation` (study_adaptation.cpp), with the --set lines for every run.
int study_adaptation(const QStringList& extra);
int timer_test_command(const QStringList& args);
int presets_command(const QStringList& args);
int plant_node_command(const QStringList& args);
int controller_node_command(const QStringList& args);
int sweep_command(const QStringList& args);
int merge_command(const QStringList& args);
int tune_command(const QStringList& args);
struct IdentifyOutcome;
// Draws the fit's figure to a PNG or PDF (by the suffix); the exit status. The GUI build's
// `hilbench identify` passes one (ui/identify_figure.h); without it --plot is refused.
using IdentifyFigure = std::function<int(const IdentifyOutcome&, const QString& path)>;
int identify_command(const QStringList& args, const IdentifyFigure& figure = {});
int export_fmu_command(const QStringList& args);
// bench's lines for the FMU plant: native against the exported FMU imported back.
void bench_fmu_plant(long periods, int repeats);
int daq_command(const QStringList& args);  // daq probe, daq check

}  // namespace hil::app
