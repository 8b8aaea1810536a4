#include "config_overrides.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QRegularExpression>
#include <charconv>
#include <string>

#include "json_strict.h"

namespace hil::app {

namespace {

QJsonValue parse_value(const QString& text, QString* error) {
    // from_chars reads '.' decimals whatever the process locale (Qt sets it from the user's).
    const std::string bytes = text.trimmed().toStdString();
    double number = 0.0;
    const char* end = bytes.data() + bytes.size();
    const auto [ptr, status] = std::from_chars(bytes.data(), end, number);
    if (!bytes.empty() && status == std::errc() && ptr == end) return QJsonValue(number);
    if (!bytes.empty() && status == std::errc::result_out_of_range && ptr == end) {
        *error = QString::fromStdString(bytes) +
                 " is a number outside the range of a double (0, or a magnitude from about "
                 "4.9e-324 to 1.8e+308)";
        return {};
    }
    if (text == "true") return QJsonValue(true);
    if (text == "false") return QJsonValue(false);
    if (text.startsWith('{') || text.startsWith('[')) {
        const QByteArray json = ("{\"v\":" + text + "}").toUtf8();
        const QJsonDocument document = QJsonDocument::fromJson(json);
        if (document.isObject()) {
            if (const QString problem = strict_json_problem(json); !problem.isEmpty()) {
                *error = "the JSON value, at " + problem;
                return {};
            }
            return document.object().value("v");
        }
    }
    return QJsonValue(text);
}

// The config with `value` at keys[index..] under `node`. A list (e.g. `faults`) takes an
// index as its key: faults.0.kind; the index one past the end appends an item.
QJsonValue with_value(const QJsonValue& node, const QStringList& keys, int index,
                      const QJsonValue& value, QString* error) {
    if (index == keys.size()) return value;
    const QString& key = keys[index];
    const bool last = index == keys.size() - 1;
    bool numeric_key = false;
    key.toInt(&numeric_key);
    if (node.isArray() || (node.isUndefined() && numeric_key)) {  // a new list starts at item 0
        QJsonArray array = node.toArray();
        bool numeric = false;
        const int item = key.toInt(&numeric);
        if (!numeric || item < 0 || item > array.size()) {
            *error = keys.mid(0, index).join('.') + " is a list of " +
                     QString::number(array.size()) + " items: \"" + key +
                     "\" is not an index in [0, " + QString::number(array.size()) + "]";
            return node;
        }
        const QJsonValue existing = item < array.size() ? array.at(item) : QJsonValue();
        const QJsonValue changed = with_value(existing, keys, index + 1, value, error);
        if (item < array.size()) {
            array.replace(item, changed);
        } else {
            array.append(changed);
        }
        return array;
    }
    QJsonObject object = node.toObject();
    const QJsonValue existing = object.value(key);
    if (!last && !existing.isUndefined() && !existing.isObject() && !existing.isArray()) {
        *error = keys.mid(0, index + 1).join('.') +
                 " is not an object in the config, so it has no key " + keys[index + 1];
        return node;
    }
    object.insert(key, with_value(existing, keys, index + 1, value, error));
    return object;
}

// Dot-separated names of ASCII letters, digits and _ (by hand: a sweep's check applies
// millions of lines, and a regular expression per line was a tenth of its time).
bool is_key_path(const QString& path) {
    bool name_started = false;
    for (const QChar c : path) {
        const char16_t u = c.unicode();
        if ((u >= 'A' && u <= 'Z') || (u >= 'a' && u <= 'z') || (u >= '0' && u <= '9') ||
            u == '_') {
            name_started = true;
        } else if (u == '.' && name_started) {
            name_started = false;
        } else {
            return false;
        }
    }
    return name_started;
}

}  // namespace

QString apply_override(QJsonObject& config, const QString& line, QString* error) {
    const int equals = line.indexOf('=');
    if (equals <= 0) {
        *error = "expected key.path=value (for example controller.gains.k_1=250)";
        return {};
    }
    // faults[0].kind is faults.0.kind.
    static const QRegularExpression index_pattern("\\[(\\d+)\\]");
    QString path = line.left(equals).trimmed();
    if (path.contains('[')) path.replace(index_pattern, ".\\1");
    if (!is_key_path(path)) {
        *error = "\"" + path + "\" is not a key path: dot-separated names of letters, digits and _";
        return {};
    }
    const QString text = line.mid(equals + 1);
    if (text.trimmed().isEmpty()) {
        *error = "no value after '=' for " + path;
        return {};
    }
    const QJsonValue value = parse_value(text, error);
    if (!error->isEmpty()) return {};
    config = with_value(config, path.split('.'), 0, value, error).toObject();
    return error->isEmpty() ? path : QString();
}

}  // namespace hil::app
