#include "config_sensing.h"

#include <QJsonArray>
#include <cmath>

#include "daq_setup.h"
#include "json_reader.h"

using namespace Qt::StringLiterals;  // u"key"_s: keys without a conversion per read

namespace hil::app {

namespace {

// SI unit of a sensor / state name (state names are sensor names), for messages.
QString unit_of(const QString& name) {
    return qt_text(si_unit(*sensor_from_name(name.toStdString())));
}

QStringList channel_names(const RunConfig& c) {
    QStringList names;
    for (int i = 0; i < kSensorCount; ++i) {
        const auto s = static_cast<Sensor>(i);
        if (plant_has_sensor(c.plant_model, s)) names.append(qt_text(to_string(s)));
    }
    return names;
}

std::size_t index_of(const QString& sensor_name) {
    return static_cast<std::size_t>(*sensor_from_name(sensor_name.toStdString()));
}

}  // namespace

std::array<double, 6> default_process_noise(PlantKind plant) {
    return plant == PlantKind::Reduced ? kReducedProcessNoise : ObserverConfig{}.process_noise;
}

void read_filters(const QJsonObject& filters, ConfigErrors& errors, RunConfig& c) {
    const QStringList channels = channel_names(c);
    const double nyquist = 0.5 / c.control_period_s;
    ObjectReader top(filters, "controller.filters", errors);
    for (const QString& channel : channels) {
        if (!top.has(channel)) continue;
        const QJsonObject spec = top.object(channel);
        ObjectReader r(spec, top.path_of(channel), errors);
        FilterConfig& f = c.filters[index_of(channel)];
        f.kind = r.choice(u"type"_s, LowPassKind::None);
        if (f.kind != LowPassKind::None) {
            if (!r.has(u"cutoff_hz"_s)) {
                errors.add(r.path_of("cutoff_hz"), "a " + qt_name(f.kind) +
                                                       " filter needs its cutoff in Hz, in (0, " +
                                                       number_text(nyquist) + ")");
            }
            const double cutoff = r.number(u"cutoff_hz"_s, 0.0, kCutoffRange, "Hz");
            if (r.has(u"cutoff_hz"_s) && cutoff <= 0.0) {
                errors.add(r.path_of("cutoff_hz"), "value " + number_text(cutoff) +
                                                       " Hz is not above 0; allowed (0, " +
                                                       number_text(nyquist) + ") Hz");
            } else if (r.has(u"cutoff_hz"_s) && cutoff >= nyquist) {
                errors.add(r.path_of("cutoff_hz"),
                           "value " + number_text(cutoff) +
                               " Hz is not below the Nyquist frequency " + number_text(nyquist) +
                               " Hz (1/(2T) at T = " + number_text(c.control_period_s) +
                               " s); allowed (0, " + number_text(nyquist) + ") Hz");
            }
            f.cutoff_hz = cutoff;
        }
        r.finish("a filter");
    }
    top.finish("the filters of a " +
               QString(c.plant_model == PlantKind::Reduced ? "reduced" : "two_chamber") +
               " plant's sensor channels");
}

void read_observer(const QJsonObject& observer, ConfigErrors& errors, RunConfig& c) {
    ObjectReader r(observer, "observer", errors);
    ObserverConfig& o = c.observer;
    o.kind = r.choice(u"type"_s, ObserverKind::None);
    if (o.kind == ObserverKind::None) {
        r.finish("observer type none");
        return;
    }
    const QStringList channels = channel_names(c);
    // sensors: the channels the rig has; the DAQ wires only these.
    o.sensed.fill(false);
    if (!r.has(u"sensors"_s)) {
        for (const QString& name : channels) o.sensed[index_of(name)] = true;
    } else {
        const QJsonValue value = observer.value("sensors");
        if (!value.isArray() || value.toArray().isEmpty()) {
            errors.add("observer.sensors", "expected a non-empty array of sensor names from: " +
                                               channels.join(", ") + "; got " + describe(value));
        } else {
            const QJsonArray list = value.toArray();
            for (int i = 0; i < list.size(); ++i) {
                const QString name = list[i].toString();
                const QString path = QString("observer.sensors[%1]").arg(i);
                if (!list[i].isString() || !channels.contains(name)) {
                    errors.add(path, describe(list[i]) + " is not a sensor of a " +
                                         (c.plant_model == PlantKind::Reduced ? "reduced"
                                                                              : "two_chamber") +
                                         " plant (known: " + channels.join(", ") + ")");
                } else if (o.sensed[index_of(name)]) {
                    errors.add(path, "\"" + name + "\" is listed twice");
                } else {
                    o.sensed[index_of(name)] = true;
                }
            }
        }
    }
    // process_noise: per state, σ over one control period.
    {
        const QJsonObject noise = r.object(u"process_noise"_s);
        ObjectReader q(noise, "observer.process_noise", errors);
        const std::unique_ptr<PlantModel> model = make_plant(c.plant_model, c.plant);
        const auto names = model->state_names();
        const std::array<double, 6> defaults = default_process_noise(c.plant_model);
        for (std::size_t i = 0; i < names.size(); ++i) {
            const QString name = QString::fromUtf8(names[i].data(), names[i].size());
            o.process_noise[i] =
                q.number(name, defaults[i], kNoiseSigmaRange, unit_of(name) + " per period (σ)");
        }
        q.finish("the observer's process noise (one σ per state)");
    }
    // measurement_noise: per sensed channel, σ; default the DAQ channel's (check_observer).
    {
        const QJsonObject noise = r.object(u"measurement_noise"_s);
        ObjectReader m(noise, "observer.measurement_noise", errors);
        for (const QString& name : channels) {
            if (!o.sensed[index_of(name)]) continue;
            o.measurement_noise[index_of(name)] =
                m.number(name, o.measurement_noise[index_of(name)], kNoiseSigmaRange,
                         unit_of(name) + " (σ)");
        }
        m.finish("the observer's measurement noise (one σ per sensor in observer.sensors)");
    }
    o.substeps = r.integer(u"substeps"_s, o.substeps, kObserverSubstepsRange);
    r.finish("an ekf observer");
}

void check_observer(ConfigErrors& errors, RunConfig& c) {
    if (c.observer.kind == ObserverKind::None) return;
    c.observer.default_measurement_noise = daq_measurement_noise(c);
    const EkfObserver ekf(c.plant_model, controller_model(c), c.control_period_s, [&] {
        ObserverConfig o = c.observer;
        o.measurement_noise = o.default_measurement_noise;
        return o;
    }());
    const int rank = ekf.observable_rank();
    if (rank < ekf.dimension()) {
        QStringList sensed;
        for (int i = 0; i < kSensorCount; ++i)
            if (c.observer.sensed[static_cast<std::size_t>(i)])
                sensed.append(QString::fromUtf8(to_string(static_cast<Sensor>(i)).data()));
        errors.add("observer.sensors",
                   "[" + sensed.join(", ") + "] are too few sensors for the " +
                       (c.plant_model == PlantKind::Reduced ? "reduced" : "two_chamber") +
                       " model: at rest its linearisation is observable in only " +
                       QString::number(rank) + " of its " + QString::number(ekf.dimension()) +
                       " states (e.g. θ, p1, p2, x_v suffice for two_chamber)");
    }
}

QJsonObject filters_json(const RunConfig& c) {
    QJsonObject out;
    for (int i = 0; i < kSensorCount; ++i) {
        const FilterConfig& f = c.filters[static_cast<std::size_t>(i)];
        if (f.kind == LowPassKind::None) continue;
        out[QString::fromUtf8(to_string(static_cast<Sensor>(i)).data())] =
            QJsonObject{{"type", qt_name(f.kind)}, {"cutoff_hz", f.cutoff_hz}};
    }
    return out;
}

QJsonObject observer_json(const RunConfig& c) {
    const ObserverConfig& o = c.observer;
    if (o.kind == ObserverKind::None) return {};
    QJsonArray sensors;
    QJsonObject measurement;
    for (int i = 0; i < kSensorCount; ++i) {
        if (!o.sensed[static_cast<std::size_t>(i)]) continue;
        const QString name = QString::fromUtf8(to_string(static_cast<Sensor>(i)).data());
        sensors.append(name);
        if (std::isfinite(o.measurement_noise[static_cast<std::size_t>(i)]))
            measurement[name] = o.measurement_noise[static_cast<std::size_t>(i)];
    }
    QJsonObject process;
    const std::unique_ptr<PlantModel> model = make_plant(c.plant_model, c.plant);
    const auto names = model->state_names();
    for (std::size_t i = 0; i < names.size(); ++i)
        process[QString::fromUtf8(names[i].data(), names[i].size())] = o.process_noise[i];
    return QJsonObject{{"type", qt_name(o.kind)},
                       {"sensors", sensors},
                       {"process_noise", process},
                       {"measurement_noise", measurement},
                       {"substeps", o.substeps}};
}

}  // namespace hil::app
