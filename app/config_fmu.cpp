#include "config_fmu.h"

#include <QDir>
#include <QJsonArray>
#include <stdexcept>

#include "core/controllers/controller_info.h"
#include "fmi/fmu_plant.h"
#include "json_reader.h"

namespace hil::app {

namespace {

using namespace Qt::StringLiterals;

// A map of joint signal names to the FMU's names; unknown joint names are the factory's to
// refuse (it knows the list and says it).
std::vector<std::pair<std::string, std::string>> read_names(ObjectReader& fmu, const char* key) {
    const QJsonObject object = fmu.object(QString::fromLatin1(key));
    ObjectReader r(object, fmu.path_of(key), fmu.errors());
    std::vector<std::pair<std::string, std::string>> out;
    for (const QString& joint : r.keys()) {
        const QString name = r.string(joint, {});
        if (!name.isEmpty())
            out.emplace_back(joint.toStdString(), name.toStdString());
        else if (r.peek(joint).isString())
            fmu.errors().add(r.path_of(joint), "an empty name: give the FMU's variable");
    }
    r.finish();
    return out;
}

// Whether `names` (plant.fmu.inputs or .outputs) maps the joint's `signal`.
bool maps(const std::vector<std::pair<std::string, std::string>>& names, const char* signal) {
    for (const auto& [joint, name] : names)
        if (joint == signal) return true;
    return false;
}
bool given(const fmi::FmuSpec& spec, const char* output) { return maps(spec.outputs, output); }

// What the controller or the observer reads that the FMU does not give, or "".
QString missing_channel(const RunConfig& c) {
    const fmi::FmuSpec& s = *c.plant_fmu;
    const bool p_L = given(s, "p_L_Pa") || (given(s, "p1_Pa") && given(s, "p2_Pa"));
    if (c.observer.kind != ObserverKind::None) {
        for (int i = 0; i < kSensorCount; ++i) {
            const Sensor sensor = static_cast<Sensor>(i);
            if (!c.observer.sensed[std::size_t(i)]) continue;
            const char* output = fmi::fmu_outputs()[std::size_t(i)].name;  // Sensor's order
            const bool ok = sensor == Sensor::p_L ? p_L : given(s, output);
            if (!ok) return QString("the observer senses ") + output;
        }
        return {};
    }
    const ControllerInfo& info = controller_info(c.controller);
    if (info.reads == ControllerReads::nothing) return {};
    if (info.reads == ControllerReads::theta) return {};  // theta_rad is required anyway
    for (const char* needed : {"theta_dot_rad_s", "x_v_m", "x_v_dot_m_s"})
        if (!given(s, needed))
            return "the " + QString::fromUtf8(info.label.data(), info.label.size()) +
                   " controller reads " + needed;
    if (!p_L)
        return "the " + QString::fromUtf8(info.label.data(), info.label.size()) +
               " controller reads p_L_Pa (or p1_Pa and p2_Pa)";
    return {};
}

// The rig's parts that act inside the native model cannot reach a foreign FMU: said per key.
void check_rig_reaches(const RunConfig& c, ConfigErrors& errors) {
    const fmi::FmuSpec& s = *c.plant_fmu;
    const bool supply = maps(s.inputs, "p_s_Pa");
    for (std::size_t i = 0; i < c.faults.count; ++i) {
        const FaultKind kind = c.faults.items[i].kind;
        const QString key = QString("faults[%1].kind").arg(i);
        if (kind == FaultKind::StuckSpool || kind == FaultKind::Blockage)
            errors.add(key, QString("a %1 fault acts on the native model's valve; an FMU plant is "
                                    "its own valve (sensor, command and supply faults apply)")
                                .arg(qt_name(kind)));
        else if (kind == FaultKind::Loss && !supply)
            errors.add(key,
                       "a loss of supply needs the FMU's supply input: map "
                       "plant.fmu.inputs.p_s_Pa");
    }
    if (c.disturbance.supply_on && !supply)
        errors.add("disturbance.supply",
                   "the FMU plant takes no supply: map plant.fmu.inputs.p_s_Pa");
    if (c.disturbance.torque_on && !maps(s.inputs, "tau_ext_Nm"))
        errors.add("disturbance.torque",
                   "the FMU plant takes no external torque: map plant.fmu.inputs.tau_ext_Nm");
    if (c.disturbance.payload_on)
        errors.add("disturbance.payload",
                   "a payload changes the native model's inertia; an FMU plant's mass is its own "
                   "(set it through plant.fmu.parameters)");
}

QJsonObject names_json(const std::vector<std::pair<std::string, std::string>>& names) {
    QJsonObject o;
    for (const auto& [joint, name] : names)
        o[QString::fromStdString(joint)] = QString::fromStdString(name);
    return o;
}

}  // namespace

void read_plant_fmu(ObjectReader& plant, RunConfig& c, const QString& base_dir) {
    const QJsonObject object = plant.object(u"fmu"_s);
    ObjectReader r(object, plant.path_of("fmu"), plant.errors());
    fmi::FmuSpec spec;
    const QString path = r.string(u"path"_s, {});
    if (path.isEmpty())
        plant.errors().add(r.path_of("path"),
                           "plant.model \"fmu\" needs the FMU's file: plant.fmu.path");
    spec.path = path.isEmpty() ? std::string() : QDir(base_dir).filePath(path).toStdString();
    spec.instance = r.string(u"instance"_s, u"rig"_s).toStdString();
    if (r.has(u"step_s"_s) && !r.peek(u"step_s"_s).isNull())  // null: the control period
        spec.step_s = r.number(u"step_s"_s, 0.0, kControlPeriodRange, "s");
    spec.inputs = read_names(r, "inputs");
    spec.outputs = read_names(r, "outputs");
    const QJsonObject parameters = r.object(u"parameters"_s);
    ObjectReader p(parameters, r.path_of("parameters"), plant.errors());
    for (const QString& name : p.keys())
        spec.parameters.emplace_back(name.toStdString(), p.number(name, 0.0, {-1e300, 1e300}, {}));
    p.finish();
    r.finish();
    c.plant_model =
        given(spec, "p1_Pa") && given(spec, "p2_Pa") ? PlantKind::TwoChamber : PlantKind::Reduced;
    c.plant_fmu = std::move(spec);
}

void attach_plant_fmu(RunConfig& c, ConfigErrors& errors) {
    if (!c.plant_fmu || c.plant_fmu->path.empty()) return;
    check_rig_reaches(c, errors);
    if (!errors.empty()) return;
    try {
        auto plant = std::make_shared<fmi::FmuPlantFactory>(*c.plant_fmu, c.control_period_s,
                                                            derive(c.plant).alpha);
        // One instance made and initialised now, so an FMU that cannot be (fmi2Instantiate
        // returning NULL, a parameter it refuses) is bad input, not a run that fails to start.
        plant->instantiate();
        c.external_plant = std::move(plant);
    } catch (const std::runtime_error& e) {
        const QString what = QString::fromStdString(e.what());
        // The factory names the key when it is the mapping's fault, the file otherwise.
        errors.add(what.startsWith("plant.fmu.") ? what.section(':', 0, 0) : "plant.fmu.path",
                   what.startsWith("plant.fmu.") ? what.section(':', 1).trimmed() : what);
        return;
    }
    if (const QString missing = missing_channel(c); !missing.isEmpty())
        errors.add("plant.fmu.outputs",
                   missing +
                       ", which this FMU plant does not give: map it in plant.fmu.outputs "
                       "or choose a controller that does not need it");
}

QJsonObject plant_fmu_json(const fmi::FmuSpec& spec) {
    QJsonObject parameters;
    for (const auto& [name, value] : spec.parameters)
        parameters[QString::fromStdString(name)] = value;
    QJsonObject o{{"path", QString::fromStdString(spec.path)},
                  {"instance", QString::fromStdString(spec.instance)},
                  {"inputs", names_json(spec.inputs)},
                  {"outputs", names_json(spec.outputs)},
                  {"parameters", parameters}};
    o["step_s"] = spec.step_s > 0.0 ? QJsonValue(spec.step_s) : QJsonValue();
    return o;
}

}  // namespace hil::app
