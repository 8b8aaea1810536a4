#pragma once

#include <QByteArray>
#include <QString>

class QCustomPlot;

namespace hil::ui {

// The plot as a PDF or a PNG (by out's suffix) at width × height, in memory; empty if it could
// not be drawn.
QByteArray figure_bytes(QCustomPlot& plot, const QString& out, int width, int height);

// Writes the figure to `out` through the checked writer, a failure said in a line naming
// `option`; the exit status (0, 1 or 2).
int save_figure(QCustomPlot& plot, const QString& option, const QString& out, int width,
                int height);

}  // namespace hil::ui
