#include "measurement_filters.h"

namespace hil {

MeasurementFilters::MeasurementFilters(const FilterConfigs& filters, double period_s,
                                       bool chamber_pressures, double alpha)
    : active_(any_filter(filters)), alpha_(alpha) {
    for (int i = 0; i < kSensorCount; ++i) {
        const FilterConfig& f = filters[static_cast<std::size_t>(i)];
        if (f.kind != LowPassKind::None)
            filters_[static_cast<std::size_t>(i)] = LowPassFilter(f.kind, f.cutoff_hz, period_s);
    }
    const auto filtered = [&](Sensor s) {
        return filters[static_cast<std::size_t>(s)].kind != LowPassKind::None;
    };
    rebuild_p_L_ = chamber_pressures && (filtered(Sensor::p1) || filtered(Sensor::p2));
}

Measurement MeasurementFilters::apply(const Measurement& seen) noexcept {
    if (!active_) return seen;
    Measurement out = seen;
    for (int i = 0; i < kSensorCount; ++i) {
        LowPassFilter& f = filters_[static_cast<std::size_t>(i)];
        if (f.kind() == LowPassKind::None) continue;
        const auto sensor = static_cast<Sensor>(i);
        set_sensor_value(out, sensor, f.filter(sensor_value(seen, sensor)));
    }
    if (rebuild_p_L_) out.p_L_pa = out.p1_pa - alpha_ * out.p2_pa;
    return out;
}

void MeasurementFilters::reset() noexcept {
    for (LowPassFilter& f : filters_) f.reset();
}

}  // namespace hil
