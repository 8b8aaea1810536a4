#include "config_comedi.h"

#include <QJsonArray>
#include <cmath>

using namespace Qt::StringLiterals;  // u"key"_s: keys without a conversion per read

namespace hil::app {

namespace {

constexpr Range kVoltsRange{-1000.0, 1000.0};
constexpr Range kIndexRange{0, 1023};
constexpr int kMaxWires = 32;

// A [a, b] pair of numbers at key, or nullopt after saying what is wrong.
std::optional<std::array<double, 2>> pair_at(ObjectReader& r, const QString& key, Range range) {
    const QJsonArray list = r.array(key);
    const bool ok = list.size() == 2 && list[0].isDouble() && list[1].isDouble();
    if (!ok) {
        r.errors().add(r.path_of(key), "needs two numbers, e.g. [-10, 10]");
        return std::nullopt;
    }
    std::array<double, 2> v{list[0].toDouble(), list[1].toDouble()};
    for (double x : v) {
        if (!(std::isfinite(x) && x >= range.min && x <= range.max)) {
            r.errors().add(r.path_of(key),
                           QString("%1 is outside [%2, %3]").arg(x).arg(range.min).arg(range.max));
            return std::nullopt;
        }
    }
    if (v[0] == v[1]) {
        r.errors().add(r.path_of(key), "its two values are equal; a scale needs two points");
        return std::nullopt;
    }
    return v;
}

void read_range(ObjectReader& r, daq::WireSpec& w) {
    if (!r.has(u"range"_s)) return;
    if (r.peek(u"range"_s).isObject()) {
        const QJsonObject o = r.object(u"range"_s);
        ObjectReader range(o, r.path_of("range"), r.errors());
        w.range_min_v = range.number(u"min_V"_s, -10.0, kVoltsRange, "V");
        w.range_max_v = range.number(u"max_V"_s, 10.0, kVoltsRange, "V");
        if (w.range_min_v >= w.range_max_v)
            r.errors().add(r.path_of("range"), "min_V must be below max_V");
        range.finish("a range (allowed: min_V, max_V)");
        return;
    }
    w.range = r.integer(u"range"_s, 0, kIndexRange);
}

void read_scale(ObjectReader& r, daq::WireSpec& w) {
    if (!r.has(u"scale"_s)) return;
    const QJsonObject o = r.object(u"scale"_s);
    ObjectReader scale(o, r.path_of("scale"), r.errors());
    const auto volts = pair_at(scale, u"volts"_s, kVoltsRange);
    const auto value = pair_at(scale, u"value"_s, {-1e12, 1e12});
    scale.finish("a scale (allowed: volts, value)");
    if (volts && value) w.scale = daq::SignalScale{*volts, *value};
}

void read_wire(const QJsonValue& item, const QString& path, ConfigErrors& errors,
               std::vector<daq::WireSpec>& out) {
    if (!item.isObject()) {
        errors.add(path, "must be an object {\"signal\", \"direction\", \"channel\", ...}");
        return;
    }
    const QJsonObject o = item.toObject();
    ObjectReader r(o, path, errors);
    daq::WireSpec w;
    const QString signal = r.string(u"signal"_s, {});
    if (const auto s = daq::WireSignal::from_name(signal.toStdString())) {
        w.signal = *s;
    } else {
        errors.add(r.path_of("signal"),
                   "\"" + signal +
                       "\" is no signal; allowed: theta, theta_dot, p1, p2, p_L, x_v, x_v_dot, u");
    }
    if (!r.has(u"direction"_s)) errors.add(r.path_of("direction"), "missing; allowed: in, out");
    w.direction = r.choice(u"direction"_s, daq::WireDirection::in);
    if (!r.has(u"channel"_s)) errors.add(r.path_of("channel"), "missing; a channel number");
    w.channel = r.integer(u"channel"_s, 0, kIndexRange);
    w.subdevice = r.has(u"subdevice"_s) ? r.integer(u"subdevice"_s, 0, kIndexRange) : -1;
    read_range(r, w);
    w.aref = r.choice(u"aref"_s, daq::WireAref::ground);
    read_scale(r, w);
    if (r.has(u"calibration"_s)) {
        const QJsonObject c = r.object(u"calibration"_s);
        ObjectReader cal(c, r.path_of("calibration"), errors);
        w.gain = cal.number(u"gain"_s, 1.0, {0.5, 2.0}, "");
        w.offset_v = cal.number(u"offset_V"_s, 0.0, {-1.0, 1.0}, "V");
        cal.finish("a calibration (allowed: gain, offset_V)");
    }
    if (r.has(u"safe_V"_s)) {
        if (w.direction == daq::WireDirection::in)
            errors.add(r.path_of("safe_V"), "only an output (direction \"out\") has a safe value");
        w.safe_v = r.number(u"safe_V"_s, 0.0, kVoltsRange, "V");
    }
    r.finish("a Comedi wire");
    out.push_back(std::move(w));
}

}  // namespace

void read_comedi(ObjectReader& daq, daq::ComediSpec& spec) {
    const QJsonObject o = daq.object(u"comedi"_s);
    ObjectReader r(o, daq.path_of("comedi"), daq.errors());
    spec.device = r.string(u"device"_s, QString::fromStdString(spec.device)).toStdString();
    if (spec.device.empty()) r.errors().add(r.path_of("device"), "is empty; e.g. /dev/comedi0");
    if (!r.has(u"channels"_s)) {
        r.errors().add(r.path_of("channels"),
                       "missing: the wires, e.g. [{\"signal\": \"theta\", \"direction\": \"in\", "
                       "\"channel\": 0}, {\"signal\": \"u\", \"direction\": \"out\", "
                       "\"channel\": 0}] (docs/daq.md)");
    }
    const QJsonArray list = r.array(u"channels"_s);
    if (list.size() > kMaxWires) {
        r.errors().add(r.path_of("channels"),
                       QString("%1 wires; at most %2 are allowed").arg(list.size()).arg(kMaxWires));
    } else {
        spec.wires.clear();
        for (int i = 0; i < list.size(); ++i)
            read_wire(list[i], r.path_of(QString("channels[%1]").arg(i)), r.errors(), spec.wires);
    }
    r.finish("daq.comedi (allowed: device, channels)");
}

QJsonObject comedi_json(const daq::ComediSpec& spec) {
    QJsonArray wires;
    for (const daq::WireSpec& w : spec.wires) {
        QJsonObject o{{"signal", QString::fromStdString(w.signal.name())},
                      {"direction", qt_name(w.direction)},
                      {"channel", w.channel}};
        if (w.subdevice >= 0) o["subdevice"] = w.subdevice;
        if (w.range >= 0) o["range"] = w.range;
        if (std::isfinite(w.range_min_v))
            o["range"] = QJsonObject{{"min_V", w.range_min_v}, {"max_V", w.range_max_v}};
        if (w.aref != daq::WireAref::ground) o["aref"] = qt_name(w.aref);
        if (w.scale)
            o["scale"] = QJsonObject{{"volts", QJsonArray{w.scale->volts[0], w.scale->volts[1]}},
                                     {"value", QJsonArray{w.scale->value[0], w.scale->value[1]}}};
        if (w.gain != 1.0 || w.offset_v != 0.0)
            o["calibration"] = QJsonObject{{"gain", w.gain}, {"offset_V", w.offset_v}};
        if (w.safe_v) o["safe_V"] = *w.safe_v;
        wires.append(o);
    }
    return {{"device", QString::fromStdString(spec.device)}, {"channels", wires}};
}

}  // namespace hil::app
