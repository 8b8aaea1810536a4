#pragma once
// The plots' series colours, defined once. θ's blue is also the colour the XY plot, the latency
// chart and an overlay's legend swatch name the current run's θ by.
#include <QColor>

namespace hil::ui::plot_colors {

inline const QColor kBlue(31, 102, 196), kRed(200, 40, 40), kBlack(30, 30, 30), kGreen(30, 140, 70),
    kPurple(130, 60, 170), kOrange(225, 120, 20);

}  // namespace hil::ui::plot_colors
