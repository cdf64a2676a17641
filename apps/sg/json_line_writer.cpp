#include "json_line_writer.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

namespace sg::tool {

void JsonLineWriter::separate() {
    if (needsComma_)
        text_ += ',';
    needsComma_ = true;
}

JsonLineWriter& JsonLineWriter::key(std::string_view name) {
    separate();
    text_ += '"';
    text_ += name;
    text_ += "\":";
    needsComma_ = false;
    return *this;
}

JsonLineWriter& JsonLineWriter::number(double value) {
    separate();
    if (!std::isfinite(value)) {
        text_ += "null";
        return *this;
    }
    // -0 (a sign flip of a zero component, say) means nothing in a rotation: write it as 0.
    if (value == 0.0)
        value = 0.0;
    char buffer[32];
    const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
    const std::string_view digits(buffer, error == std::errc() ? std::size_t(end - buffer) : 0);
    text_ += digits;
    // An integral value prints as "2": add ".0" so it still reads as a floating-point
    // number, as nlohmann writes it (exponent forms such as "1e-07" already do).
    if (digits.find_first_of(".e") == std::string_view::npos)
        text_ += ".0";
    return *this;
}

JsonLineWriter& JsonLineWriter::numbers(std::initializer_list<double> values) {
    beginArray();
    for (double value : values)
        number(value);
    return endArray();
}

JsonLineWriter& JsonLineWriter::rawValue(std::string_view json) {
    separate();
    text_ += json;
    return *this;
}

JsonLineWriter& JsonLineWriter::beginArray() {
    separate();
    text_ += '[';
    needsComma_ = false;
    return *this;
}

JsonLineWriter& JsonLineWriter::endArray() {
    text_ += ']';
    needsComma_ = true;
    return *this;
}

JsonLineWriter& JsonLineWriter::beginObject() {
    separate();
    text_ += '{';
    needsComma_ = false;
    return *this;
}

JsonLineWriter& JsonLineWriter::endObject() {
    text_ += '}';
    needsComma_ = true;
    return *this;
}

std::string JsonLineWriter::finish() && {
    text_ += '}';
    return std::move(text_);
}

}  // namespace sg::tool
