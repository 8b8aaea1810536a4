#pragma once

namespace hil {

// An allowed closed interval [min, max] for a configuration value.
struct Range {
    double min;
    double max;
    bool contains(double v) const { return v >= min && v <= max; }  // false for NaN
};

inline constexpr Range kGainRange{0.0, 1e6};

}  // namespace hil
