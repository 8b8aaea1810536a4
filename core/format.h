#pragma once

#include <string>

namespace hil {

// printf-style formatting into a std::string (not for the real-time loop: it allocates).
[[gnu::format(printf, 1, 2)]] std::string format(const char* fmt, ...);

// The shortest decimal text that reads back as the same double ('.' whatever the locale).
std::string shortest(double value);

}  // namespace hil
