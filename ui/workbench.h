#pragma once

namespace hil::ui {

// Whether the command line asks for the window (so main() must not build a QCoreApplication
// first): no arguments, --config, --screenshot, --run-for or gui-bench.
bool is_workbench_command(int argc, char** argv);

// The GUI entry points; creates the QApplication itself.
//   hilbench [--config CONFIG.json]                 the window (Table 6 case without --config)
//   hilbench --screenshot FILE.png [--config CONFIG.json] [--run-for SECONDS]
//   hilbench gui-bench [--seconds N] [--config CONFIG.json]
// Returns the process exit status (0 ok, 1 failure, 2 bad input).
int run_workbench(int argc, char** argv);

}  // namespace hil::ui
