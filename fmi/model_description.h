#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fmi/si_units.h"

// What HIL Bench reads of a foreign FMU's modelDescription.xml (FMI 2.0 section 2.2), parsed
// with libxml2. Only what an importer of a Co-Simulation plant needs.
namespace hil::fmi {

// A unit's BaseUnit: value_in_base = factor * value + offset, in these exponents.
struct UnitDefinition {
    BaseUnitExponents exponents{};
    double factor = 1.0;
    double offset = 0.0;
    bool has_base = false;  // a Unit element without BaseUnit names a unit, nothing more
};

struct ScalarVariable {
    std::string name;
    unsigned value_reference = 0;
    std::string causality = "local";  // parameter, calculatedParameter, input, output, local, ...
    std::string variability = "continuous";
    std::string type;  // Real, Integer, Boolean, String, Enumeration
    std::string unit;  // Real only; may come from a declaredType
    std::optional<double> start, min, max;
    std::string description;
};

struct ModelDescription {
    std::string fmi_version;
    std::string model_name;
    std::string guid;
    std::string cs_model_identifier;  // empty: no CoSimulation element
    bool has_model_exchange = false;
    bool can_handle_variable_step = false;
    std::map<std::string, UnitDefinition> units;
    std::vector<ScalarVariable> variables;

    const ScalarVariable* find(const std::string& name) const;
};

// The modelDescription's bytes parsed, or the reason it is refused (not well-formed XML, not
// FMI 2.0, a ScalarVariable without a name or value reference) in *error.
std::optional<ModelDescription> parse_model_description(const std::string& xml, std::string* error);

}  // namespace hil::fmi
