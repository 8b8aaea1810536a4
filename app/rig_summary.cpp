#include "rig_summary.h"

#include <cmath>
#include <numbers>
#include <string>

#include "core/format.h"

namespace hil::app {

double in_rule_unit(SafetyRule rule, double value) {
    const bool angle = rule == SafetyRule::ThetaMargin || rule == SafetyRule::MaxError;
    return angle ? value * 180.0 / std::numbers::pi : value;
}

namespace {

void time_or_null(JsonFields& j, const char* key, double t_s) {
    if (t_s < 0) {
        j.raw(key, "null");
    } else {
        j.number(key, t_s);
    }
}

void add_fault_fields(JsonFields& json, const RunConfig& config, const RunMetrics& m,
                      const FaultReport& faults) {
    if (has_sensor_fault(config)) {
        json.number("measured_rms_error_deg", m.measured_rms_error_deg)
            .number("measured_ss_max_error_deg", m.measured_ss_max_error_deg);
    }
    std::string list = "[";
    for (std::size_t i = 0; i < faults.faults.count; ++i) {
        const FaultSpec& f = faults.faults.items[i];
        JsonFields item;
        item.text("target", name_of(f.target))
            .text("kind", name_of(f.kind))
            .number("at_s", f.at_s)
            .number("value", f.value);
        time_or_null(item, "until_s", std::isfinite(f.until_s) ? f.until_s : -1.0);
        time_or_null(item, "effective_s", faults.times[i].effective_s);
        time_or_null(item, "cleared_s", faults.times[i].cleared_s);
        list += (i ? "," : "") + item.object();
    }
    json.raw("faults", list + "]");
}

void add_safety_fields(JsonFields& json, const SafetyReport& safety) {
    std::string list = "[";
    for (std::size_t i = 0; i < safety.count; ++i) {
        const SafetyEvent& e = safety.events[i];
        JsonFields item;
        item.number("t_s", e.t_s)
            .text("rule", name_of(e.rule))
            .number("value", in_rule_unit(e.rule, e.value))
            .number("limit", in_rule_unit(e.rule, e.limit))
            .text("reaction", name_of(e.reaction));
        list += (i ? "," : "") + item.object();
    }
    json.raw("safety_events", list + "]")
        .count("safety_events_total", safety.total)
        .count("safety_violated_periods", safety.violated_periods);
}

}  // namespace

std::string safety_stop_message(const SafetyReport& r) {
    const SafetyEvent& e = r.events[r.count ? r.count - 1 : 0];
    return format("the safety monitor stopped the run at t = %s s (%s)", shortest(e.t_s).c_str(),
                  std::string(name_of(e.rule)).c_str());
}

void add_rig_fields(JsonFields& json, const RunConfig& config, const RunMetrics& m,
                    const FaultReport& faults, const SafetyReport& safety, RigParts parts) {
    // A fault injected from the window is reported even when the config had none.
    if (!uses_real_rig(config) && faults.faults.count == 0) return;
    if (parts != RigParts::safety) add_fault_fields(json, config, m, faults);
    if (parts != RigParts::faults) add_safety_fields(json, safety);
}

}  // namespace hil::app
