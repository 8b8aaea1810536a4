#include "step_response_summary.h"

#include <cmath>

#include "json_fields.h"

namespace hil::app {

bool reports_step_metrics(const RunConfig& config) {
    const WaveShape& shape = config.reference.shape;
    // open_loop_sine holds θ_d = 0 as a "step" of 0°: no step, and no controller following it.
    return (shape.kind == WaveKind::Step || shape.kind == WaveKind::Square) &&
           shape.amplitude != 0.0 && config.controller != ControllerKind::OpenLoop &&
           config.controller != ControllerKind::Replay;
}

std::string step_metrics_json(const StepResponse& m) {
    JsonFields j;
    j.flag("valid", m.valid);
    if (!m.valid) return j.object();
    auto value = [&j](const char* key, double v) {
        if (std::isfinite(v)) {
            j.number(key, v);
        } else {
            j.raw(key, "null");
        }
    };
    value("step_t_s", m.step_t_s);
    value("step_deg", m.step_deg);
    value("rise_time_s", m.rise_time_s);
    value("overshoot_pct", m.overshoot_pct);
    value("settling_time_s", m.settling_time_s);
    value("ss_error_deg", m.ss_error_deg);
    return j.object();
}

}  // namespace hil::app
