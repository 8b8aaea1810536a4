// The real rig's keys (docs/model.md §6): `disturbance`, `faults`, `faults_seed`, `safety`.
// Absent keys leave the ideal rig, and a config without them writes none of them back.
#include <QJsonArray>
#include <cmath>
#include <limits>

#include "config_wave.h"
#include "core/units.h"
#include "rig_fields.h"

using namespace Qt::StringLiterals;  // u"key"_s: keys without a conversion per read

namespace hil::app {

namespace {

constexpr Range kSensorValueRange{-1e9, 1e9};  // offset, drift: SI unit (per s)
constexpr Range kGainErrorRange{-1.0, 10.0};   // relative
constexpr Range kNoiseSigmaRange{0.0, 1e9};    // SI unit
constexpr Range kBlockageRange{0.0, 1.0};      // f
constexpr Range kLossRampRange{0.0, 86400.0};  // s
constexpr Range kAngleLimitRange{0.0, 180.0};  // deg
constexpr Range kSpeedLimitRange{1e-6, 1e4};   // rad/s: a limit of 0 would trip at rest
const QStringList kSupplyKinds{"step", "csv"};

}  // namespace

FaultValueRule fault_value_rule(FaultKind kind, FaultTarget target) {
    const QString unit = target.is_sensor() ? qt_text(si_unit(target.sensor)) : QString();
    const bool pressure = unit == "Pa";  // a pressure's offset or drift: the one pressure rule
    switch (kind) {
        case FaultKind::Offset:
            return {true, pressure ? kPressureChangeRange : kSensorValueRange, unit,
                    "the offset added to the reading"};
        case FaultKind::Gain:
            return {true, kGainErrorRange, {}, "the relative gain error: 0.1 = +10%"};
        case FaultKind::Drift:
            return {true, pressure ? kPressureChangeRange : kSensorValueRange, unit + "/s",
                    "the reading's drift rate"};
        case FaultKind::Noise:
            return {true, pressure ? kPressureRange : kNoiseSigmaRange, unit,
                    "σ of the noise added each period"};
        case FaultKind::Blockage:
            return {true, kBlockageRange, {}, "f: the valve's flow gain becomes k_q × f"};
        case FaultKind::Loss:
            return {true, kLossRampRange, "s", "the ramp from p_s to p_t"};
        default:
            return {false, {0, 0}, {}, {}};
    }
}

namespace {

QStringList kinds_for(FaultTarget target) {
    QStringList out;
    for (const EnumName<FaultKind>& kind : kFaultKindNames)
        if (fits(target, kind.value)) out.append(qt_name(kind.value));
    return out;
}

void read_safety(ObjectReader& top, PlantKind plant_model, SafetyLimits& s) {
    const QJsonObject object = top.object(u"safety"_s);
    if (!top.has(u"safety"_s)) return;
    ObjectReader r(object, "safety", top.errors());
    s.enabled = true;
    auto limit = [&](const QString& key, Range range, const QString& unit, double scale) {
        if (!r.has(key)) return std::numeric_limits<double>::quiet_NaN();
        return r.number(key, std::numeric_limits<double>::quiet_NaN(), range, unit) * scale;
    };
    s.theta_margin_rad = limit("theta_margin_deg", kAngleLimitRange, "deg", kRadPerDeg);
    s.max_speed_rad_s = limit("max_speed_rad_s", kSpeedLimitRange, "rad/s", 1.0);
    s.max_error_rad = limit("max_error_deg", kAngleLimitRange, "deg", kRadPerDeg);
    s.arm_after_s = r.number(u"arm_after_s"_s, 0.0, kFaultTimeRange, "s");
    // The limits bound p1 and p2 (absolute pressures) or, for the reduced model, p_L (a
    // difference): the same rule as every other pressure of that kind.
    const Range pressures =
        plant_model == PlantKind::Reduced ? kPressureChangeRange : kPressureRange;
    s.pressure_min_pa = limit("pressure_min_Pa", pressures, "Pa", 1.0);
    s.pressure_max_pa = limit("pressure_max_Pa", pressures, "Pa", 1.0);
    s.reaction = r.choice(u"reaction"_s, SafetyReaction::Report);
    if (!(s.pressure_min_pa < s.pressure_max_pa) && !std::isnan(s.pressure_min_pa) &&
        !std::isnan(s.pressure_max_pa))
        r.errors().add("safety",
                       "pressure_min_Pa = " + number_text(s.pressure_min_pa) +
                           " Pa is not below pressure_max_Pa = " + number_text(s.pressure_max_pa) +
                           " Pa: every pressure would trip the monitor");
    r.finish("the safety monitor");
}

}  // namespace

void read_fault(const QJsonValue& item, const QString& path, PlantKind plant_model,
                ConfigErrors& errors, FaultList& out) {
    if (!item.isObject()) {
        errors.add(path, "expected an object {\"at_s\", \"target\", \"kind\", ...}, got " +
                             describe(item));
        return;
    }
    ObjectReader r(item.toObject(), path, errors);
    FaultSpec f;
    const int errors_before = errors.lines().size();
    if (!r.has(u"target"_s))
        errors.add(r.path_of("target"), "missing: one of " + qt_names<FaultTarget>().join(", "));
    const bool has_kind = r.has(u"kind"_s);
    f.at_s = r.number(u"at_s"_s, 0.0, kFaultTimeRange, "s");
    const QString target = r.choice(u"target"_s, {}, qt_names<FaultTarget>());
    if (!target.isEmpty()) f.target = *value_of<FaultTarget>(target.toStdString());
    const QStringList allowed = kinds_for(f.target);
    if (!has_kind && !target.isEmpty())
        errors.add(r.path_of("kind"), "missing: for " + target + " one of " + allowed.join(", "));
    const QString kind = target.isEmpty() ? QString() : r.choice(u"kind"_s, {}, allowed);
    if (!kind.isEmpty()) f.kind = *value_of<FaultKind>(kind.toStdString());
    if (f.target.is_sensor() && !plant_has_sensor(plant_model, f.target.sensor)) {
        QStringList pressures;
        for (Sensor s : plant_sensors(plant_model))
            if (si_unit(s) == "Pa") pressures.append(qt_name(FaultTarget::of(s)));
        errors.add(r.path_of("target"),
                   "\"" + target + "\" is not a sensor of the " + qt_name(plant_model) +
                       " plant (its pressure sensors: " + pressures.join(", ") + ")");
    }
    if (!kind.isEmpty()) {
        const FaultValueRule rule = fault_value_rule(f.kind, f.target);
        const QString unit = rule.unit.isEmpty() ? QString() : " " + rule.unit;
        const QString allowed = range_text(rule.range, rule.unit) + " (" + rule.meaning + ")";
        if (rule.needed && !r.has(u"value"_s)) {
            errors.add(r.path_of("value"),
                       "missing: a " + kind + " fault needs a value in " + allowed);
        } else if (rule.needed) {
            // Read unbounded, then checked here: the message names the range once, with its
            // meaning.
            constexpr double inf = std::numeric_limits<double>::infinity();
            const int before = errors.lines().size();
            f.value = r.number(u"value"_s, 0.0, {-inf, inf}, rule.unit);
            if (errors.lines().size() == before && !rule.range.contains(f.value))
                errors.add(r.path_of("value"), "value " + number_text(f.value) + unit +
                                                   " is outside the allowed range " + allowed);
        }
    }
    if (r.has(u"until_s"_s)) {
        f.until_s = r.number(u"until_s"_s, f.until_s, kFaultTimeRange, "s");
        if (std::isfinite(f.until_s) && !(f.until_s > f.at_s))
            errors.add(r.path_of("until_s"), "value " + number_text(f.until_s) +
                                                 " s must be after at_s = " + number_text(f.at_s) +
                                                 " s");
    }
    r.finish(kind.isEmpty() ? QString("a fault") : "a " + kind + " fault");
    if (errors.lines().size() == errors_before) out.add(f);
}

bool fault_takes_value(FaultKind kind, FaultTarget target) {
    return fault_value_rule(kind, target).needed;
}

QString fault_value_text(FaultKind kind, FaultTarget target) {
    const FaultValueRule rule = fault_value_rule(kind, target);
    return rule.needed ? range_text(rule.range, rule.unit) + " (" + rule.meaning + ")" : QString();
}

QJsonObject fault_json(const FaultSpec& f) {
    QJsonObject o{{"at_s", f.at_s}, {"target", qt_name(f.target)}, {"kind", qt_name(f.kind)}};
    if (fault_takes_value(f.kind, f.target)) o["value"] = f.value;
    if (std::isfinite(f.until_s)) o["until_s"] = f.until_s;
    return o;
}

void read_rig(ObjectReader& top, RunConfig& c, const QString& base_dir) {
    if (top.has(u"disturbance"_s)) {
        const QJsonObject object = top.object(u"disturbance"_s);
        ObjectReader r(object, "disturbance", top.errors());
        if (r.has(u"torque"_s)) {
            c.disturbance.torque_on = true;
            c.disturbance.torque.shape.amplitude = 0.0;
            c.disturbance.torque = read_wave(r, "torque", c.disturbance.torque,
                                             {"_Nm", "N·m", 1.0, kTorqueRange}, base_dir);
        }
        if (r.has(u"payload"_s)) {
            c.disturbance.payload_on = true;
            c.disturbance.payload.shape.amplitude = 0.0;
            c.disturbance.payload = read_wave(r, "payload", c.disturbance.payload,
                                              {"_kg", "kg", 1.0, kPayloadRange}, base_dir);
        }
        if (r.has(u"supply_pressure"_s)) {
            c.disturbance.supply_on = true;
            WaveConfig& w = c.disturbance.supply;
            w.shape.kind = WaveKind::Step;
            w.shape.initial = c.plant.p_s;  // a step from the parameter p_s unless told
            const int errors_before = top.errors().lines().size();
            // A step's amplitude is a change (it may be negative); a CSV's values are the
            // supply itself, an absolute pressure.
            w = read_wave(r, "supply_pressure", w,
                          {"_Pa", "Pa", 1.0, kPressureChangeRange, kPressureRange}, base_dir);
            const bool read_ok = top.errors().lines().size() == errors_before;
            if (read_ok && w.shape.kind != WaveKind::Step && w.shape.kind != WaveKind::Table) {
                top.errors().add(
                    "disturbance.supply_pressure.type",
                    "\"" + qt_name(w.shape.kind) + "\" is not one of: " + kSupplyKinds.join(", "));
            } else if (read_ok && w.shape.kind == WaveKind::Step) {
                for (double p : {w.shape.initial, w.shape.initial + w.shape.amplitude}) {
                    if (!kPressureRange.contains(p))
                        top.errors().add(
                            "disturbance.supply_pressure",
                            "the supply would be " + number_text(p) +
                                " Pa, outside [0, 1e+08] Pa (initial_Pa + amplitude_Pa)");
                }
            }
        }
        r.finish("the disturbances (allowed: torque, supply_pressure, payload)");
    }
    if (top.has(u"faults"_s)) {
        const QJsonArray list = top.array(u"faults"_s);
        if (list.size() > static_cast<int>(kMaxFaults)) {
            top.errors().add(
                "faults",
                QString("%1 faults; at most %2 are allowed").arg(list.size()).arg(kMaxFaults));
        } else {
            for (int i = 0; i < list.size(); ++i)
                read_fault(list[i], QString("faults[%1]").arg(i), c.plant_model, top.errors(),
                           c.faults);
        }
    }
    c.faults_seed = static_cast<unsigned long long>(
        top.integer(u"faults_seed"_s, static_cast<int>(c.faults_seed), kFaultsSeedRange));
    read_safety(top, c.plant_model, c.safety);
}

void write_rig(const RunConfig& c, QJsonObject& top) {
    QJsonObject disturbance;
    if (c.disturbance.torque_on)
        disturbance["torque"] = wave_json(c.disturbance.torque, "_Nm", 1.0);
    if (c.disturbance.supply_on)
        disturbance["supply_pressure"] = wave_json(c.disturbance.supply, "_Pa", 1.0);
    if (c.disturbance.payload_on)
        disturbance["payload"] = wave_json(c.disturbance.payload, "_kg", 1.0);
    if (!disturbance.isEmpty()) top["disturbance"] = disturbance;
    if (c.faults.count) {
        QJsonArray list;
        for (std::size_t i = 0; i < c.faults.count; ++i) list.append(fault_json(c.faults.items[i]));
        top["faults"] = list;
        top["faults_seed"] = static_cast<double>(c.faults_seed);
    }
    if (c.safety.enabled) {
        const SafetyLimits& s = c.safety;
        QJsonObject o{{"reaction", qt_name(s.reaction)}, {"arm_after_s", s.arm_after_s}};
        auto put = [&o](const char* key, double value, double scale) {
            if (!std::isnan(value)) o[key] = value * scale;
        };
        put("theta_margin_deg", s.theta_margin_rad, 1.0 / kRadPerDeg);
        put("max_speed_rad_s", s.max_speed_rad_s, 1.0);
        put("max_error_deg", s.max_error_rad, 1.0 / kRadPerDeg);
        put("pressure_min_Pa", s.pressure_min_pa, 1.0);
        put("pressure_max_Pa", s.pressure_max_pa, 1.0);
        top["safety"] = o;
    }
}

}  // namespace hil::app
