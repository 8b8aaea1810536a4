#pragma once

#include <QJsonObject>

#include "app/run_config.h"
#include "json_reader.h"

namespace hil::app {

// controller.adaptation = {"m": {"min": 2, "max": 40}, ...} (docs/adaptive-backstepping.md):
// the bounds the adaptive controller keeps each estimate in; an estimate not named keeps its
// default (core/adaptation.h). Each bound within the estimate's default range, min < max, and
// the controller's model value inside them, or the field is named with the allowed range.
void read_adaptation(ObjectReader& controller, RunConfig& c);
QJsonObject adaptation_json(const AdaptationBounds& bounds);

}  // namespace hil::app
