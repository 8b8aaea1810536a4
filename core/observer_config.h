#pragma once

#include <array>
#include <limits>

#include "enum_names.h"
#include "sensor.h"

namespace hil {

enum class ObserverKind { None, Ekf };
inline constexpr EnumName<ObserverKind> kObserverKindNames[] = {
    {ObserverKind::None, "none", "None"},
    {ObserverKind::Ekf, "ekf", "Extended Kalman filter"},
};
constexpr EnumNames<ObserverKind> enum_names(ObserverKind) { return kObserverKindNames; }

// observer.* of a config. Noise figures are standard deviations in SI units: process noise per
// state and per control period (the model's error over one period), measurement noise per
// sensor (NaN: not given, the caller fills in the DAQ channel's noise).
struct ObserverConfig {
    ObserverKind kind = ObserverKind::None;
    std::array<bool, kSensorCount> sensed{};  // indexed by Sensor
    // In the model's state order: θ, θ̇, p1, p2, x_v, ẋ_v (two-chamber, these defaults); the
    // reduced model's θ, θ̇, p_L, x_v, ẋ_v take kReducedProcessNoise.
    std::array<double, 6> process_noise{1e-7, 1e-4, 2e3, 2e3, 1e-8, 1e-5};
    std::array<double, kSensorCount> measurement_noise{
        std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
        std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
        std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
        std::numeric_limits<double>::quiet_NaN()};
    // The σ assumed where measurement_noise has none: the DAQ channel's (app/ fills it from the
    // card and daq.ai_noise_V); these defaults are a 16-bit ±10 V channel's quantisation
    // (step/√12 = 88 µV) on the standard wiring scales (daq/channel_map.h).
    std::array<double, kSensorCount> default_measurement_noise{1.38e-5, 8.8e-5, 220.0,  220.0,
                                                               220.0,   2.9e-9, 1.84e-6};
    int substeps = 10;  // RK4 sub-steps of the prediction over one period

    bool senses(Sensor s) const { return sensed[static_cast<std::size_t>(s)]; }
};

// The reduced model's default process noise: the two-chamber figures of the same states.
inline constexpr std::array<double, 6> kReducedProcessNoise{1e-7, 1e-4, 2e3, 1e-8, 1e-5, 0.0};

}  // namespace hil
