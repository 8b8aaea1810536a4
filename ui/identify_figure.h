#pragma once

#include <QString>

namespace hil::app {
struct IdentifyOutcome;
}

namespace hil::ui {

// `hilbench identify ...`: on an offscreen QApplication when --plot asks for the figure,
// otherwise on a QCoreApplication; the exit status of app::identify_command.
int identify_command(int argc, char** argv);

// The fit's figure, one row per fitted channel: measured and multiple-shooting simulated
// against time, the residual (samples at a sensor's rail left out, as the fit leaves them),
// and the residual's histogram in units of the channel's σ beside N(0, 1). PNG or PDF by the
// suffix; the exit status.
int draw_identify_figure(const app::IdentifyOutcome& outcome, const QString& path);

}  // namespace hil::ui
