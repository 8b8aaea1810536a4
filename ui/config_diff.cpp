#include "ui/config_diff.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QLocale>
#include <QMap>

namespace hil::ui {

namespace {

void flatten(const QJsonValue& value, const QString& path, QMap<QString, QString>& out) {
    if (value.isObject()) {
        const QJsonObject object = value.toObject();
        for (auto it = object.begin(); it != object.end(); ++it)
            flatten(it.value(), path.isEmpty() ? it.key() : path + "." + it.key(), out);
    } else if (value.isArray()) {
        out[path] =
            QString::fromUtf8(QJsonDocument(value.toArray()).toJson(QJsonDocument::Compact));
    } else if (value.isDouble()) {
        out[path] = QString::number(value.toDouble(), 'g', QLocale::FloatingPointShortest);
    } else if (value.isString()) {
        out[path] = value.toString();
    } else {
        out[path] = value.toVariant().toString();
    }
}

}  // namespace

std::vector<std::string> config_changes(const QJsonObject& before, const QJsonObject& after) {
    QMap<QString, QString> a, b;
    flatten(before, {}, a);
    flatten(after, {}, b);
    QStringList keys = a.keys() + b.keys();
    keys.removeDuplicates();
    keys.sort();
    std::vector<std::string> lines;
    for (const QString& key : keys) {
        const QString from = a.value(key, "(none)"), to = b.value(key, "(none)");
        if (from != to) lines.push_back((key + " " + from + " -> " + to).toStdString());
    }
    return lines;
}

}  // namespace hil::ui
