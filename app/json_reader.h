#pragma once

#include <QAnyStringView>
#include <QJsonArray>
#include <QJsonObject>
#include <QSet>
#include <QString>
#include <QStringList>

#include "core/enum_names.h"
#include "core/run_config.h"

namespace hil::app {

inline QString qt_text(std::string_view text) {
    return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
}

// An enum's names (its table in core) as Qt strings, for JSON and messages.
template <class E>
QString qt_name(E value) {
    return qt_text(name_of(value));
}
template <class E>
QStringList qt_names() {
    QStringList names;
    for (const EnumName<E>& entry : enum_names(E{}))
        names.append(
            QString::fromUtf8(entry.name.data(), static_cast<qsizetype>(entry.name.size())));
    return names;
}

// Collects every problem of one config, each a full line naming where, what and what is allowed.
class ConfigErrors {
  public:
    explicit ConfigErrors(QString source) : source_(std::move(source)) {}
    // Paths set from the command line are reported as coming from there, not from the file:
    // `source` is what the user typed, e.g. "--set k=1" or a sweep spec's key.
    void add_override(const QString& path, const QString& source) {
        overrides_.append({path, source});
    }
    void add(const QString& path, const QString& message);
    bool empty() const { return lines_.isEmpty(); }
    const QStringList& lines() const { return lines_; }

  private:
    QString source_;
    QList<QPair<QString, QString>> overrides_;
    QStringList lines_;
};

// Reads one JSON object against a schema that the calls themselves spell out: each getter
// names a key it allows; finish() reports every key nobody asked for.
class ObjectReader {
  public:
    ObjectReader(const QJsonObject& object, QString path, ConfigErrors& errors)
        : object_(object), path_(std::move(path)), errors_(errors) {
        allowed_.reserve(32);  // the keys a section asks for, without regrowing
        found_.reserve(16);
    }

    // `unit` is only turned into text for a message.
    double number(const QString& key, double fallback, Range range, QAnyStringView unit);
    int integer(const QString& key, int fallback, Range range);
    QString choice(const QString& key, const QString& fallback, const QStringList& allowed);
    // The value named at key in E's name table (core/enum_names.h); fallback if absent or bad.
    template <class E>
    E choice(const QString& key, E fallback) {
        if (!present(key)) return fallback;
        static const QStringList names = qt_names<E>();  // once per enum, not per config
        const QString name = checked_choice(key, {}, names);
        return value_of<E>(name.toStdString()).value_or(fallback);
    }
    QString string(const QString& key, const QString& fallback);
    bool boolean(const QString& key, bool fallback);
    // The sub-object at key (empty if absent); a non-object is reported.
    QJsonObject object(const QString& key);
    // The array at key (empty if absent); a non-array is reported.
    QJsonArray array(const QString& key);
    // Whether the key is there; either way it is an allowed key from now on.
    bool has(const QString& key) { return present(key); }
    // Every key of the object, for maps whose keys are data (e.g. parameter overrides).
    QStringList keys() const { return object_.keys(); }
    // The raw value at key, for a decision before the key is read (nothing is checked).
    QJsonValue peek(const QString& key) const { return object_.value(key); }
    void finish(const QString& what = {});

    QString path_of(const QString& key) const { return path_.isEmpty() ? key : path_ + "." + key; }
    ConfigErrors& errors() { return errors_; }

  private:
    bool present(const QString& key);
    // The string at a key known to be present, if it is one of `allowed`; else said.
    QString checked_choice(const QString& key, const QString& fallback, const QStringList& allowed);

    QJsonObject object_;
    QString path_;
    ConfigErrors& errors_;
    QStringList allowed_;
    QStringList found_;  // the object's keys asked for: all of them means finish() has no work
};

// How a JSON value reads in a message: numbers shortest round-trip, strings quoted.
QString describe(const QJsonValue& value);
QString number_text(double value);
// "[min, max] unit" (no unit: "[min, max]"), as every range message says it.
QString range_text(Range range, const QString& unit);

}  // namespace hil::app
