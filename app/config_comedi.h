#pragma once

#include <QJsonObject>

#include "daq/comedi_wiring.h"
#include "json_reader.h"

namespace hil::app {

// daq.comedi as the config gives it: {"device": "/dev/comedi0", "channels": [{"signal",
// "direction", "subdevice", "channel", "range" (an index or {"min_V", "max_V"}), "aref",
// "scale": {"volts": [v0, v1], "value": [x0, x1]}, "calibration": {"gain", "offset_V"},
// "safe_V"}, ...]} (docs/daq.md). Only what a config can know is checked here; the board
// itself is checked when the run opens it (daq::resolve_wiring).
void read_comedi(ObjectReader& daq, daq::ComediSpec& spec);
QJsonObject comedi_json(const daq::ComediSpec& spec);

}  // namespace hil::app
