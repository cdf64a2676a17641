// Test support for the scene-file tests: a scene file in a string, and the ParseError message
// that loading it gives.
#pragma once

#include <ostream>
#include <string>

#include "sg/core/error.hpp"

namespace sg::test {

inline std::string sceneFileWithNodes(const std::string& nodes, const std::string& more = "") {
    return R"({"format": "sg-scene", "version": 1, "nodes": )" + nodes + more + "}";
}

// A row of the tables of files that must not load.
struct SceneFileErrorCase {
    const char* name;
    std::string json;
    std::string message;  // without the leading "test.json: "
};

// What gtest prints for a failed row: its name, rather than the struct's bytes.
inline void PrintTo(const SceneFileErrorCase& c, std::ostream* os) {
    *os << c.name;
}

// The message of the ParseError that load() throws, or what happened instead.
template <typename Load>
std::string parseErrorOf(Load&& load) {
    try {
        load();
    } catch (const Error& e) {
        if (e.code() != ErrorCode::ParseError)
            return "not a ParseError: " + std::string(e.what());
        return e.what();
    }
    return "loaded without an error";
}

}  // namespace sg::test
