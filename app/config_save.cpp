// RunConfig → JSON: the inverse of parse_config, so a saved config reads back the same run.
#include <QJsonDocument>

#include "config_adaptation.h"
#include "config_comedi.h"
#include "config_fmu.h"
#include "config_json.h"
#include "config_replay.h"
#include "config_sensing.h"
#include "config_wave.h"
#include "core/units.h"
#include "exit_status.h"
#include "json_reader.h"
#include "output_file.h"

namespace hil::app {

namespace {

QJsonObject daq_json(const DaqConfig& d) {
    QJsonObject o{{"backend", qt_name(d.backend)}};
    if (d.csv_measured) o["csv_values"] = "measured";
    if (d.backend == daq::Backend::Ideal) return o;
    if (d.backend == daq::Backend::Comedi) {
        o["comedi"] = comedi_json(d.comedi);
        return o;
    }
    o["profile"] = QString::fromStdString(d.profile);
    o["ai_noise_V"] = d.ai_noise_v;
    o["ao_noise_V"] = d.ao_noise_v;
    o["ai_delay_periods"] = d.ai_delay_periods;
    o["ao_delay_periods"] = d.ao_delay_periods;
    o["seed"] = static_cast<double>(d.seed);
    if (d.backend == daq::Backend::Udp) {
        o["bind_address"] = QString::fromStdString(d.bind_address);
        o["peer_address"] = QString::fromStdString(d.peer_address);
        if (!d.key_file.empty()) o["key_file"] = QString::fromStdString(d.key_file);
        o["plant_port"] = d.plant_port;
        o["controller_port"] = d.controller_port;
        o["watchdog_periods"] = d.watchdog_periods;
        o["hold_periods"] = d.hold_periods;
        o["decay_s"] = d.decay_s;
    }
    return o;
}

}  // namespace

QJsonObject wave_json(const WaveConfig& config, const QString& suffix, double scale) {
    const WaveShape& w = config.shape;
    QJsonObject o{{"type", qt_name(w.kind)}};
    switch (w.kind) {
        case WaveKind::Sine:
            o["amplitude" + suffix] = w.amplitude * scale;
            o["frequency_hz"] = w.frequency_hz;
            o["phase_deg"] = w.phase_rad * kDegPerRad;
            o["offset" + suffix] = w.offset * scale;
            break;
        case WaveKind::Step:
            o["amplitude" + suffix] = w.amplitude * scale;
            o["step_time_s"] = w.step_time_s;
            o["initial" + suffix] = w.initial * scale;
            break;
        case WaveKind::Square:
            o["amplitude" + suffix] = w.amplitude * scale;
            o["frequency_hz"] = w.frequency_hz;
            o["offset" + suffix] = w.offset * scale;
            break;
        case WaveKind::Chirp:
            o["amplitude" + suffix] = w.amplitude * scale;
            o["f0_hz"] = w.f0_hz;
            o["f1_hz"] = w.f1_hz;
            o["sweep_duration_s"] = w.sweep_duration_s;
            break;
        case WaveKind::Table:
            o["file"] = QString::fromStdString(config.table_file);
            break;
    }
    return o;
}

QJsonObject config_to_json(const RunConfig& c) {
    QJsonObject parameters;
    for (const ParameterInfo& info : parameter_table()) {
        parameters[QString::fromUtf8(info.key.data(), info.key.size())] = c.plant.*info.member;
    }
    QJsonObject controller{{"type", qt_name(c.controller)}};
    const ControllerInfo& info = controller_info(c.controller);
    if (!info.gains.empty()) {
        QJsonObject gains;
        const GainValues values = c.gains.get(c.controller);
        for (const GainInfo& gain : info.gains) gains[qt_text(gain.key)] = values[gain.member];
        controller["gains"] = gains;
    }
    if (info.uses_stimulus) controller["stimulus"] = wave_json(c.stimulus, "_A", 1.0);
    if (info.uses_replay) controller["replay"] = replay_json(c.replay);
    if (info.uses_adaptation) controller["adaptation"] = adaptation_json(c.adaptation);
    if (info.uses_derivatives && c.derivatives.kind != DerivativeKind::BackwardDifference) {
        controller["derivatives"] = qt_name(c.derivatives.kind);  // only when not the default
        controller["command_filter"] =
            QJsonObject{{"omega_rad_s", c.derivatives.command_filter.omega_rad_s},
                        {"zeta", c.derivatives.command_filter.zeta},
                        {"compensation", c.derivatives.command_filter.compensation}};
    }
    if (info.uses_model) {
        QJsonObject overrides;
        for (const auto& [key, value] : c.controller_model_overrides)
            overrides[QString::fromStdString(key)] = value;
        controller["model_overrides"] = overrides;
    }
    QJsonObject simulation{{"control_period_s", c.control_period_s},
                           {"substeps", c.integrator.substeps},
                           {"integrator", qt_name(c.integrator.kind)},
                           {"tolerance", c.integrator.tolerance},
                           {"duration_s", c.duration_s},
                           {"t_ss_s", c.t_ss_s}};
    if (!c.check_time_step) simulation.insert("check_time_step", false);  // only when off
    if (const QJsonObject filters = filters_json(c); !filters.isEmpty())
        controller["filters"] = filters;
    QJsonObject top{
        {"description", QString::fromStdString(c.description)},
        {"plant", c.plant_fmu
                      ? QJsonObject{{"model", "fmu"},
                                    {"fmu", plant_fmu_json(*c.plant_fmu)},
                                    {"parameters", parameters}}
                      : QJsonObject{{"model", qt_name(c.plant_model)}, {"parameters", parameters}}},
        {"controller", controller},
        {"reference", wave_json(c.reference, "_deg", kDegPerRad)},
        {"daq", daq_json(c.daq)},
        {"realtime", QJsonObject{{"priority", c.realtime.priority}, {"cpu", c.realtime.cpu}}},
        {"simulation", simulation},
    };
    if (const QJsonObject observer = observer_json(c); !observer.isEmpty())
        top["observer"] = observer;
    write_rig(c, top);
    return top;
}

bool save_config(const RunConfig& config, const QString& path, QString* error, int* status) {
    const int written = write_whole_file(
        path, QJsonDocument(config_to_json(config)).toJson(QJsonDocument::Indented), error);
    if (status) *status = written;
    return written == kExitOk;
}

}  // namespace hil::app
