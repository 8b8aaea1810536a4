#pragma once

#include <QJsonObject>
#include <QJsonValue>
#include <QString>

#include "core/faults.h"
#include "core/plant_model.h"
#include "core/range.h"
#include "json_reader.h"

namespace hil::app {

// The real rig's fields one at a time (config_rig.cpp), for the window's Faults panel: the same
// ranges, checks and messages as the config reader, never a second copy of them.
inline constexpr Range kTorqueRange{-1e4, 1e4};            // disturbance.torque, N·m
inline constexpr Range kPayloadRange{0.0, 200.0};          // disturbance.payload, kg
inline constexpr Range kFaultTimeRange{0.0, 86400.0};      // at_s, until_s, arm_after_s
inline constexpr Range kFaultsSeedRange{0, 2147483647.0};  // faults_seed

// faults[i] as the config reads it: appended to `out` when valid, else every problem goes to
// `errors` under `path` ("faults[2].value: ...").
void read_fault(const QJsonValue& item, const QString& path, PlantKind plant_model,
                ConfigErrors& errors, FaultList& out);
// Its inverse, as a saved config writes it.
QJsonObject fault_json(const FaultSpec& fault);
// What `value` means for a `kind` fault on `target`: whether it takes one, its range in `unit`
// (the channel's SI unit for a sensor), and what it does, for messages.
struct FaultValueRule {
    bool needed;
    Range range;
    QString unit;
    QString meaning;
};
FaultValueRule fault_value_rule(FaultKind kind, FaultTarget target);
// Whether a `kind` fault on `target` takes a value, and what it means: "[0, 1] (f: ...)".
bool fault_takes_value(FaultKind kind, FaultTarget target);
QString fault_value_text(FaultKind kind, FaultTarget target);

}  // namespace hil::app
