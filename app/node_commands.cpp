// hilbench plant-node / controller-node: the split HIL of the paper's Figure 6, over UDP or on
// boards (daq.backend "comedi").
#include <QFileInfo>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>

#include "batch_run.h"
#include "cli_args.h"
#include "comedi_report.h"
#include "commands.h"
#include "config_json.h"
#include "core/format.h"
#include "csv_writer.h"
#include "daq/card_profile.h"
#include "daq/link_key.h"
#include "daq_setup.h"
#include "json_reader.h"
#include "node_summary.h"
#include "rig_summary.h"
#include "rt_worker/controller_node.h"
#include "rt_worker/plant_node.h"
#include "rt_worker/recorder.h"
#include "stop_signals.h"

namespace hil::app {

namespace {

constexpr double kPlantSilenceS = 2.0;

struct NodeArgs {
    QString config_path;
    QStringList sets;
    QString csv_path;
};

void error_line(const char* command, const QString& line) {
    std::fprintf(stderr, "hilbench %s: %s\n", command, qPrintable(line));
}

// CONFIG [--set k=v]... [--duration S] [--csv OUT] (--csv only where allowed).
std::optional<NodeArgs> parse_args(const QStringList& args, const char* command, bool csv_allowed) {
    NodeArgs out;
    const QString allowed =
        csv_allowed ? "--set key=value, --duration S, --csv FILE" : "--set key=value, --duration S";
    CliSpec spec{{}, {"--set", "--duration"}, true};
    if (csv_allowed) spec.valued.append("--csv");
    const CliArgs parsed = parse_cli(args, spec);
    for (const CliItem& item : parsed.items) {
        if (item.name == "--set") {
            out.sets.append(item.value);
        } else if (item.name == "--duration") {
            out.sets.append("simulation.duration_s=" + item.value);  // validated with the config
        } else if (item.name == "--csv") {
            if (item.value.isEmpty()) {
                error_line(command, "--csv \"\": expected a file name for the CSV");
                return std::nullopt;
            }
            out.csv_path = item.value;
        } else if (out.config_path.isEmpty()) {
            out.config_path = config_argument(item.value);
        } else {
            error_line(command, "only one CONFIG file may be given; got " + out.config_path +
                                    " and " + item.value);
            return std::nullopt;
        }
    }
    if (parsed.error) {
        error_line(command,
                   parsed.error->kind == CliError::MissingValue
                       ? parsed.error->arg + " needs a value"
                       : "unknown option " + parsed.error->arg + " (allowed: " + allowed + ")");
        return std::nullopt;
    }
    if (out.config_path.isEmpty()) {
        error_line(command,
                   "needs a CONFIG whose daq.backend is \"udp\", e.g. "
                   ":/presets/paper_backstepping_2_udp.json");
        return std::nullopt;
    }
    return out;
}

// A validated node config and the link's key.
struct NodeConfig {
    RunConfig run;
    daq::LinkKey key{};
};

// The validated config of a node and the key its daq.key_file holds, or nullopt after saying
// why (bad input).
std::optional<NodeConfig> node_config(const NodeArgs& args, const char* command) {
    QStringList errors;
    auto config = load_config(args.config_path, args.sets, &errors);
    if (!config) {
        for (const QString& line : errors) error_line(command, line);
        return std::nullopt;
    }
    if (config->daq.backend == daq::Backend::Comedi) return NodeConfig{*config, {}};  // wires
    if (config->daq.backend != daq::Backend::Udp) {
        error_line(command, args.config_path + ": daq.backend is \"" +
                                qt_name(config->daq.backend) +
                                "\"; the split HIL nodes need daq.backend \"udp\" (e.g. --set "
                                "daq.backend=udp) or \"comedi\" (a board, docs/daq.md)");
        return std::nullopt;
    }
    std::string key_error;
    const auto key = daq::load_link_key(config->daq.key_file, &key_error);
    if (!key) {
        error_line(command, args.config_path + ": " + QString::fromStdString(key_error) +
                                " (both nodes need the same key file: --set daq.key_file=FILE)");
        return std::nullopt;
    }
    return NodeConfig{*config, *key};
}

// The node's end of the link from the config: `own_port` is where it listens.
rt::NodeAddress node_address(const NodeConfig& c, int own_port, int peer_port) {
    return {c.run.daq.bind_address, static_cast<std::uint16_t>(own_port), c.run.daq.peer_address,
            static_cast<std::uint16_t>(peer_port), c.key};
}

QString endpoint(const std::string& address, int port) {
    return QString::fromStdString(address) + ":" + QString::number(port);
}

void say_started(const char* command, const rt::RtStatus& status, const QString& what) {
    error_line(command, what + "; " + QString::fromStdString(status.text()));
}

void print_line(const std::string& json) {
    std::printf("%s\n", json.c_str());
    std::fflush(stdout);
}

constexpr const char* kPlantNode = "plant-node";

// What the plant node runs: the config's simulation and cards, its end of the link, the
// watchdog's and the hold's periods; `record` keeps the samples for a CSV.
rt::PlantNodeSetup plant_setup(const NodeConfig& node_config, bool record) {
    const RunConfig& config = node_config.run;
    rt::PlantNodeSetup setup;
    setup.simulation = make_setup(config);
    setup.cards = daq::parse_card_set(config.daq.profile);
    setup.card_options = card_options(config);
    setup.link = node_address(node_config, config.daq.plant_port, config.daq.controller_port);
    setup.periods = period_count(config);
    setup.watchdog_periods = static_cast<std::uint64_t>(config.daq.watchdog_periods);
    setup.hold_periods = static_cast<std::uint64_t>(config.daq.hold_periods);
    setup.decay_time_s = config.daq.decay_s;
    setup.t_ss_s = config.t_ss_s;
    setup.record = record;
    setup.ring_capacity = 1 << 16;
    return setup;
}

// Says the started node's session, where it listens and the one peer it answers.
void say_listening(rt::PlantNode& node, const RunConfig& config) {
    say_started(kPlantNode, node.rt_status(),
                QString("session %1; listening for u on %2 from %3 only, sending the sensors "
                        "there; holding the initial state until the controller answers")
                    .arg(QString::asprintf("%016llx",
                                           static_cast<unsigned long long>(node.report_session())))
                    .arg(endpoint(config.daq.bind_address, config.daq.plant_port))
                    .arg(endpoint(config.daq.peer_address, config.daq.controller_port)));
}

// With --csv (csv open): its comment and header written, a recorder started that writes the
// node's samples as they come; else none.
std::unique_ptr<rt::Recorder> start_recording(CsvWriter& csv, rt::SampleRing& ring,
                                              const rt::RtStatus& status) {
    if (!csv.is_open()) return nullptr;
    csv.comment("# plant node of a split HIL run; " + status.text());
    csv.write_header(nullptr);  // the internal signals are the controller node's
    auto recorder = std::make_unique<rt::Recorder>(ring, [&csv](const Sample& s) { csv.write(s); });
    recorder->start();
    return recorder;
}

// How the plant's run ended once its recording is settled.
struct PlantEnd {
    std::optional<rt::RecorderReport> recorded;  // with --csv
    std::string message;                         // the failure, the safety stop or the CSV's
    bool csv_ok = true;
};

// The run's message (the failure, or when the controller's safety monitor stopped it); with a
// recorder, stopped, the CSV settled as --batch does (settle_csv): rows on disk, and a CSV
// failure wins.
PlantEnd settle_recording(rt::Recorder* recorder, CsvWriter& csv, RunOutcome outcome,
                          std::string message) {
    PlantEnd end;
    end.message = std::move(message);
    if (!recorder) return end;
    end.recorded = recorder->stop();
    RunSummary settled;
    settled.csv = true;
    settled.engine.recorder = *end.recorded;
    settled.outcome = outcome;
    settled.message = end.message;
    settle_csv(settled, csv);
    end.csv_ok = settled.outcome != RunOutcome::CsvFailed;
    end.recorded->continuous = settled.engine.recorder.continuous;
    end.message = settled.message;
    return end;
}

PlantEnd settle(const rt::PlantNodeReport& report, rt::Recorder* recorder, CsvWriter& csv) {
    if (report.end == rt::NodeEnd::safety_stop) {
        return settle_recording(recorder, csv, RunOutcome::SafetyStop,
                                "the controller node's safety monitor stopped the run at t = " +
                                    shortest(report.safety_stop_t_s) + " s");
    }
    return settle_recording(recorder, csv,
                            report.failure.empty() ? RunOutcome::Completed : RunOutcome::NonFinite,
                            report.failure);
}

// What went wrong on the link, in words: the watchdog's trips, a controller that never came.
void say_link_trouble(const rt::PlantNodeReport& report) {
    if (report.watchdog_trips > 0) {
        error_line(kPlantNode, QString("the watchdog tripped %1 time(s) (first at t = %2 s): no "
                                       "command for %3 periods, u held at 0%4")
                                   .arg(report.watchdog_trips)
                                   .arg(report.first_trip_t_s)
                                   .arg(report.watchdog_periods)
                                   .arg(report.tripped_at_end ? ", still tripped at the end" : ""));
    }
    if (report.started_after_s < 0) {
        error_line(kPlantNode,
                   "the controller node never answered: the plant held its initial "
                   "state (no CSV row)");
    }
}

// The plant node's exit status, and the line saying why where it is not ok.
int plant_status(const rt::PlantNodeReport& report, const PlantEnd& end) {
    if (!end.csv_ok) {  // a CSV failure wins over a non-finite state, as in --batch
        error_line(kPlantNode, QString::fromStdString(end.message));
        return kExitFailure;
    }
    if (report.end == rt::NodeEnd::failed) {
        error_line(kPlantNode, QString::fromStdString(report.failure));
        return kExitNonFinite;
    }
    if (report.end == rt::NodeEnd::safety_stop) {
        error_line(kPlantNode, QString::fromStdString(end.message));
        return kExitSafetyStop;
    }
    if (report.tripped_at_end) return kExitLinkLost;
    return kExitOk;
}

// The plant node's CSV, with the rig's columns as --batch writes them (the safety column from
// the controller's flags); false after saying why it could not be made.
bool open_plant_csv(CsvWriter& csv, const RunConfig& config, const QString& path) {
    if (uses_real_rig(config)) csv.add_rig_columns(has_sensor_fault(config));
    std::string error;
    if (csv.open(path.toStdString(), &error)) return true;
    error_line(kPlantNode, "--csv " + QString::fromStdString(error));
    return false;
}

// The exit status of a node on a board, and the line saying why where it is not ok.
int board_status(const char* command, const rt::BoardNodeReport& report, bool csv_ok,
                 const std::string& message) {
    if (!csv_ok) {
        error_line(command, QString::fromStdString(message));
        return kExitFailure;
    }
    if (report.end == rt::NodeEnd::failed)
        error_line(command, QString::fromStdString(report.failure));
    if (report.end == rt::NodeEnd::safety_stop)
        error_line(command, QString::fromStdString(message));
    if (report.daq_failed) return kExitDaqFailed;
    if (report.end == rt::NodeEnd::failed) return kExitNonFinite;
    if (report.end == rt::NodeEnd::safety_stop) return kExitSafetyStop;
    return kExitOk;
}

// The plant node on a board: sensors out, u in (docs/daq.md).
int run_board_plant(const RunConfig& config, const QString& csv_path) {
    rt::BoardPlantSetup setup;
    setup.simulation = make_setup(config);
    setup.io = open_comedi(config, daq::WireRole::plant);
    setup.periods = period_count(config);
    setup.t_ss_s = config.t_ss_s;
    setup.record = !csv_path.isEmpty();
    CsvWriter csv;
    if (setup.record && !open_plant_csv(csv, config, csv_path)) return kExitBadInput;
    const std::string device = config.daq.comedi.device;
    rt::BoardPlantNode node(std::move(setup));
    error_line(kPlantNode, QString::fromStdString(
                               "sensors out and u in on " + device +
                               "; holding the initial state until the controller's commands come"));
    if (node.start(engine_options(config, true).rt, &stop_signal_received()))
        say_started(kPlantNode, node.rt_status(), "the controller's commands are here");
    if (csv.is_open()) csv.comment("# " + comedi_csv_comment(node.board_info()));
    const std::unique_ptr<rt::Recorder> recorder =
        start_recording(csv, node.ring(), node.rt_status());
    const rt::BoardNodeReport report = node.wait();
    const PlantEnd end =
        settle_recording(recorder.get(), csv,
                         report.daq_failed                        ? RunOutcome::DaqFailed
                         : report.end == rt::NodeEnd::failed      ? RunOutcome::NonFinite
                         : report.end == rt::NodeEnd::safety_stop ? RunOutcome::SafetyStop
                                                                  : RunOutcome::Completed,
                         report.failure);
    print_line(board_node_json(config, report, true, end.recorded ? &*end.recorded : nullptr,
                               csv.rows(), end.message));
    if (report.started_after_s < 0 && report.end != rt::NodeEnd::failed)
        error_line(kPlantNode, "u never left 0 A: the plant held its initial state (no CSV row)");
    else if (report.started_after_s >= 0 && !report.phase_locked)
        error_line(kPlantNode,
                   "u did not change often enough to find the controller's ticks: the plant "
                   "runs unlocked, and may read a command twice or miss one where the two "
                   "clocks' ticks meet");
    return board_status(kPlantNode, report, end.csv_ok, end.message);
}

// The controller node on a board: sensors in, u out.
int run_board_controller(const RunConfig& config) {
    const char* command = "controller-node";
    rt::BoardControllerSetup setup;
    setup.simulation = make_setup(config);
    setup.io = open_comedi(config, daq::WireRole::controller);
    setup.alpha = derive(config.plant).alpha;
    setup.periods = period_count(config);
    setup.t_ss_s = config.t_ss_s;
    const std::string device = config.daq.comedi.device;
    rt::BoardControllerNode node(std::move(setup));
    node.start(engine_options(config, true).rt, &stop_signal_received());
    say_started(command, node.rt_status(),
                QString::fromStdString("sensors in and u out on " + device));
    const rt::BoardNodeReport report = node.wait();
    const std::string message = report.end == rt::NodeEnd::safety_stop
                                    ? safety_stop_message(report.safety)
                                    : report.failure;
    print_line(board_node_json(config, report, false, nullptr, 0, message));
    return board_status(command, report, true, message);
}

int run_plant(const NodeConfig& node_config, const QString& csv_path) {
    const RunConfig& config = node_config.run;
    if (config.daq.backend == daq::Backend::Comedi) return run_board_plant(config, csv_path);
    rt::PlantNodeSetup setup = plant_setup(node_config, !csv_path.isEmpty());
    CsvWriter csv;
    if (setup.record && !open_plant_csv(csv, config, csv_path)) return kExitBadInput;
    rt::PlantNode node(std::move(setup));
    node.start(engine_options(config, true).rt, &stop_signal_received());
    say_listening(node, config);
    const std::unique_ptr<rt::Recorder> recorder =
        start_recording(csv, node.ring(), node.rt_status());
    const rt::PlantNodeReport report = node.wait();
    const PlantEnd end = settle(report, recorder.get(), csv);
    print_line(plant_node_json(config, report, end.recorded ? &*end.recorded : nullptr, csv.rows(),
                               end.message));
    say_link_trouble(report);
    return plant_status(report, end);
}

int run_controller(const NodeConfig& node_config) {
    const char* command = "controller-node";
    const RunConfig& config = node_config.run;
    if (config.daq.backend == daq::Backend::Comedi) return run_board_controller(config);
    rt::ControllerNodeSetup setup;
    setup.simulation = make_setup(config);
    setup.cards = daq::parse_card_set(config.daq.profile);
    setup.wiring = card_options(config).wiring;
    setup.link = node_address(node_config, config.daq.controller_port, config.daq.plant_port);
    setup.periods = period_count(config);
    // The plant node is taken for gone after kPlantSilenceS without a frame (or the watchdog's
    // periods, if longer): long enough that a stalled plant (a VM preempted for 100 ms, say)
    // is not abandoned.
    setup.silence_periods = std::max<std::uint64_t>(
        static_cast<std::uint64_t>(config.daq.watchdog_periods),
        static_cast<std::uint64_t>(std::llround(kPlantSilenceS / config.control_period_s)));
    setup.t_ss_s = config.t_ss_s;

    rt::ControllerNode node(std::move(setup));
    error_line(command,
               QString("waiting for the plant node's sensors on %1 from %2 only; u goes there")
                   .arg(endpoint(config.daq.bind_address, config.daq.controller_port))
                   .arg(endpoint(config.daq.peer_address, config.daq.plant_port)));
    if (node.start(engine_options(config, true).rt, &stop_signal_received())) {
        error_line(command,
                   "the plant node is there; " + QString::fromStdString(node.rt_status().text()));
    }
    const rt::ControllerNodeReport report = node.wait();
    std::string message = report.failure;
    if (report.end == rt::NodeEnd::peer_silent) {
        message = "the plant node went silent: no sensor frame for " + shortest(kPlantSilenceS) +
                  " s after sequence " + std::to_string(report.last_sequence);
    } else if (report.end == rt::NodeEnd::safety_stop) {
        message = safety_stop_message(report.safety);
    }
    print_line(controller_node_json(config, report, message));
    if (report.end == rt::NodeEnd::failed) {
        error_line(command, QString::fromStdString(report.failure));
        return kExitNonFinite;
    }
    if (report.end == rt::NodeEnd::peer_silent) {
        error_line(command, QString::fromStdString(message));
        return kExitLinkLost;
    }
    if (report.end == rt::NodeEnd::safety_stop) {
        error_line(command, QString::fromStdString(message));
        return kExitSafetyStop;
    }
    return kExitOk;
}

// Runs a node, turning what its construction throws (a port in use, ...) into one line.
template <class Run>
int guarded(const char* command, Run&& run) {
    try {
        return run();
    } catch (const daq::ComediError& error) {  // the board: before anything ran or was written
        error_line(command, error.what());
        return error.bad_input() ? kExitBadInput : kExitFailure;
    } catch (const std::exception& error) {
        error_line(command, error.what());
        return kExitFailure;
    }
}

}  // namespace

int plant_node_command(const QStringList& args) {
    const char* command = "plant-node";
    const auto parsed = parse_args(args, command, true);
    if (!parsed) return kExitBadInput;
    const auto config = node_config(*parsed, command);
    if (!config) return kExitBadInput;
    if (!parsed->csv_path.isEmpty() && QFileInfo(parsed->csv_path).isDir()) {
        error_line(command, "--csv " + parsed->csv_path + ": is a directory, expected a file name");
        return kExitBadInput;
    }
    return guarded(command, [&] { return run_plant(*config, parsed->csv_path); });
}

int controller_node_command(const QStringList& args) {
    const char* command = "controller-node";
    const auto parsed = parse_args(args, command, false);
    if (!parsed) return kExitBadInput;
    const auto config = node_config(*parsed, command);
    if (!config) return kExitBadInput;
    return guarded(command, [&] { return run_controller(*config); });
}

}  // namespace hil::app
