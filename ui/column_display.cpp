#include "ui/column_display.h"

#include <QRegularExpression>

#include "ui/units.h"

namespace hil::ui {

namespace {

struct UnitSuffix {
    const char* suffix;
    const char* unit;
    double scale;
};

// Longest first: "_rad_s" before "_s", "_m_s" before "_m".
constexpr UnitSuffix kSuffixes[] = {
    {"_rad_s2", "rad/s²", 1.0}, {"_rad_s", "rad/s", 1.0},    {"_Pa_s", "MPa/s", kMpaPerPa},
    {"_m_s", "mm/s", kMmPerM},  {"_Nm_s", "N·m·s", 1.0},     {"_Pa", "MPa", kMpaPerPa},
    {"_deg", "deg", 1.0},       {"_rad", "deg", kDegPerRad}, {"_Nm", "N·m", 1.0},
    {"_kg", "kg", 1.0},         {"_A", "mA", kMaPerA},       {"_m", "mm", kMmPerM},
    {"_s", "s", 1.0},
};

struct Symbol {
    const char* stem;
    const char* shown;
};
constexpr Symbol kSymbols[] = {
    {"theta", "θ"},
    {"theta_ref", "θ_d"},
    {"theta_dot", "dθ/dt"},
    {"theta_measured", "θ measured"},
    {"error", "e_1"},
    {"x_v_dot", "dx_v/dt"},
    {"t", "t"},
};

}  // namespace

ColumnDisplay column_display(const QString& column) {
    QString stem = column, unit;
    double scale = 1.0;
    for (const UnitSuffix& s : kSuffixes) {
        if (column.endsWith(QLatin1String(s.suffix)) &&
            column.size() > qsizetype(strlen(s.suffix))) {
            stem = column.chopped(qsizetype(strlen(s.suffix)));
            unit = QString::fromUtf8(s.unit);
            scale = s.scale;
            break;
        }
    }
    QString shown = stem;
    for (const Symbol& s : kSymbols)
        if (stem == QLatin1String(s.stem)) shown = QString::fromUtf8(s.shown);
    static const QRegularExpression error_n("^e([2-9])$");  // e2_rad_s ... e5_m_s: e_2 ... e_5
    if (const auto m = error_n.match(stem); m.hasMatch()) shown = "e_" + m.captured(1);
    return {unit.isEmpty() ? shown : shown + " [" + unit + "]", scale};
}

}  // namespace hil::ui
