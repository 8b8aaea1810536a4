#pragma once

#include <QByteArray>
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <optional>

namespace hil::app {

// What QJsonDocument lets through but a config must not hold: a key given twice in one object
// (Qt keeps the last one silently) and a NUL or other raw control character inside a string.
// `bytes` must already parse as JSON. Returns "" or the first problem as "LINE:COLUMN: what",
// e.g. `9:7: duplicate key "m" (first at line 4): ...`, for the caller to prefix with the file.
QString strict_json_problem(const QByteArray& bytes);

// The JSON gate: bytes that must hold one JSON object, parsed and checked strictly (the above),
// or nullopt with one line in *errors: "PATH:LINE:COLUMN: what".
std::optional<QJsonObject> parse_json_object(const QByteArray& bytes, const QString& path,
                                             QStringList* errors);
// The same on a file read through the input gate (input_file.h: regular files only, at most
// max_bytes); `what` names the file's role in messages ("the config file", "the sweep spec").
std::optional<QJsonObject> read_json_file(const QString& path, qint64 max_bytes,
                                          const QString& what, QStringList* errors);

// Text a user gives (a config's strings, --set values, a CSV's cells) holds no control
// character: U+0000..U+001F and U+007F would break a CSV row, a terminal or a log line.
// The index of the first one in text, or -1.
qsizetype control_character_at(const QString& text);
// "the control character U+0001 at character 3; text may not hold control characters"
QString control_character_problem(const QString& text, qsizetype at);

}  // namespace hil::app
