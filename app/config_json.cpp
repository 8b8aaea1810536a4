#include "config_json.h"

#include <arpa/inet.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QSaveFile>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <optional>

#include "config_adaptation.h"
#include "config_comedi.h"
#include "config_fmu.h"
#include "config_overrides.h"
#include "config_replay.h"
#include "config_sensing.h"
#include "config_wave.h"
#include "core/format.h"
#include "core/time_step_check.h"
#include "core/units.h"
#include "daq/backend.h"
#include "daq/card_profile.h"
#include "daq/channel_map.h"
#include "daq_setup.h"
#include "input_file.h"
#include "json_reader.h"
#include "json_strict.h"
#include "rt_worker/usable_cpus.h"
#include "trajectory_file.h"

using namespace Qt::StringLiterals;  // u"key"_s: keys without a conversion per read

namespace hil::app {

namespace {

// A table row's key and unit as Qt strings, made once: a sweep's check reads millions of
// configs, and converting the names each time was a tenth of its time.
struct KeyTexts {
    QString key, unit;
};

const std::vector<KeyTexts>& parameter_texts() {
    static const std::vector<KeyTexts> texts = [] {
        std::vector<KeyTexts> out;
        for (const ParameterInfo& info : parameter_table())
            out.push_back({qt_text(info.key), qt_text(info.unit)});
        return out;
    }();
    return texts;
}

const KeyTexts& gain_texts(const GainInfo& gain) {
    static const std::map<const GainInfo*, KeyTexts> texts = [] {
        std::map<const GainInfo*, KeyTexts> out;
        for (const ControllerInfo& row : controller_table())
            for (const GainInfo& g : row.gains) out[&g] = {qt_text(g.key), qt_text(g.unit)};
        return out;
    }();
    return texts.at(&gain);
}

void read_parameters(ObjectReader& parent, const QString& key, PlantParameters& p) {
    const QJsonObject object = parent.object(key);
    ObjectReader reader(object, parent.path_of(key), parent.errors());
    const std::vector<KeyTexts>& texts = parameter_texts();
    std::size_t row = 0;
    for (const ParameterInfo& info : parameter_table()) {
        const KeyTexts& t = texts[row++];
        p.*info.member = reader.number(t.key, p.*info.member, {info.min, info.max}, t.unit);
    }
    reader.finish("the plant parameters");
}

void read_overrides(ObjectReader& parent, const QString& key, RunConfig& config) {
    const QJsonObject object = parent.object(key);
    ObjectReader reader(object, parent.path_of(key), parent.errors());
    const PlantParameters& scratch = config.plant;
    const std::vector<KeyTexts>& texts = parameter_texts();
    std::size_t row = 0;
    for (const ParameterInfo& info : parameter_table()) {
        const KeyTexts& t = texts[row++];
        if (!reader.has(t.key)) continue;
        const double value =
            reader.number(t.key, scratch.*info.member, {info.min, info.max}, t.unit);
        config.controller_model_overrides.emplace_back(std::string(info.key), value);
    }
    reader.finish("the controller model");
}

// daq.bind_address and daq.peer_address, each an IPv4 address; daq.address sets both (the
// loopback presets).
void read_addresses(ObjectReader& r, DaqConfig& d) {
    const bool shorthand = r.has(u"address"_s);
    if (shorthand && (r.has(u"bind_address"_s) || r.has(u"peer_address"_s))) {
        r.errors().add(r.path_of("address"),
                       "sets both daq.bind_address and daq.peer_address; give either daq.address "
                       "or those two");
        return;
    }
    auto address = [&](const QString& key, const std::string& fallback) {
        const QString text = r.string(key, QString::fromStdString(fallback));
        in_addr parsed{};
        if (::inet_pton(AF_INET, text.toUtf8().constData(), &parsed) != 1) {
            r.errors().add(r.path_of(key), "\"" + text +
                                               "\" is not an IPv4 address in dotted form; "
                                               "allowed: e.g. 127.0.0.1, 10.77.0.2");
        }
        return text.toStdString();
    };
    if (shorthand) {
        d.bind_address = d.peer_address = address("address", d.bind_address);
        return;
    }
    d.bind_address = address("bind_address", d.bind_address);
    d.peer_address = address("peer_address", d.peer_address);
}

void read_daq(ObjectReader& parent, DaqConfig& d) {
    const QJsonObject daq = parent.object(u"daq"_s);
    ObjectReader r(daq, "daq", parent.errors());
    d.backend = r.choice(u"backend"_s, daq::Backend::Ideal);
    d.csv_measured = r.choice(u"csv_values"_s, d.csv_measured ? u"measured"_s : u"truth"_s,
                              {u"truth"_s, u"measured"_s}) == u"measured"_s;
    if (d.backend == daq::Backend::Comedi) {
        read_comedi(r, d.comedi);
        r.finish("the comedi DAQ backend");
        return;
    }
    if (d.backend != daq::Backend::Ideal) {
        d.profile = r.string(u"profile"_s, QString::fromStdString(d.profile)).toStdString();
        try {
            daq::parse_card_set(d.profile);
        } catch (const std::invalid_argument& error) {
            parent.errors().add(r.path_of("profile"),
                                "\"" + QString::fromStdString(d.profile) + "\": " + error.what());
        }
        d.ai_noise_v = r.number(u"ai_noise_V"_s, d.ai_noise_v, kNoiseRange, "V");
        d.ao_noise_v = r.number(u"ao_noise_V"_s, d.ao_noise_v, kNoiseRange, "V");
        d.ai_delay_periods =
            r.integer(u"ai_delay_periods"_s, d.ai_delay_periods, kDelayPeriodsRange);
        d.ao_delay_periods =
            r.integer(u"ao_delay_periods"_s, d.ao_delay_periods, kDelayPeriodsRange);
        d.seed = static_cast<unsigned long long>(r.integer(u"seed"_s, 1, {0, 2147483647.0}));
    }
    if (d.backend == daq::Backend::Udp) {
        read_addresses(r, d);
        d.key_file = r.string(u"key_file"_s, QString::fromStdString(d.key_file)).toStdString();
        d.plant_port = r.integer(u"plant_port"_s, d.plant_port, kPortRange);
        d.controller_port = r.integer(u"controller_port"_s, d.controller_port, kPortRange);
        d.watchdog_periods = r.integer(u"watchdog_periods"_s, d.watchdog_periods, kWatchdogRange);
        d.hold_periods = r.integer(u"hold_periods"_s, d.hold_periods, {1, 100000});
        d.decay_s = r.number(u"decay_s"_s, d.decay_s, {1e-4, 10.0}, "s");
        if (d.hold_periods > d.watchdog_periods) {
            parent.errors().add(r.path_of("hold_periods"),
                                QString("%1 is more than daq.watchdog_periods (%2); allowed: "
                                        "[1, daq.watchdog_periods]")
                                    .arg(d.hold_periods)
                                    .arg(d.watchdog_periods));
        }
    }
    r.finish("the " + qt_name(d.backend) + " DAQ backend");
}

}  // namespace

WaveConfig read_wave(ObjectReader& parent, const QString& key, const WaveConfig& fallback,
                     const WaveUnits& units, const QString& base_dir) {
    WaveConfig out = fallback;
    WaveShape& w = out.shape;
    const QJsonObject object = parent.object(key);
    ObjectReader r(object, parent.path_of(key), parent.errors());
    w.kind = r.choice(u"type"_s, w.kind);
    const QString type = qt_name(w.kind);
    const Range offset_range{-units.amplitude.max, units.amplitude.max};
    auto value = [&](const QString& name, double current, Range range) {
        return r.number(name + units.suffix, current / units.scale, range, units.unit) *
               units.scale;
    };
    switch (w.kind) {
        case WaveKind::Sine:
            w.amplitude = value("amplitude", w.amplitude, units.amplitude);
            w.frequency_hz = r.number(u"frequency_hz"_s, w.frequency_hz, kFrequencyRange, "Hz");
            w.phase_rad =
                r.number(u"phase_deg"_s, w.phase_rad / kRadPerDeg, {-360, 360}, "deg") * kRadPerDeg;
            w.offset = value("offset", w.offset, offset_range);
            break;
        case WaveKind::Step:
            w.amplitude = value("amplitude", w.amplitude, units.amplitude);
            w.step_time_s =
                r.number(u"step_time_s"_s, w.step_time_s, {0.0, kDurationRange.max}, "s");
            w.initial = value("initial", w.initial, offset_range);
            break;
        case WaveKind::Square:
            w.amplitude = value("amplitude", w.amplitude, units.amplitude);
            w.frequency_hz = r.number(u"frequency_hz"_s, w.frequency_hz, kFrequencyRange, "Hz");
            w.offset = value("offset", w.offset, offset_range);
            break;
        case WaveKind::Chirp:
            w.amplitude = value("amplitude", w.amplitude, units.amplitude);
            w.f0_hz = r.number(u"f0_hz"_s, w.f0_hz, kFrequencyRange, "Hz");
            w.f1_hz = r.number(u"f1_hz"_s, w.f1_hz, kFrequencyRange, "Hz");
            w.sweep_duration_s =
                r.number(u"sweep_duration_s"_s, w.sweep_duration_s, kSweepDurationRange, "s");
            break;
        case WaveKind::Table: {
            const QString file = r.string(u"file"_s, QString::fromStdString(out.table_file));
            if (file.isEmpty()) {
                parent.errors().add(
                    r.path_of("file"),
                    "a csv reference needs \"file\": the path of a CSV of (t_s, theta_deg)");
                break;
            }
            const QString resolved = QDir(base_dir).filePath(file);
            QString error;
            const Range values =
                units.values.value_or(Range{-units.amplitude.max, units.amplitude.max});
            const TrajectoryUnits file_units{
                units.scale, units.unit, {values.min * units.scale, values.max * units.scale}};
            if (!load_trajectory(resolved, file_units, out.table, &error)) {
                parent.errors().add(r.path_of("file"), error);
            }
            out.table_file = file.toStdString();
            break;
        }
    }
    r.finish("a " + type + " waveform");
    return out;
}

namespace {

// The lowest and highest value a waveform takes (a table: its samples; the spline between them
// is not searched), and the key that sets the extreme.
struct WaveBounds {
    double low, high;
    QString key;
};
WaveBounds wave_bounds(const WaveConfig& wave) {
    const WaveShape& w = wave.shape;
    switch (w.kind) {
        case WaveKind::Sine:
        case WaveKind::Square:
            return {w.offset - w.amplitude, w.offset + w.amplitude, "amplitude_deg"};
        case WaveKind::Step:
            return {std::min(w.initial, w.initial + w.amplitude),
                    std::max(w.initial, w.initial + w.amplitude), "amplitude_deg"};
        case WaveKind::Chirp:
            return {-w.amplitude, w.amplitude, "amplitude_deg"};
        case WaveKind::Table:
            break;
    }
    const auto [low, high] = std::minmax_element(wave.table.value.begin(), wave.table.value.end());
    if (low == wave.table.value.end()) return {0.0, 0.0, "file"};
    return {*low, *high, "file"};
}

// controller.command_filter (ω_n, ζ, compensation), read once T is known: a filter faster than the
// Nyquist frequency π/T cannot filter anything sampled at T. Only with controller.derivatives =
// "command_filter".
void read_command_filter(const std::optional<QJsonObject>& filter, ConfigErrors& errors,
                         RunConfig& c) {
    const QString path = "controller.command_filter";
    DerivativeOptions& d = c.derivatives;
    if (filter && d.kind != DerivativeKind::CommandFilter) {
        errors.add(path, "applies to controller.derivatives \"command_filter\" only (it is \"" +
                             qt_name(d.kind) + "\")");
        return;
    }
    if (d.kind != DerivativeKind::CommandFilter) return;
    CommandFilterConfig& cf = d.command_filter;
    const double nyquist = kPi / c.control_period_s;
    const Range omega_range{kCommandFilterOmegaRange.min, nyquist};
    const auto above = [&](double omega, const QString& what) {
        errors.add(path + ".omega_rad_s",
                   what + number_text(omega) + " rad/s is above the Nyquist frequency pi/T = " +
                       number_text(nyquist) + " rad/s (T = " + number_text(c.control_period_s) +
                       " s); allowed " + range_text(omega_range, "rad/s"));
    };
    if (filter) {
        ObjectReader f(*filter, path, errors);
        const QJsonValue omega = filter->value("omega_rad_s");
        if (omega.isDouble() && std::isfinite(omega.toDouble()) && omega.toDouble() > nyquist) {
            f.has(u"omega_rad_s"_s);
            above(omega.toDouble(), "value ");
            cf.omega_rad_s = 0.0;  // reported: not checked again below
        } else {
            cf.omega_rad_s = f.number(u"omega_rad_s"_s, cf.omega_rad_s, omega_range, "rad/s");
        }
        cf.zeta = f.number(u"zeta"_s, cf.zeta, kCommandFilterZetaRange, "");
        cf.compensation = f.boolean(u"compensation"_s, cf.compensation);
        f.finish("a command filter");
    }
    if (cf.omega_rad_s > nyquist) above(cf.omega_rad_s, "the default ");  // with a slower loop
}

// The reference must stay between the end stops: the arm cannot follow it past them.
void check_reference_reach(const RunConfig& c, ConfigErrors& errors) {
    const WaveBounds b = wave_bounds(c.reference);
    if (b.low >= c.plant.theta_min && b.high <= c.plant.theta_max) return;
    const auto deg = [](double rad) { return QString::number(rad / kRadPerDeg, 'g', 6); };
    const bool low = b.low < c.plant.theta_min;
    errors.add("reference." + b.key,
               QString("the reference reaches %1 deg, past the end stop %2 = %3 deg "
                       "(plant.parameters.%2 = %4 rad): keep amplitude and offset within "
                       "[%5, %6] deg")
                   .arg(deg(low ? b.low : b.high))
                   .arg(low ? "theta_min" : "theta_max")
                   .arg(deg(low ? c.plant.theta_min : c.plant.theta_max))
                   .arg(number_text(low ? c.plant.theta_min : c.plant.theta_max))
                   .arg(deg(c.plant.theta_min))
                   .arg(deg(c.plant.theta_max)));
}

// The config's sections, one function each, in the order parse_config reads them.
void read_plant_section(ObjectReader& top, ConfigErrors& errors, RunConfig& c,
                        const QString& base_dir) {
    const QJsonObject plant = top.object(u"plant"_s);
    ObjectReader r(plant, "plant", errors);
    if (r.peek(u"model"_s) == u"fmu"_s) {
        (void)r.has(u"model"_s);  // read: "fmu"
        read_plant_fmu(r, c, base_dir);
    } else {
        c.plant_model = r.choice(u"model"_s, PlantKind::TwoChamber);
    }
    read_parameters(r, "parameters", c.plant);
    r.finish();
}

// The controller: its type and gains, stimulus, model overrides and derivative option. The
// command filter and the measurement filters are returned to be read once T is known.
void read_controller_section(ObjectReader& top, ConfigErrors& errors, const QString& base_dir,
                             RunConfig& c, QJsonObject& filters,
                             std::optional<QJsonObject>& command_filter) {
    const QJsonObject controller = top.object(u"controller"_s);
    ObjectReader r(controller, "controller", errors);
    c.controller = r.choice(u"type"_s, ControllerKind::Backstepping);
    const QString type = qt_name(c.controller);
    const QJsonObject gains = r.object(u"gains"_s);
    ObjectReader g(gains, "controller.gains", errors);
    const ControllerInfo& info = controller_info(c.controller);
    GainValues& values = c.gains.edit(c.controller);
    for (const GainInfo& gain : info.gains) {
        const KeyTexts& t = gain_texts(gain);
        values[gain.member] = g.number(t.key, values[gain.member], gain.range, t.unit);
    }
    g.finish("a " + type + " controller");
    if (info.uses_stimulus) {
        c.stimulus =
            read_wave(r, "stimulus", c.stimulus, {"_A", "A", 1.0, kStimulusRange}, base_dir);
    }
    if (info.uses_replay) read_replay(r, c, base_dir);
    if (info.uses_model) read_overrides(r, "model_overrides", c);
    if (info.uses_adaptation) read_adaptation(r, c);
    if (info.uses_derivatives) {
        c.derivatives.kind = r.choice(u"derivatives"_s, c.derivatives.kind);
        if (r.has(u"command_filter"_s)) command_filter = r.object(u"command_filter"_s);
    }
    filters = r.object(u"filters"_s);  // read once T is known
    r.finish("a " + type + " controller");
}

void read_realtime_section(ObjectReader& top, ConfigErrors& errors, RunConfig& c) {
    const QJsonObject realtime = top.object(u"realtime"_s);
    ObjectReader r(realtime, "realtime", errors);
    c.realtime.priority = r.integer(u"priority"_s, c.realtime.priority, {1, 99});
    c.realtime.cpu = r.integer(u"cpu"_s, c.realtime.cpu, {-1, 1023});
    const std::vector<int> cpus = c.realtime.cpu >= 0 ? rt::usable_cpus() : std::vector<int>{};
    if (c.realtime.cpu >= 0 && std::find(cpus.begin(), cpus.end(), c.realtime.cpu) == cpus.end()) {
        errors.add("realtime.cpu",
                   QString("value %1 is not a CPU this machine lets the run use: the CPUs "
                           "there are %2 (or -1 for no affinity)")
                       .arg(c.realtime.cpu)
                       .arg(QString::fromStdString(rt::cpu_list_text(cpus))));
    }
    r.finish();
}

void read_simulation_section(ObjectReader& top, ConfigErrors& errors, RunConfig& c) {
    const QJsonObject sim = top.object(u"simulation"_s);
    ObjectReader r(sim, "simulation", errors);
    c.control_period_s =
        r.number(u"control_period_s"_s, c.control_period_s, kControlPeriodRange, "s");
    c.integrator.substeps = r.integer(u"substeps"_s, c.integrator.substeps, kSubstepRange);
    c.integrator.kind = r.choice(u"integrator"_s, IntegratorKind::Rk4);
    c.integrator.tolerance = r.number(u"tolerance"_s, c.integrator.tolerance, kToleranceRange, {});
    c.check_time_step = r.boolean(u"check_time_step"_s, c.check_time_step);
    c.duration_s = r.number(u"duration_s"_s, c.duration_s, kDurationRange, "s");
    c.t_ss_s = r.number(u"t_ss_s"_s, c.t_ss_s, {0.0, c.duration_s}, "s");
    r.finish();
}

// What holds only of the whole config: the parameters together, the reference's reach, the
// time step, the card's pressure range and channels, the observer's observability.
void check_whole_config(ConfigErrors& errors, RunConfig& c) {
    if (errors.empty()) {
        for (const ParameterProblem& problem : validate(c.plant)) {
            errors.add("plant.parameters." + QString::fromStdString(problem.key),
                       QString::fromStdString(problem.message));
        }
        if (errors.empty() && !c.controller_model_overrides.empty()) {
            for (const ParameterProblem& problem : validate(controller_model(c))) {
                errors.add("controller.model_overrides." + QString::fromStdString(problem.key),
                           "the controller's model: " + QString::fromStdString(problem.message));
            }
        }
    }
    if (errors.empty()) {
        check_replay_covers(c, errors);
        check_reference_reach(c, errors);
        const std::string step =
            c.check_time_step && !c.plant_fmu  // an FMU plant integrates itself
                ? check_time_step(c.plant, c.plant_model, c.integrator, c.control_period_s,
                                  static_cast<int>(kSubstepRange.max))
                : std::string();
        if (!step.empty()) {
            errors.add(
                "simulation.substeps",
                QString::fromStdString(step) +
                    " (simulation.check_time_step = false runs it anyway, to watch it fail)");
        }
    }
    // The card model's pressure sensors read 0–25 MPa (channel_map.h): a supply above that
    // would be clipped at the sensor, so with a card p_s is bounded by their range.
    if (errors.empty() && c.daq.backend != daq::Backend::Ideal &&
        c.plant.p_s > daq::scale::kChamberPressurePa) {
        errors.add("plant.parameters.p_s",
                   QString("value %1 Pa is outside the allowed range [%2, %3] Pa with daq.backend "
                           "\"%4\": the card's pressure sensors read 0-25 MPa (or use "
                           "daq.backend \"ideal\")")
                       .arg(QString::fromStdString(shortest(c.plant.p_s)),
                            QString::fromStdString(shortest(find_parameter("p_s")->min)),
                            QString::fromStdString(shortest(daq::scale::kChamberPressurePa)),
                            qt_name(c.daq.backend)));
    }
    // (A Comedi board is checked when a run opens it, never while a config is read.)
    if (errors.empty() && c.daq.backend != daq::Backend::Ideal &&
        c.daq.backend != daq::Backend::Comedi) {
        try {
            make_daq_path(c);  // can this card set carry every sensor and the command?
        } catch (const std::invalid_argument& error) {
            errors.add("daq.profile",
                       "\"" + QString::fromStdString(c.daq.profile) + "\": " + error.what());
        }
    }
    if (errors.empty()) check_observer(errors, c);
    if (errors.empty()) attach_plant_fmu(c, errors);
}

}  // namespace

std::optional<RunConfig> parse_config(const QJsonObject& json, const QString& base_dir,
                                      ConfigErrors& errors) {
    RunConfig c;
    ObjectReader top(json, {}, errors);
    QJsonObject filters;
    std::optional<QJsonObject> command_filter;  // read once T is known
    c.description = top.string(u"description"_s, {}).toStdString();
    read_plant_section(top, errors, c, base_dir);
    read_controller_section(top, errors, base_dir, c, filters, command_filter);
    const QJsonObject observer = top.object(u"observer"_s);
    c.reference = read_wave(top, "reference", c.reference, {"_deg", "deg", kRadPerDeg, {0.0, 89.0}},
                            base_dir);
    read_daq(top, c.daq);
    read_rig(top, c, base_dir);
    read_realtime_section(top, errors, c);
    read_simulation_section(top, errors, c);
    top.finish();
    read_command_filter(command_filter, errors, c);
    read_filters(filters, errors, c);
    read_observer(observer, errors, c);
    check_whole_config(errors, c);
    if (!errors.empty()) return std::nullopt;
    return c;
}

QStringList preset_names() {
    QStringList names;
    for (const QString& file : QDir(":/presets").entryList({"*.json"}, QDir::Files, QDir::Name)) {
        names.append(QFileInfo(file).completeBaseName());
    }
    return names;
}

QString preset_path(const QString& name) { return ":/presets/" + name + ".json"; }

QString config_argument(const QString& arg) {
    return !QFileInfo::exists(arg) && preset_names().contains(arg) ? preset_path(arg) : arg;
}

namespace {
std::atomic<std::uint64_t> g_template_ids{0};
}  // namespace

const ConfigTemplate& ConfigTemplate::for_this_thread() const {
    thread_local ConfigTemplate local;
    if (local.id_ != id_) {
        local = *this;
        local.json_ = QJsonDocument::fromJson(QJsonDocument(json_).toJson()).object();
        local.path_ = QString(path_.constData(), path_.size());
        local.base_dir_ = QString(base_dir_.constData(), base_dir_.size());
    }
    return local;
}

std::optional<ConfigTemplate> ConfigTemplate::load(const QString& path, QStringList* errors) {
    const auto json = read_json_file(path, kMaxConfigBytes, "the config file", errors);
    if (!json) return std::nullopt;
    return ConfigTemplate(
        path, path.startsWith(":") ? QDir::currentPath() : QFileInfo(path).absolutePath(), *json);
}

std::optional<ConfigTemplate> ConfigTemplate::from_text(const QByteArray& bytes,
                                                        const QString& path,
                                                        const QString& base_dir,
                                                        QStringList* errors) {
    const auto json = parse_json_object(bytes, path, errors);
    if (!json) return std::nullopt;
    return ConfigTemplate(path, base_dir, *json);
}

ConfigTemplate::ConfigTemplate(QString path, QString base_dir, QJsonObject json)
    : path_(std::move(path)),
      base_dir_(std::move(base_dir)),
      json_(std::move(json)),
      id_(++g_template_ids) {}

std::optional<RunConfig> ConfigTemplate::with(const QStringList& set_lines, QStringList* errors,
                                              const QStringList* sources) const {
    ConfigErrors collected(path_);
    QJsonObject json = json_;
    for (qsizetype i = 0; i < set_lines.size(); ++i) {
        const QString& line = set_lines[i];
        const QString source = sources ? sources->at(i) : "--set " + line;
        QString error;
        const QString key = apply_override(json, line, &error);
        if (!error.isEmpty()) {
            errors->append(source + ": " + error);
            return std::nullopt;
        }
        collected.add_override(key, source);
    }
    auto config = parse_config(json, base_dir_, collected);
    if (!config) *errors = collected.lines();
    return config;
}

std::optional<RunConfig> load_config(const QString& path, const QStringList& set_lines,
                                     QStringList* errors) {
    const auto config = ConfigTemplate::load(path, errors);
    return config ? config->with(set_lines, errors) : std::nullopt;
}

std::optional<RunConfig> parse_config_text(const QByteArray& bytes, const QString& path,
                                           const QStringList& set_lines, const QString& base_dir,
                                           QStringList* errors) {
    const auto config = ConfigTemplate::from_text(bytes, path, base_dir, errors);
    return config ? config->with(set_lines, errors) : std::nullopt;
}

}  // namespace hil::app
