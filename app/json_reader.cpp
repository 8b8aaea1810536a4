#include "json_reader.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QRegularExpression>
#include <cmath>

#include "core/format.h"
#include "json_strict.h"

namespace hil::app {

void ConfigErrors::add(const QString& path, const QString& message) {
    QString source = source_;
    // A list item reads faults[0].target here and faults.0.target on the command line.
    static const QRegularExpression index("\\[(\\d+)\\]");
    const QString dotted = QString(path).replace(index, ".\\1");
    for (const auto& [set_path, text] : overrides_) {
        if (dotted == set_path || dotted.startsWith(set_path + ".") ||
            set_path.startsWith(dotted + ".")) {
            source = text;
        }
    }
    lines_.append(path.isEmpty() ? source + ": " + message : source + ": " + path + ": " + message);
}

QString number_text(double value) { return QString::fromStdString(shortest(value)); }

QString range_text(Range range, const QString& unit) {
    const QString text = "[" + number_text(range.min) + ", " + number_text(range.max) + "]";
    return unit.isEmpty() ? text : text + " " + unit;
}

QString describe(const QJsonValue& value) {
    switch (value.type()) {
        case QJsonValue::Double:
            return number_text(value.toDouble());
        case QJsonValue::String:
            return "\"" + value.toString() + "\" (a string)";
        case QJsonValue::Bool:
            return value.toBool() ? "true (a boolean)" : "false (a boolean)";
        case QJsonValue::Null:
            return "null";
        case QJsonValue::Array:
            return "an array";
        case QJsonValue::Object:
            return "an object";
        default:
            return "nothing";
    }
}

bool ObjectReader::present(const QString& key) {
    allowed_.append(key);
    if (!object_.contains(key)) return false;
    if (!found_.contains(key)) found_.append(key);
    return true;
}

double ObjectReader::number(const QString& key, double fallback, Range range,
                            QAnyStringView unit_view) {
    if (!present(key)) return fallback;
    const QJsonValue value = object_.value(key);
    const double v = value.toDouble();
    if (value.isDouble() && std::isfinite(v) && range.contains(v)) return v;
    // The messages are built only when needed: a sweep's check reads millions of good values.
    const QString unit = unit_view.toString();
    const QString allowed = range_text(range, unit);
    if (!value.isDouble()) {
        errors_.add(path_of(key), "expected a number in " + allowed + ", got " + describe(value));
    } else if (!std::isfinite(v)) {
        errors_.add(path_of(key),
                    "value " + number_text(v) + " is not finite (allowed: " + allowed + ")");
    } else {
        const QString suffix = unit.isEmpty() ? QString() : " " + unit;
        errors_.add(path_of(key), "value " + number_text(v) + suffix +
                                      " is outside the allowed range " + allowed);
    }
    return fallback;
}

int ObjectReader::integer(const QString& key, int fallback, Range range) {
    const int errors_before = errors_.lines().size();
    const double v = number(key, fallback, range, {});
    if (errors_.lines().size() != errors_before) return fallback;
    if (v != std::floor(v)) {
        errors_.add(path_of(key), "value " + number_text(v) + " must be a whole number in " +
                                      range_text(range, {}));
        return fallback;
    }
    return static_cast<int>(v);
}

QString ObjectReader::string(const QString& key, const QString& fallback) {
    if (!present(key)) return fallback;
    const QJsonValue value = object_.value(key);
    if (!value.isString()) {
        errors_.add(path_of(key), "expected a string, got " + describe(value));
        return fallback;
    }
    const QString text = value.toString();
    if (const qsizetype at = control_character_at(text); at >= 0) {
        errors_.add(path_of(key), "the string holds " + control_character_problem(text, at));
        return fallback;
    }
    return text;
}

bool ObjectReader::boolean(const QString& key, bool fallback) {
    if (!present(key)) return fallback;
    const QJsonValue value = object_.value(key);
    if (!value.isBool()) {
        errors_.add(path_of(key), "expected true or false, got " + describe(value));
        return fallback;
    }
    return value.toBool();
}

QString ObjectReader::choice(const QString& key, const QString& fallback,
                             const QStringList& allowed) {
    if (!present(key)) return fallback;
    return checked_choice(key, fallback, allowed);
}

QString ObjectReader::checked_choice(const QString& key, const QString& fallback,
                                     const QStringList& allowed) {
    const QJsonValue value = object_.value(key);
    if (!value.isString() || !allowed.contains(value.toString())) {
        errors_.add(path_of(key), describe(value) + " is not one of: " + allowed.join(", "));
        return fallback;
    }
    return value.toString();
}

QJsonObject ObjectReader::object(const QString& key) {
    if (!present(key)) return {};
    const QJsonValue value = object_.value(key);
    if (!value.isObject()) {
        errors_.add(path_of(key), "expected an object ({...}), got " + describe(value));
        return {};
    }
    return value.toObject();
}

QJsonArray ObjectReader::array(const QString& key) {
    if (!present(key)) return {};
    const QJsonValue value = object_.value(key);
    if (!value.isArray()) {
        errors_.add(path_of(key), "expected an array ([...]), got " + describe(value));
        return {};
    }
    return value.toArray();
}

void ObjectReader::finish(const QString& what) {
    if (found_.size() == object_.size()) return;  // every key was asked for
    for (const QString& key : object_.keys()) {
        if (allowed_.contains(key)) continue;
        const QString context = what.isEmpty() ? QString() : " for " + what;
        errors_.add(path_of(key),
                    "unknown key" + context + " (allowed here: " + allowed_.join(", ") + ")");
    }
}

}  // namespace hil::app
