#pragma once

#include <QString>

#include "core/reference.h"

namespace hil::app {

// Reads a trajectory CSV: rows of (t in s, θ_d), comma separated, '.' decimals, an optional
// header line, '#' comments. θ_d is in degrees unless the header's second column ends in
// "_rad". `scale` converts degrees to the stored unit (rad). Errors name the file and line.
bool load_trajectory(const QString& path, double scale, TableWave& out, QString* error);

}  // namespace hil::app
