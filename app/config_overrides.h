#pragma once

#include <QJsonObject>
#include <QString>

namespace hil::app {

// Applies one `--set key.path=value` to a config object, creating the objects on the way.
// The value reads as a number (C locale; "nan"/"inf" stay numbers so validation names them),
// true/false, a JSON object or array, or else a string. Returns the key path; on a malformed
// line returns an empty path and sets *error.
QString apply_override(QJsonObject& config, const QString& line, QString* error);

}  // namespace hil::app
