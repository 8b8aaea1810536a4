#pragma once

#include <string>
#include <string_view>

namespace hil::daq::detail {

// Formats a double for messages: shortest form that reads back the same value.
std::string format_value(double value);

// Throws std::invalid_argument("<what>: <field> = <value> <unit> is outside the allowed range
// <range>") unless ok. `what` names the object (e.g. "channel 'theta'").
void require(bool ok, std::string_view what, std::string_view field, double value,
             std::string_view unit, std::string_view allowed);

}  // namespace hil::daq::detail
