#pragma once

#include <numbers>

#include "range.h"

// The one place for angle units (docs/model.md, "Units": SI inside, degrees only where a person
// reads or types them: configs, CSVs, summaries, the window).
namespace hil {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDegPerRad = 180.0 / kPi;
inline constexpr double kRadPerDeg = kPi / 180.0;

// Every pressure a config names is checked by one of these two rules, wherever it is typed
// (the supply's step and CSV, the safety limits, a pressure sensor's faults): an absolute
// pressure (the supply, p1, p2) or a change or difference of pressures (a step's amplitude,
// p_L, a sensor's offset or drift). 100 MPa is four times the sensors' 25 MPa span.
inline constexpr Range kPressureRange{0.0, 1e8};         // Pa
inline constexpr Range kPressureChangeRange{-1e8, 1e8};  // Pa

}  // namespace hil
