#include "sg/io/scene_dump.hpp"

#include <charconv>
#include <cmath>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

namespace sg {
namespace {

// Shortest round-trip form; JSON has no NaN or infinity, so those print as null.
template <typename T>
void appendNumber(std::string& out, T value) {
    if (!std::isfinite(value)) {
        out += "null";
        return;
    }
    char text[32];
    const auto result = std::to_chars(text, text + sizeof text, value);
    out.append(text, result.ptr);
}

template <typename... T>
void appendArray(std::string& out, T... values) {
    out += '[';
    const char* separator = "";
    ((out += separator, appendNumber(out, values), separator = ", "), ...);
    out += ']';
}

void appendNode(std::string& out, const Transform& node) {
    const glm::vec3 p = node.localPosition();
    const glm::quat r = node.localRotation();
    const glm::vec3 s = node.localScale();
    const glm::mat4 m = node.localToWorldMatrix();
    out += R"(  {"path": )";
    // Names are free-form bytes; invalid UTF-8 is replaced rather than thrown on.
    out +=
        nlohmann::json(node.path()).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    out += R"(, "local": {"position": )";
    appendArray(out, p.x, p.y, p.z);
    out += R"(, "rotation": )";
    appendArray(out, r.x, r.y, r.z, r.w);
    out += R"(, "scale": )";
    appendArray(out, s.x, s.y, s.z);
    out += R"(}, "world": [)";
    for (int column = 0; column < 4; ++column) {
        for (int row = 0; row < 4; ++row) {
            if (column + row > 0)
                out += ", ";
            appendNumber(out, m[column][row]);
        }
    }
    out += "]}";
}

}  // namespace

std::string dumpSceneJson(Scene& scene) {
    std::string out = R"({"time": )";
    appendNumber(out, scene.time());
    out += R"(, "nodes": [)";
    const char* separator = "\n";
    for (Transform node : scene.transforms().hierarchyOrder()) {
        out += separator;
        appendNode(out, node);
        separator = ",\n";
    }
    out += "\n]}\n";
    return out;
}

}  // namespace sg
