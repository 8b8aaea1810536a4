#pragma once

#include <QString>

#include "app/json_reader.h"
#include "app/rig_fields.h"
#include "core/faults.h"
#include "ui/units.h"

namespace hil::ui {

// A fault's value as the window shows and takes it: in the plots' units (θ in degrees,
// pressures in MPa, the spool in mm), the config keeping SI. shown = SI × scale, and
// SI = shown × to_si (each factor exact where it can be: 1e6 for MPa, not 1 / 1e-6).
struct ShownUnit {
    QString unit;
    double scale = 1.0;
    double to_si = 1.0;
};

inline ShownUnit shown_unit(const QString& si_unit) {
    if (si_unit == "rad") return {"deg", kDegPerRad, kRadPerDeg};
    if (si_unit == "Pa") return {"MPa", kMpaPerPa, 1e6};
    if (si_unit == "m") return {"mm", kMmPerM, 1e-3};
    if (si_unit == "m/s") return {"mm/s", kMmPerM, 1e-3};
    return {si_unit, 1.0, 1.0};  // rad/s as the config has it
}

// The unit a fault's value is typed and shown in: a sensor's offset, drift and noise in the
// plots' units (a drift per second), everything else as the config has it.
inline ShownUnit shown_value_unit(FaultKind kind, FaultTarget target) {
    const app::FaultValueRule rule = app::fault_value_rule(kind, target);
    if (!target.is_sensor() || rule.unit.isEmpty()) return {rule.unit, 1.0};
    const ShownUnit base = shown_unit(app::qt_text(si_unit(target.sensor)));
    return kind == FaultKind::Drift ? ShownUnit{base.unit + "/s", base.scale, base.to_si} : base;
}

// The range as a form says it: 6 significant digits ("[-5.72958e+10, 5.72958e+10] deg"); the
// check itself is on the exact bounds.
inline QString shown_range_text(Range r, const QString& unit) {
    return QString("[%1, %2] %3").arg(r.min, 0, 'g', 6).arg(r.max, 0, 'g', 6).arg(unit).trimmed();
}

// The value as shown: 12 significant digits, so 1.15 deg typed reads back as 1.15.
inline QString shown_value(const FaultSpec& f) {
    const ShownUnit u = shown_value_unit(f.kind, f.target);
    return QString::number(f.value * u.scale, 'g', 12);
}

}  // namespace hil::ui
