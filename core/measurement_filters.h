#pragma once

#include <array>

#include "lowpass_filter.h"
#include "measurement.h"
#include "sensor.h"

namespace hil {

// One channel's filter as the config names it (controller.filters.CHANNEL).
struct FilterConfig {
    LowPassKind kind = LowPassKind::None;
    double cutoff_hz = 0.0;
};
using FilterConfigs = std::array<FilterConfig, kSensorCount>;  // indexed by Sensor

inline bool any_filter(const FilterConfigs& filters) {
    for (const FilterConfig& f : filters)
        if (f.kind != LowPassKind::None) return true;
    return false;
}

// The per-channel low-pass filters between the wires and the controller. With chamber
// pressures (two-chamber plant) p_L is rebuilt from the filtered p1 and p2 as
// p_L = p1 − α p2, as the DAQ rebuilds it from the sensed ones. No allocation per call.
class MeasurementFilters {
  public:
    MeasurementFilters() = default;  // no filters: apply() is the identity
    MeasurementFilters(const FilterConfigs& filters, double period_s, bool chamber_pressures,
                       double alpha);

    Measurement apply(const Measurement& seen) noexcept;
    void reset() noexcept;
    bool active() const noexcept { return active_; }

  private:
    std::array<LowPassFilter, kSensorCount> filters_{};
    bool active_ = false;
    bool rebuild_p_L_ = false;
    double alpha_ = 0.0;
};

}  // namespace hil
