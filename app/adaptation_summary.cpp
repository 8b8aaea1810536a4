#include "adaptation_summary.h"

#include <algorithm>

#include "json_fields.h"

namespace hil::app {

AdaptationAccumulator::AdaptationAccumulator(const RunConfig& config)
    : period_s_(config.control_period_s) {
    const ControllerInfo& info = controller_info(config.controller);
    if (!info.uses_adaptation) return;
    std::size_t estimate = 0;  // the adapted signals come in controller.adaptation's order
    for (std::size_t slot = 0; slot < info.internal_signals.size(); ++slot) {
        const SignalInfo& signal = info.internal_signals[slot];
        if (!signal.adapted || estimate >= config.adaptation.range.size()) continue;
        estimates_.push_back(
            {std::string(signal.column), slot, config.adaptation.range[estimate++]});
    }
}

void AdaptationAccumulator::add(const Sample& sample) {
    for (Estimate& e : estimates_) {
        const double v = sample.internal[e.slot];
        e.final = v;
        e.min_seen = e.seen ? std::min(e.min_seen, v) : v;
        e.max_seen = e.seen ? std::max(e.max_seen, v) : v;
        e.seen = true;
        if (v <= e.bounds.min || v >= e.bounds.max) ++e.at_bound;
    }
}

std::string AdaptationAccumulator::json() const {
    JsonFields all;
    for (const Estimate& e : estimates_) {
        JsonFields one;
        one.number("final", e.final)
            .number("min_seen", e.min_seen)
            .number("max_seen", e.max_seen)
            .number("at_bound_s", static_cast<double>(e.at_bound) * period_s_)
            .flag("moved", e.max_seen != e.min_seen);
        all.raw(e.column, one.object());
    }
    return all.object();
}

}  // namespace hil::app
