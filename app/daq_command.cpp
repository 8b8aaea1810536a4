// `hilbench daq probe [DEVICE] [--json]` and `hilbench daq check CONFIG [--samples N]
// [--write-noise OUT.json] [--json]`: a Comedi board as the system sees it, and a config's
// wiring tried on it with every output at its safe value (nothing moves).
#include <QStringList>
#include <cmath>
#include <cstdio>

#include "cli_args.h"
#include "commands.h"
#include "config_json.h"
#include "core/format.h"
#include "daq/comedi_io.h"
#include "daq_setup.h"
#include "json_fields.h"
#include "json_reader.h"

namespace hil::app {

namespace {

constexpr int kMaxSamples = 1'000'000;

std::string ranges_text(const daq::ComediSubdeviceInfo& s) {
    std::string text;
    for (std::size_t r = 0; r < s.ranges.size(); ++r)
        text += (r ? ", " : "") + std::to_string(r) + " [" + shortest(s.ranges[r].min) + ", " +
                shortest(s.ranges[r].max) + "] " + s.ranges[r].unit;
    return text;
}

std::string probe_json(const daq::ComediBoardInfo& b) {
    std::string subs;
    for (const daq::ComediSubdeviceInfo& s : b.subdevices) {
        std::string ranges, flags;
        for (const daq::ComediRangeInfo& r : s.ranges) {
            JsonFields range;
            range.number("min", r.min).number("max", r.max).text("unit", r.unit);
            ranges += (ranges.empty() ? "" : ",") + range.object();
        }
        for (const std::string& f : s.flag_names)
            flags += (flags.empty() ? "\"" : ",\"") + json_escaped(f) + "\"";
        JsonFields o;
        o.count("index", static_cast<std::uint64_t>(s.index))
            .text("type", s.type_name)
            .count("channels", static_cast<std::uint64_t>(s.channels))
            .count("maxdata", s.maxdata)
            .count("bits", static_cast<std::uint64_t>(s.bits))
            .flag("maxdata_per_channel", s.maxdata_per_channel)
            .raw("ranges", "[" + ranges + "]")
            .flag("ranges_per_channel", s.ranges_per_channel)
            .raw("flags", "[" + flags + "]");
        subs += (subs.empty() ? "" : ",") + o.object();
    }
    JsonFields j;
    j.text("device", b.device).text("driver", b.driver).text("board", b.board);
    j.raw("subdevices", "[" + subs + "]");
    return j.object();
}

void print_probe(const daq::ComediBoardInfo& b) {
    std::printf("%s: driver %s, board %s, %zu subdevices\n", b.device.c_str(), b.driver.c_str(),
                b.board.c_str(), b.subdevices.size());
    std::printf("%4s  %-8s %8s %10s %5s  %-40s %s\n", "sub", "type", "channels", "maxdata", "bits",
                "ranges (channel 0)", "flags");
    for (const daq::ComediSubdeviceInfo& s : b.subdevices) {
        std::string flags;
        for (const std::string& f : s.flag_names) flags += (flags.empty() ? "" : " ") + f;
        std::printf("%4d  %-8s %8d %10u %5d  %-40s %s\n", s.index, s.type_name.c_str(), s.channels,
                    s.maxdata, s.bits, ranges_text(s).c_str(), flags.c_str());
    }
}

int probe(const QStringList& args) {
    const CliArgs parsed = parse_cli(args, {{"--json"}, {}});
    QString device = "/dev/comedi0";
    bool json = false;
    int positionals = 0;
    for (const CliItem& item : parsed.items) {
        if (item.name == "--json") json = true;
        if (item.is_positional() && positionals++ == 0) device = item.value;
    }
    if (parsed.error || positionals > 1) {
        error_line("usage: daq probe [DEVICE] [--json]" +
                   (parsed.error ? QString(" (") + parsed.error->arg + "?)" : QString()));
        return kExitBadInput;
    }
    try {
        const daq::ComediBoard board(device.toStdString());
        if (json)
            std::printf("%s\n", probe_json(board.info()).c_str());
        else
            print_probe(board.info());
    } catch (const daq::ComediError& error) {
        error_line(QString::fromStdString(error.what()));
        return error.bad_input() ? kExitBadInput : kExitFailure;
    }
    return kExitOk;
}

// Which side of the wires a config is: loopback if some signal goes both ways, the controller
// if it reads a sensor or writes u, else the plant.
daq::WireRole role_of(const daq::ComediSpec& spec) {
    bool controller_side = false;
    for (const daq::WireSpec& w : spec.wires) {
        for (const daq::WireSpec& v : spec.wires)
            if (v.signal == w.signal && v.direction != w.direction) return daq::WireRole::loopback;
        controller_side |= w.signal.is_command() == (w.direction == daq::WireDirection::out);
    }
    return controller_side ? daq::WireRole::controller : daq::WireRole::plant;
}

struct InputStats {
    double sum_v = 0.0, sum_v2 = 0.0;
    std::uint64_t n = 0;
    double mean() const { return n ? sum_v / static_cast<double>(n) : 0.0; }
    double sigma() const {
        if (n < 2) return 0.0;
        const double m = mean();
        return std::sqrt(
            std::max(0.0, (sum_v2 - static_cast<double>(n) * m * m) / static_cast<double>(n - 1)));
    }
};

struct CheckArgs {
    QString config_path;
    QStringList sets;
    int samples = 1000;
    QString write_noise;
    bool json = false;
};

std::optional<CheckArgs> check_args(const QStringList& args) {
    const CliArgs parsed = parse_cli(args, {{"--json"}, {"--samples", "--write-noise", "--set"}});
    CheckArgs a;
    for (const CliItem& item : parsed.items) {
        if (item.is_positional()) {
            if (!a.config_path.isEmpty()) {
                error_line("daq check takes one CONFIG; also given: " + item.value);
                return std::nullopt;
            }
            a.config_path = config_argument(item.value);
        } else if (item.name == "--json") {
            a.json = true;
        } else if (item.name == "--set") {
            a.sets.append(item.value);
        } else if (item.name == "--write-noise") {
            a.write_noise = item.value;
        } else if (item.name == "--samples") {
            bool ok = false;
            a.samples = item.value.toInt(&ok);
            if (!ok || a.samples < 2 || a.samples > kMaxSamples) {
                error_line("--samples " + item.value + ": allowed: an integer in [2, " +
                           QString::number(kMaxSamples) + "]");
                return std::nullopt;
            }
        }
    }
    if (parsed.error) {
        error_line(parsed.error->kind == CliError::MissingValue
                       ? parsed.error->arg + " needs a value"
                       : "unknown option " + parsed.error->arg + " for daq check");
        return std::nullopt;
    }
    if (a.config_path.isEmpty()) {
        error_line("daq check needs a CONFIG with daq.backend \"comedi\"");
        return std::nullopt;
    }
    return a;
}

int check(const QStringList& args) {
    const auto a = check_args(args);
    if (!a) return kExitBadInput;
    QStringList errors;
    auto config = load_config(a->config_path, a->sets, &errors);
    if (!config) {
        for (const QString& line : errors) error_line(line);
        return kExitBadInput;
    }
    if (config->daq.backend != daq::Backend::Comedi) {
        error_line(a->config_path + ": daq.backend is \"" + qt_name(config->daq.backend) +
                   "\"; daq check tries a \"comedi\" wiring on its board");
        return kExitBadInput;
    }
    if (!a->write_noise.isEmpty() && config->observer.kind == ObserverKind::None) {
        error_line("--write-noise: " + a->config_path +
                   " has no observer to take the noise (observer.type \"ekf\")");
        return kExitBadInput;
    }
    std::unique_ptr<daq::ComediIo> io;
    try {
        io = open_comedi(*config, role_of(config->daq.comedi));  // writes the safe values
    } catch (const daq::ComediError& error) {
        error_line(QString::fromStdString(error.what()));
        return error.bad_input() ? kExitBadInput : kExitFailure;
    }
    const std::vector<daq::ResolvedWire>& wires = io->wires();
    std::vector<std::size_t> inputs;
    for (std::size_t i = 0; i < wires.size(); ++i)
        if (wires[i].spec.direction == daq::WireDirection::in) inputs.push_back(i);
    const std::size_t exchange = io->add_exchange({}, inputs);
    std::vector<InputStats> stats(wires.size());
    for (int k = 0; k < a->samples; ++k) {
        if (!io->run(exchange)) {
            error_line(QString::fromStdString(io->failure()));
            return kExitDaqFailed;
        }
        for (std::size_t i : inputs) {
            const double v = wires[i].scale.to_volts(io->get(i));
            stats[i].sum_v += v;
            stats[i].sum_v2 += v * v;
            ++stats[i].n;
        }
    }
    std::string lines;
    for (std::size_t i = 0; i < wires.size(); ++i) {
        const daq::ResolvedWire& w = wires[i];
        const double per_volt = std::fabs((w.scale.value[1] - w.scale.value[0]) /
                                          (w.scale.volts[1] - w.scale.volts[0]));
        JsonFields o;
        o.text("signal", w.spec.signal.name()).text("direction", name_of(w.spec.direction));
        o.count("subdevice", static_cast<std::uint64_t>(w.subdevice))
            .count("channel", static_cast<std::uint64_t>(w.spec.channel))
            .count("range", static_cast<std::uint64_t>(w.range))
            .text("conversion", io->soft_calibrated(i) ? "softcal" : "linear");
        if (w.spec.direction == daq::WireDirection::out) {
            o.number("safe_V", w.safe_v);
            if (!a->json)
                std::printf("%s, wrote safe %s V\n", w.describe().c_str(),
                            shortest(w.safe_v).c_str());
        } else {
            const InputStats& s = stats[i];
            o.number("mean_V", s.mean())
                .number("sigma_V", s.sigma())
                .number("mean", w.scale.to_value(s.mean()))
                .number("sigma", per_volt * s.sigma())
                .text("unit", w.spec.signal.unit())
                .count("clipped", io->clipped_low(i) + io->clipped_high(i));
            if (!a->json)
                std::printf("%s\n    read %d times: mean %s V (%s %s), sigma %s V (%s %s)%s\n",
                            w.describe().c_str(), a->samples, shortest(s.mean()).c_str(),
                            shortest(w.scale.to_value(s.mean())).c_str(),
                            w.spec.signal.unit().c_str(), shortest(s.sigma()).c_str(),
                            shortest(per_volt * s.sigma()).c_str(), w.spec.signal.unit().c_str(),
                            io->clipped_low(i) + io->clipped_high(i) ? ", CLIPPED" : "");
            if (w.spec.signal.sensor && std::isfinite(s.sigma()) && s.sigma() > 0.0)
                config->observer
                    .measurement_noise[static_cast<std::size_t>(*w.spec.signal.sensor)] =
                    per_volt * s.sigma();
        }
        lines += (lines.empty() ? "" : ",") + o.object();
    }
    int status = kExitOk;
    if (!a->write_noise.isEmpty()) {
        QString error;
        if (!save_config(*config, a->write_noise, &error, &status)) error_line(error);
    }
    if (a->json) {
        JsonFields j;
        j.text("device", io->board().info().device)
            .text("board", io->board().info().board)
            .count("samples", static_cast<std::uint64_t>(a->samples))
            .raw("channels", "[" + lines + "]");
        if (!a->write_noise.isEmpty()) j.flag("noise_written", status == kExitOk);
        std::printf("%s\n", j.object().c_str());
    } else {
        std::printf("%s (%s): wiring checked, outputs at their safe values%s\n",
                    io->board().info().device.c_str(), io->board().info().board.c_str(),
                    a->write_noise.isEmpty()
                        ? ""
                        : (status == kExitOk ? "; noise written to " + a->write_noise.toStdString()
                                             : std::string("; noise NOT written"))
                              .c_str());
    }
    return status;
}

}  // namespace

int daq_command(const QStringList& args) {
    const QString sub = args.value(0);
    if (sub == "probe") return probe(args.mid(1));
    if (sub == "check") return check(args.mid(1));
    error_line(sub.isEmpty() ? "daq needs a subcommand: probe or check"
                             : "unknown daq subcommand " + sub + " (allowed: probe, check)");
    return kExitBadInput;
}

}  // namespace hil::app
