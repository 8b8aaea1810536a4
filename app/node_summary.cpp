#include "node_summary.h"

#include "batch_run.h"
#include "core/format.h"

namespace hil::app {

namespace {

using ull = unsigned long long;

// One direction of a node's link: what it sent, or what reached it and what became of it.
std::string sent_json(const char* name, const daq::UdpLinkCounters& c) {
    return format("\"%s\":{\"sent\":%llu,\"send_failed\":%llu}", name, ull(c.sent),
                  ull(c.send_failed));
}

std::string received_json(const char* name, const daq::UdpLinkCounters& c) {
    return format(
        "\"%s\":{\"received\":%llu,\"accepted\":%llu,\"lost\":%llu,\"late\":%llu,"
        "\"duplicated\":%llu,\"malformed\":%llu,\"bad_mac\":%llu,\"wrong_session\":%llu,"
        "\"out_of_window\":%llu,\"implausible\":%llu,\"foreign\":%llu,\"unreachable\":%llu,"
        "\"receive_errors\":%llu}",
        name, ull(c.received), ull(c.accepted), ull(c.lost), ull(c.late), ull(c.duplicated),
        ull(c.malformed), ull(c.bad_mac), ull(c.wrong_session), ull(c.out_of_window),
        ull(c.implausible), ull(c.foreign), ull(c.unreachable), ull(c.receive_errors));
}

std::string addresses_json(const RunConfig& config, std::uint64_t session) {
    return format("\"bind_address\":\"%s\",\"peer_address\":\"%s\",\"session\":\"%016llx\",",
                  config.daq.bind_address.c_str(), config.daq.peer_address.c_str(), ull(session));
}

// How the plant's commands lined up with its frames: in time (the answer to each frame within
// its own period), one period late (the answers of the previous period, a phase the two nodes
// can settle into), or none (no command came).
const char* phase_mode(const std::array<std::uint64_t, 4>& age) {
    if (age[0] + age[1] + age[2] + age[3] == 0) return "none";
    return age[1] > age[0] ? "one_period_late" : "in_time";
}

std::string time_or_null(double t_s) { return t_s < 0 ? std::string("null") : shortest(t_s); }

RunOutcome outcome_of(rt::NodeEnd end) {
    switch (end) {
        case rt::NodeEnd::failed:
            return RunOutcome::NonFinite;
        case rt::NodeEnd::safety_stop:
            return RunOutcome::SafetyStop;
        case rt::NodeEnd::stopped:
        case rt::NodeEnd::peer_silent:
            return RunOutcome::Interrupted;
        case rt::NodeEnd::running:
        case rt::NodeEnd::duration:
            break;
    }
    return RunOutcome::Completed;
}

// --batch's summary with the node's fields appended inside the same object.
std::string with_fields(const RunConfig& config, const RunSummary& s, const std::string& fields) {
    return summary_fields(config, s).fields(fields).object();
}

RunSummary base_summary(const RunConfig& config, rt::NodeEnd end, const RunMetrics& metrics,
                        std::uint64_t periods, double wall_time_s, const rt::RtStatus& status,
                        const rt::TimingSummary& timing, const std::string& message) {
    RunSummary s;
    s.outcome = outcome_of(end);
    s.message = message;
    s.paced = true;
    s.engine.metrics = metrics;
    s.engine.periods = periods;
    s.engine.wall_time_s = wall_time_s;
    s.engine.rt = status;
    s.engine.timing = timing;
    set_rates(config, s);
    return s;
}

}  // namespace

std::string plant_node_json(const RunConfig& config, const rt::PlantNodeReport& r,
                            const rt::RecorderReport* recorder, std::uint64_t csv_rows,
                            const std::string& message) {
    RunSummary s =
        base_summary(config, r.end, r.metrics, r.periods, r.wall_time_s, r.rt, r.timing, message);
    s.engine.faults = r.faults;  // the faults act in the plant node
    s.engine.plant_step = r.plant_step;
    s.rig_parts = RigParts::faults;
    if (recorder) {
        s.engine.recorder = *recorder;
        s.csv = true;
        s.csv_rows = csv_rows;
        if (!recorder->continuous) s.outcome = RunOutcome::CsvFailed;  // wins, as in --batch
    }
    const bool link_lost =
        s.outcome == RunOutcome::Completed || s.outcome == RunOutcome::Interrupted;
    if (r.tripped_at_end && link_lost) s.status = "watchdog_tripped";
    const auto& age = r.command_age_periods;
    std::string fields = format("\"role\":\"plant\",\"ended\":\"%s\",", rt::to_string(r.end));
    fields += addresses_json(config, r.session);
    fields += format(
        "\"command_port\":%d,\"sensor_port\":%d,\"held_periods\":%llu,\"started_after_s\":%s,"
        "\"phase_mode\":\"%s\",",
        config.daq.plant_port, config.daq.controller_port, ull(r.held_periods),
        time_or_null(r.started_after_s).c_str(), phase_mode(r.command_age_periods));
    fields += sent_json("sensor_link", r.link) + "," + received_json("command_link", r.link);
    fields += format(
        ",\"watchdog\":{\"periods\":%llu,\"hold_periods\":%llu,\"decayed_periods\":%llu,\"trips\":%"
        "llu,\"resumes\":%llu,\"tripped_periods\":%llu,"
        "\"waiting_periods\":%llu,\"longest_silence_periods\":%llu,\"tripped_at_end\":%s,"
        "\"first_command_t_s\":%s,\"first_trip_t_s\":%s,\"last_trip_t_s\":%s,"
        "\"last_resume_t_s\":%s}",
        ull(r.watchdog_periods), ull(r.hold_periods), ull(r.decayed_periods), ull(r.watchdog_trips),
        ull(r.watchdog_resumes), ull(r.tripped_periods), ull(r.waiting_periods),
        ull(r.longest_silence_periods), r.tripped_at_end ? "true" : "false",
        time_or_null(r.first_command_t_s).c_str(), time_or_null(r.first_trip_t_s).c_str(),
        time_or_null(r.last_trip_t_s).c_str(), time_or_null(r.last_resume_t_s).c_str());
    fields += format(
        ",\"command_age_periods\":{\"0\":%llu,\"1\":%llu,\"2\":%llu,\"3+\":%llu},"
        "\"ai_clipped\":%llu,\"ao_clipped\":%llu",
        ull(age[0]), ull(age[1]), ull(age[2]), ull(age[3]), ull(r.ai_clipped), ull(r.ao_clipped));
    if (config.safety.enabled) {  // the controller's monitor, as its commands said
        fields += format(
            ",\"controller_safety\":{\"violated_periods\":%llu,\"valve_centred_t_s\":%s,"
            "\"stop_t_s\":%s}",
            ull(r.safety_periods), time_or_null(r.valve_centred_t_s).c_str(),
            time_or_null(r.safety_stop_t_s).c_str());
    }
    const rt::ChannelSummary& rtt = r.round_trip;
    fields += format(
        ",\"round_trip_ns\":{\"count\":%llu,\"min\":%lld,\"mean\":%.1f,\"p99\":%lld,\"p99_9\":%lld,"
        "\"max\":%lld}",
        ull(rtt.count), static_cast<long long>(rtt.min_ns), rtt.mean_ns,
        static_cast<long long>(rtt.p99_ns), static_cast<long long>(rtt.p999_ns),
        static_cast<long long>(rtt.max_ns));
    return with_fields(config, s, fields);
}

std::string controller_node_json(const RunConfig& config, const rt::ControllerNodeReport& r,
                                 const std::string& message) {
    RunSummary s =
        base_summary(config, r.end, r.metrics, r.answered, r.wall_time_s, r.rt, r.timing, message);
    if (r.end == rt::NodeEnd::peer_silent) s.status = "peer_lost";
    s.engine.safety = r.safety;  // the safety monitor runs in the controller node
    s.rig_parts = RigParts::safety;
    std::string fields = format("\"role\":\"controller\",\"ended\":\"%s\",", rt::to_string(r.end));
    fields += addresses_json(config, r.session);
    fields += format(
        "\"sensor_port\":%d,"
        "\"command_port\":%d,\"own_periods\":%llu,\"resent\":%llu,\"answered\":%llu,\"caught_up\":%"
        "llu,\"frames_"
        "skipped\":%llu,"
        "\"idle_periods\":%llu,\"first_sequence\":%lld,\"last_sequence\":%lld,\"phase_ns\":%lld,"
        "\"start_attempts\":%d,\"stop_answers\":%llu,",
        config.daq.controller_port, config.daq.plant_port, ull(r.periods), ull(r.resent),
        ull(r.answered), ull(r.caught_up), ull(r.frames_skipped), ull(r.idle_periods),
        static_cast<long long>(r.first_sequence), static_cast<long long>(r.last_sequence),
        static_cast<long long>(r.phase_ns), r.start_attempts, ull(r.stop_answers));
    fields += received_json("sensor_link", r.link) + "," + sent_json("command_link", r.link);
    return with_fields(config, s, fields);
}

std::string board_node_json(const RunConfig& config, const rt::BoardNodeReport& r, bool plant,
                            const rt::RecorderReport* recorder, std::uint64_t csv_rows,
                            const std::string& message) {
    RunSummary s =
        base_summary(config, r.end, r.metrics, r.periods, r.wall_time_s, r.rt, r.timing, message);
    if (r.daq_failed) s.outcome = RunOutcome::DaqFailed;
    s.rig_parts = plant ? RigParts::faults : RigParts::safety;
    s.engine.faults = r.faults;
    s.engine.plant_step = r.plant_step;
    s.engine.safety = r.safety;
    s.comedi = r.board;
    if (recorder) {
        s.csv = true;
        s.csv_rows = csv_rows;
        s.engine.recorder = *recorder;
    }
    std::string fields = format("\"role\":\"%s\",\"ended\":\"%s\"", plant ? "plant" : "controller",
                                rt::to_string(r.end));
    if (plant)
        fields += format(
            ",\"held_periods\":%llu,\"started_after_s\":%s,\"phase_locked\":%s,"
            "\"phase_ns\":%lld,\"first_period\":%llu,\"caught_up_periods\":%llu",
            ull(r.held_periods), time_or_null(r.started_after_s).c_str(),
            r.phase_locked ? "true" : "false", static_cast<long long>(r.phase_ns),
            ull(r.first_period), ull(r.caught_up_periods));
    return with_fields(config, s, fields);
}

}  // namespace hil::app
