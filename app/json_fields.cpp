#include "json_fields.h"

#include "core/format.h"

namespace hil::app {

std::string json_escaped(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (c == '\n') {
            out += "\\n";
        } else if (c == '\r') {
            out += "\\r";
        } else if (c == '\t') {
            out += "\\t";
        } else if (byte < 0x20) {
            out += format("\\u%04x", static_cast<unsigned>(byte));
        } else {
            out += c;
        }
    }
    return out;
}

JsonFields& JsonFields::key(std::string_view key) {
    if (!body_.empty()) body_ += ',';
    body_ += '"';
    body_ += key;
    body_ += "\":";
    return *this;
}

JsonFields& JsonFields::text(std::string_view k, std::string_view value) {
    key(k);
    body_ += '"' + json_escaped(value) + '"';
    return *this;
}

JsonFields& JsonFields::number(std::string_view k, double value) {
    key(k);
    body_ += shortest(value);
    return *this;
}

JsonFields& JsonFields::count(std::string_view k, std::uint64_t value) {
    key(k);
    body_ += std::to_string(value);
    return *this;
}

JsonFields& JsonFields::flag(std::string_view k, bool value) {
    key(k);
    body_ += value ? "true" : "false";
    return *this;
}

JsonFields& JsonFields::raw(std::string_view k, std::string_view json) {
    key(k);
    body_ += json;
    return *this;
}

JsonFields& JsonFields::fields(std::string_view json_fields) {
    if (json_fields.empty()) return *this;
    if (!body_.empty()) body_ += ',';
    body_ += json_fields;
    return *this;
}

}  // namespace hil::app
