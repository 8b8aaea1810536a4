#pragma once

#include <array>
#include <optional>
#include <string_view>

// The units of the joint's parameters and signals as FMI 2.0 writes them (section 2.2.2): an
// ASCII name and its exponents of the SI base units. The exporter's UnitDefinitions and the
// importer's conversion of a foreign FMU's units both come from this table.
namespace hil::fmi {

// Exponents of kg, m, s, A, K, mol, cd, rad: the BaseUnit attributes, in this order.
using BaseUnitExponents = std::array<int, 8>;
inline constexpr std::array<std::string_view, 8> kBaseUnitNames = {"kg", "m",   "s",  "A",
                                                                   "K",  "mol", "cd", "rad"};

struct SiUnit {
    std::string_view project;  // as core's tables write it (UTF-8), "" for none
    std::string_view fmi;      // the FMU's unit name
    BaseUnitExponents exponents;
};

inline constexpr SiUnit kSiUnits[] = {
    {"m", "m", {0, 1, 0, 0, 0, 0, 0, 0}},
    {"m³", "m3", {0, 3, 0, 0, 0, 0, 0, 0}},
    {"m/s", "m/s", {0, 1, -1, 0, 0, 0, 0, 0}},
    {"m/s²", "m/s2", {0, 1, -2, 0, 0, 0, 0, 0}},
    {"m/A", "m/A", {0, 1, 0, -1, 0, 0, 0, 0}},
    {"kg", "kg", {1, 0, 0, 0, 0, 0, 0, 0}},
    {"kg/m³", "kg/m3", {1, -3, 0, 0, 0, 0, 0, 0}},
    {"kg·m²", "kg.m2", {1, 2, 0, 0, 0, 0, 0, 0}},
    {"Pa", "Pa", {1, -1, -2, 0, 0, 0, 0, 0}},
    {"N", "N", {1, 1, -2, 0, 0, 0, 0, 0}},
    {"N.m", "N.m", {1, 2, -2, 0, 0, 0, 0, 0}},
    {"A", "A", {0, 0, 0, 1, 0, 0, 0, 0}},
    {"rad", "rad", {0, 0, 0, 0, 0, 0, 0, 1}},
    {"rad/s", "rad/s", {0, 0, -1, 0, 0, 0, 0, 1}},
    {"s/rad", "s/rad", {0, 0, 1, 0, 0, 0, 0, -1}},
    // m³/(s·Pa) = m⁴ s kg⁻¹
    {"m³/(s·Pa)", "m3/(s.Pa)", {-1, 4, 1, 0, 0, 0, 0, 0}},
};

// The row of a unit as core writes it, or as an FMU names it; none for "-" (dimensionless).
inline const SiUnit* find_si_unit(std::string_view name) {
    for (const SiUnit& u : kSiUnits)
        if (u.project == name || u.fmi == name) return &u;
    return nullptr;
}

}  // namespace hil::fmi
