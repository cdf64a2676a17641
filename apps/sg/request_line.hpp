// apps/sg/request_line.hpp: one `sg rotation` request line parsed as JSON, within the tool's
// limits, before any field is looked at.
//
// Refused, each with a message naming where: a NUL byte, nesting deeper than
// kMaxRequestDepth arrays and objects, and a key given twice in one object (nlohmann would keep
// the last one silently). The parser is nlohmann's SAX parser, which does not recurse, feeding a
// document builder that stops at the depth cap, so no line can exhaust the stack, however it
// nests; and the echo of a capped document recurses at most kMaxRequestDepth deep.
//
// The top-level "id" is kept as the JSON text to echo: a number as written (so that
// 12345678901234567890123 comes back as such, not as a double; only the integer -0 cannot be
// told from 0, as nlohmann passes integers without their text), anything else as nlohmann
// prints it. Numbers inside an array or object id are echoed as nlohmann prints them
// (integers beyond 64 bits as doubles).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace sg::tool {

// Arrays and objects nested in one request line, the line's own object included.
inline constexpr std::size_t kMaxRequestDepth = 64;

struct RequestLine {
    nlohmann::ordered_json json;  // the document; null when `error` is set
    std::string id = "null";      // the top-level "id" as JSON text to echo ("null" when absent)
    std::string error;            // why the line was refused; empty when it parsed
};

RequestLine parseRequestLine(std::string_view line);

// Echoed ids and quoted user text may hold invalid UTF-8: replaced rather than thrown on.
std::string dumpJsonLine(const nlohmann::ordered_json& json);

}  // namespace sg::tool
