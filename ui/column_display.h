#pragma once

#include <QString>

namespace hil::ui {

// A run CSV's column as the window shows it: "p_L_Pa" is "p_L [MPa]" with values × 1e-6, as the
// fixed plots show it (θ in degrees, pressures in MPa, the spool in mm, u in mA). The CSV keeps
// its SI columns; only what is drawn is scaled.
struct ColumnDisplay {
    QString label;       // "p_L [MPa]"
    double scale = 1.0;  // shown = CSV value × scale
};

ColumnDisplay column_display(const QString& column);

}  // namespace hil::ui
