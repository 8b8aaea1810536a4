#pragma once

#include <QJsonObject>
#include <QString>

#include "app/run_config.h"
#include "json_reader.h"

namespace hil::app {

// controller.replay = {"path": "rec.csv", "column": "u_A"} (docs/identify.md): the recording
// read (path resolved against base_dir), its t_s checked, u_A within ±i_max of the plant read
// before it. Errors name the file and row.
void read_replay(ObjectReader& controller, RunConfig& c, const QString& base_dir);
// Once the duration is known: a recording shorter than the run is refused.
void check_replay_covers(const RunConfig& c, ConfigErrors& errors);
QJsonObject replay_json(const ReplayConfig& replay);

}  // namespace hil::app
