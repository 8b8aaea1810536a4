#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace hil::app {

// One JSON object written field by field, in the order added (the summaries' writer).
// Numbers are shortest round-trip doubles, so a value reads back exactly.
class JsonFields {
  public:
    JsonFields& text(std::string_view key, std::string_view value);  // a quoted, escaped string
    JsonFields& number(std::string_view key, double value);
    JsonFields& count(std::string_view key, std::uint64_t value);
    JsonFields& flag(std::string_view key, bool value);
    // A value already in JSON (an object, an array, null).
    JsonFields& raw(std::string_view key, std::string_view json);
    // Fields already in JSON ("a":1,"b":2), e.g. rt::to_json_fields or another JsonFields.
    JsonFields& fields(std::string_view json_fields);

    const std::string& body() const { return body_; }  // the fields without braces
    std::string object() const { return "{" + body_ + "}"; }

  private:
    JsonFields& key(std::string_view key);
    std::string body_;
};

// `text` as the inside of a JSON string: the quote, the backslash and every control character
// escaped, so that a summary stays one line of valid JSON whatever a message or path holds.
std::string json_escaped(std::string_view text);

}  // namespace hil::app
