// Numbers in error messages: the shortest text that reads back as the same double ("0.1", "-1",
// "nan"), so a message shows the value the caller passed, not std::to_string's six decimals.
#pragma once

#include <charconv>
#include <string>

namespace sg::detail {

inline std::string numberText(double value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
    return std::string(buffer, result.ptr);
}

// The shortest text that reads back as the same float ("1e+30", not 1.0000000150474662e+30).
inline std::string floatText(float value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
    return std::string(buffer, result.ptr);
}

}  // namespace sg::detail
