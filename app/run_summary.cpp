#include "run_summary.h"

#include "comedi_report.h"
#include "core/format.h"
#include "csv_writer.h"
#include "rig_summary.h"
#include "step_response_summary.h"

namespace hil::app {

const char* status_name(RunOutcome outcome) {
    switch (outcome) {
        case RunOutcome::Completed:
            return "ok";
        case RunOutcome::NonFinite:
            return "non_finite";
        case RunOutcome::Interrupted:
            return "interrupted";
        case RunOutcome::Failed:
            return "failed";
        case RunOutcome::SafetyStop:
            return "safety_stop";
        case RunOutcome::DaqFailed:
            return "daq_failed";
        case RunOutcome::PlantFailed:
            return "plant_failed";
        case RunOutcome::CsvFailed:
            break;
    }
    return "csv_failed";
}

void set_rates(const RunConfig& config, RunSummary& s) {
    s.sim_time_s = static_cast<double>(s.engine.periods) * config.control_period_s;
    const double wall = s.engine.wall_time_s;
    s.realtime_factor = wall > 0 ? s.sim_time_s / wall : 0.0;
}

RunSummary summarize_run(const RunConfig& config, bool paced, rt::EngineResult engine,
                         CsvWriter* csv, std::string_view stopped_message) {
    RunSummary s;
    s.paced = paced;
    s.engine = std::move(engine);
    set_rates(config, s);
    if (s.engine.state == rt::EngineState::Failed) {
        s.outcome = s.engine.daq_failed     ? RunOutcome::DaqFailed
                    : s.engine.plant_failed ? RunOutcome::PlantFailed
                                            : RunOutcome::NonFinite;
        s.message = s.engine.failure;
    } else if (s.engine.state == rt::EngineState::Stopped) {
        s.outcome = RunOutcome::Interrupted;
        s.message = stopped_message;
    } else if (s.engine.state == rt::EngineState::SafetyStopped) {
        s.outcome = RunOutcome::SafetyStop;
        s.message = safety_stop_message(s.engine.safety);
    }
    if (csv) settle_csv(s, *csv);
    return s;
}

void settle_csv(RunSummary& s, CsvWriter& csv) {
    s.csv = true;
    std::string csv_error;
    const bool closed = csv.close(&csv_error);
    s.csv_rows = csv.rows();
    std::string why;
    if (!closed) {
        why = csv_error;
    } else if (!s.engine.recorder.continuous) {
        why = "the CSV lost rows: " + s.engine.recorder.text();
    }
    if (why.empty()) return;
    s.engine.recorder.continuous = false;  // what csv_continuous reports: the file's rows
    if (s.outcome != RunOutcome::Completed && !s.message.empty()) why += "; and " + s.message;
    s.outcome = RunOutcome::CsvFailed;
    s.message = why;
}

namespace {

// With an observer: the rms of its estimation error per state against the true state over the
// run, and its mean NEES (about the state's dimension for a consistent filter).
void add_estimation_fields(JsonFields& json, const RunConfig& config, const RunMetrics& m) {
    if (config.observer.kind == ObserverKind::None || !m.estimated) return;
    static constexpr const char* kTwoChamber[] = {"theta_deg", "theta_dot_rad_s", "p1_Pa",
                                                  "p2_Pa",     "x_v_m",           "x_v_dot_m_s"};
    static constexpr const char* kReduced[] = {"theta_deg", "theta_dot_rad_s", "p_L_Pa", "x_v_m",
                                               "x_v_dot_m_s"};
    const bool reduced = config.plant_model == PlantKind::Reduced;
    JsonFields rms;
    for (std::size_t i = 0; i < (reduced ? 5u : 6u); ++i)
        rms.number(reduced ? kReduced[i] : kTwoChamber[i], m.estimate_rms[i]);
    json.raw("estimation_rms_error", rms.object()).number("estimation_nees_mean", m.nees_mean);
}

// An FMU plant: which, and what its steps cost in the loop (the project cannot stop a foreign
// FMU from allocating or blocking inside fmi2DoStep, so the loop measures it).
std::string plant_fmu_json(const ExternalPlantFactory& plant, const rt::EngineResult& e) {
    const StepCost& c = e.plant_step;
    JsonFields step;
    step.count("steps", c.steps)
        .number("min", c.min_us)
        .number("mean", c.mean_us)
        .number("p99", c.p99_us)
        .number("max", c.max_us);
    return JsonFields().text("fmu", plant.label()).raw("step_us", step.object()).object();
}

}  // namespace

JsonFields summary_fields(const RunConfig& config, const RunSummary& s) {
    const RunMetrics& m = s.metrics();
    const bool realtime = s.paced && s.engine.rt.realtime;
    JsonFields j;
    j.text("status", s.status ? s.status : status_name(s.outcome))
        .text("message", s.message)
        .text("controller", name_of(config.controller))
        .text("plant_model", name_of(config.plant_model))
        .text("daq", std::string(name_of(config.daq.backend)))
        .number("rms_error_deg", m.rms_error_deg)
        .number("max_error_deg", m.max_error_deg)
        .number("ss_max_error_deg", m.ss_max_error_deg)
        .number("ise_deg2_s", m.ise_deg2_s)
        .number("itae_deg_s2", m.itae_deg_s2)
        .count("endstop_hits", m.endstop_hits)
        .number("clipped_time_s", m.clipped_time_s);
    if (s.step) j.raw("step_metrics", step_metrics_json(*s.step));
    if (s.adaptation) j.raw("adaptation", *s.adaptation);
    j.count("periods", s.engine.periods)
        .number("sim_time_s", s.sim_time_s)
        .number("wall_time_s", s.engine.wall_time_s)
        .number("realtime_factor", s.realtime_factor)
        .text("mode", s.paced ? "paced" : "free-running")
        .flag("realtime", realtime)
        .text("realtime_status", s.paced ? s.engine.rt.text() : "not real-time: free-running");
    add_rig_fields(j, config, m, s.engine.faults, s.engine.safety, s.rig_parts);
    add_estimation_fields(j, config, m);
    if (s.paced) j.fields(rt::to_json_fields(s.engine.timing));
    if (s.comedi) j.raw("comedi", comedi_report_json(*s.comedi));
    if (config.plant_fmu) j.raw("plant_fmu", plant_fmu_json(*config.external_plant, s.engine));
    j.count("ring_overruns", s.engine.recorder.ring_overruns);
    if (s.csv) {
        j.count("csv_rows", s.csv_rows).flag("csv_continuous", s.engine.recorder.continuous);
    }
    return j;
}

std::string summary_json(const RunConfig& config, const RunSummary& s) {
    return summary_fields(config, s).object();
}

}  // namespace hil::app
