#include "daq/validation.h"

#include <charconv>
#include <stdexcept>

namespace hil::daq::detail {

std::string format_value(double value) {
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

void require(bool ok, std::string_view what, std::string_view field, double value,
             std::string_view unit, std::string_view allowed) {
    if (ok) return;
    std::string message;
    message.append(what).append(": ").append(field).append(" = ").append(format_value(value));
    if (!unit.empty()) message.append(" ").append(unit);
    message.append(" is outside the allowed range ").append(allowed);
    throw std::invalid_argument(message);
}

}  // namespace hil::daq::detail
