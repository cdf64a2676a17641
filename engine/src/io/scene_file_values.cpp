#include "io/scene_file_values.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <string_view>

#include <glm/mat4x4.hpp>

#include "core/in_quotes.hpp"
#include "sg/core/ascii_case.hpp"
#include "sg/math/angle.hpp"
#include "sg/math/axis_angle.hpp"
#include "sg/math/euler.hpp"
#include "sg/math/quaternion.hpp"

namespace sg::scenefile {
namespace {

using json::JsonObject;
using json::JsonValue;

struct NamedColor {
    std::string_view name;
    glm::vec3 value;
};

// Unity's Color constants, so that a lecture's Color.yellow is the same yellow here. Sorted by
// name: the error message lists them in this order.
constexpr std::array kNamedColors = {
    NamedColor{"black", {0.0f, 0.0f, 0.0f}},   NamedColor{"blue", {0.0f, 0.0f, 1.0f}},
    NamedColor{"cyan", {0.0f, 1.0f, 1.0f}},    NamedColor{"gray", {0.5f, 0.5f, 0.5f}},
    NamedColor{"green", {0.0f, 1.0f, 0.0f}},   NamedColor{"grey", {0.5f, 0.5f, 0.5f}},
    NamedColor{"magenta", {1.0f, 0.0f, 1.0f}}, NamedColor{"red", {1.0f, 0.0f, 0.0f}},
    NamedColor{"white", {1.0f, 1.0f, 1.0f}},   NamedColor{"yellow", {1.0f, 0.92f, 0.016f}},
};

constexpr std::array<std::string_view, 3> kRotationForms = {"euler", "quat", "axis"};

// The object's "unit" (degrees when absent).
AngleUnit angleUnit(JsonObject& rotation) {
    const std::optional<JsonValue> unit = rotation.get("unit");
    if (!unit)
        return AngleUnit::Degrees;
    const std::string name = unit->string();
    // In any case, as the order and frame beside it are (parseEulerOrder(), parseEulerFrame()).
    if (equalsIgnoringAsciiCase(name, "deg"))
        return AngleUnit::Degrees;
    if (equalsIgnoringAsciiCase(name, "rad"))
        return AngleUnit::Radians;
    unit->fail("unknown unit " + inQuotes(name) + " (expected deg or rad)");
}

std::string orderNames() {
    std::string out;
    for (EulerOrder order : kAllEulerOrders) {
        out += (out.empty() ? "" : ", ") + std::string(eulerOrderName(order));
    }
    return out;
}

// Computed in double and rounded to float once, as a quaternion: each angle as the file gives
// it, its whole turns dropped, then the rotation.
glm::quat readEuler(JsonObject& rotation) {
    const JsonValue anglesValue = rotation.require("euler");
    const AngleUnit unit = angleUnit(rotation);
    const glm::dvec3 angles = readAngles(anglesValue, unit);
    const std::optional<JsonValue> orderValue = rotation.get("order");
    const std::optional<JsonValue> frameValue = rotation.get("frame");
    if (!orderValue) {
        if (frameValue) {
            frameValue->fail(
                "needs an \"order\" too; without one the angles are Unity's (x, y, z)");
        }
        // Unity's Quaternion.Euler(x, y, z) is extrinsic ZXY (z, x, y), as unityEuler() builds.
        return glm::quat(
            unit == AngleUnit::Degrees
                ? unityEulerToQuat(angles)
                : toQuat(EulerAngles<double>{{angles.z, angles.x, angles.y}, kUnityEuler}));
    }
    const std::string orderName = orderValue->string();
    const std::optional<EulerOrder> order = parseEulerOrder(orderName);
    if (!order) {
        orderValue->fail("unknown Euler order " + inQuotes(orderName) + " (expected one of " +
                         orderNames() + ")");
    }
    if (!frameValue) {
        rotation.fail("frame",
                      "missing: an \"order\" needs its \"frame\" (extrinsic or intrinsic)");
    }
    const std::string frameName = frameValue->string();
    const std::optional<EulerFrame> frame = parseEulerFrame(frameName);
    if (!frame) {
        frameValue->fail("unknown frame " + inQuotes(frameName) +
                         " (expected extrinsic or intrinsic)");
    }
    const EulerConvention convention{*order, *frame};
    return glm::quat(unit == AngleUnit::Degrees ? eulerDegreesToQuat(angles, convention)
                                                : toQuat(EulerAngles<double>{angles, convention}));
}

// A huge (3e38) or tiny (1e-40, 1e-50) but finite quaternion, axis or behaviour direction is
// divided by its largest magnitude, so that any non-zero one loads: sg::normalize() takes huge
// ones but calls one with |q|^2 below the smallest normal float degenerate, and a component below
// the smallest float (1.4e-45) would round to 0. So the division is made on the doubles the file
// gives (each in float's range, as every number), before the rounding to float. Vectors whose
// squares fit are kept bit for bit.
template <std::size_t N>
std::array<float, N> largestToOne(const JsonValue& value) {
    const std::vector<JsonValue> items = value.array(N);
    std::array<double, N> v{};
    double largest = 0.0;
    for (std::size_t i = 0; i < N; ++i) {
        items[i].number();  // refuses what overflows a float
        v[i] = items[i].doubleNumber();
        largest = std::max(largest, std::abs(v[i]));
    }
    const bool divide = largest > 0.0 && (largest > 1e18 || largest < 1e-18);
    std::array<float, N> out{};
    for (std::size_t i = 0; i < N; ++i)
        out[i] = float(divide ? v[i] / largest : v[i]);
    return out;
}

glm::quat readQuat(JsonObject& rotation) {
    const JsonValue value = rotation.require("quat");
    const auto q = largestToOne<4>(value);
    bool degenerate = false;
    const glm::quat unit = sg::normalize(quatXYZW(q[0], q[1], q[2], q[3]), &degenerate);
    if (degenerate)
        value.fail("zero quaternion: it has no rotation");
    return unit;
}

glm::quat readAxisAngle(JsonObject& rotation) {
    const JsonValue axis = rotation.require("axis");
    const auto a = largestToOne<3>(axis);  // toQuat() takes any finite non-zero length
    const glm::vec3 direction(a[0], a[1], a[2]);
    const JsonValue angleValue = rotation.require("angle");
    const AngleUnit unit = angleUnit(rotation);
    const double angle = readAngle(angleValue, unit);
    bool degenerate = false;
    const glm::dquat q = unit == AngleUnit::Degrees
                             ? axisAngleDegreesToQuat(glm::dvec3(direction), angle, &degenerate)
                             : toQuat(AxisAngle<double>{glm::dvec3(direction), angle}, &degenerate);
    if (degenerate)
        axis.fail("zero axis: it has no direction");
    return glm::quat(q);
}

TRS<float> readMatrix(JsonObject& node) {
    const JsonValue value = node.require("matrix");
    for (std::string_view key : {"position", "rotation", "scale"}) {
        if (node.get(key)) {
            value.fail("cannot be combined with \"" + std::string(key) +
                       "\": give a matrix or position/rotation/scale");
        }
    }
    const auto numbers = value.numbers<16>();
    glm::mat4 m;
    for (int column = 0; column < 4; ++column) {
        for (int row = 0; row < 4; ++row)
            m[column][row] = numbers[std::size_t(column * 4 + row)];
    }
    const TrsDecomposition<float> d = decompose(m);
    // The numbers are finite floats (numbers<16>() checked), so NonFinite is a scale or the
    // translation that only taken apart lies beyond float's range: a column (3e38, 3e38, 0).
    if (d.status == TrsStatus::NonFinite)
        value.fail(
            "taken apart into translation, rotation and scale, the matrix overflows 32-bit floats");
    if (!d)
        value.fail("not a translation-rotation-scale: " + std::string(trsStatusMessage(d.status)));
    return d.trs;
}

}  // namespace

double readAngle(const JsonValue& value, AngleUnit unit) {
    static_assert(kMaxInputAngleDegrees == 1e9, "the message states the limit");
    const double angle = value.doubleNumber();
    const bool degrees = unit == AngleUnit::Degrees;
    if (std::abs(angle) > (degrees ? kMaxInputAngleDegrees : kMaxInputAngleRadians)) {
        // `sg rotation`'s wording, so that the two tools refuse the same angles alike (the number
        // is written as the file's JSON has it).
        value.fail("angle " + value.json().dump() +
                   (degrees ? " degrees is beyond 1e9 degrees"
                            : " radians is beyond 17453292.519943297 radians (1e9 degrees)") +
                   ", too large to be meaningful");
    }
    return angle;
}

glm::dvec3 readAngles(const JsonValue& value, AngleUnit unit) {
    const std::vector<JsonValue> items = value.array(3);
    return {readAngle(items[0], unit), readAngle(items[1], unit), readAngle(items[2], unit)};
}

glm::vec3 readColor(const JsonValue& value) {
    if (value.json().is_string()) {
        const std::string name = value.string();
        std::string names;
        for (const NamedColor& c : kNamedColors) {
            if (c.name == name)
                return c.value;
            names += (names.empty() ? "" : ", ") + std::string(c.name);
        }
        value.fail("unknown colour " + inQuotes(name) + " (expected [r, g, b] or one of " + names +
                   ")");
    }
    if (!value.json().is_array()) {
        value.fail("expected a colour ([r, g, b] or a name), got " +
                   std::string(json::describeKind(value.json())));
    }
    const std::vector<JsonValue> channels = value.array(3);
    glm::vec3 color;
    for (int i = 0; i < 3; ++i) {
        color[i] = channels[std::size_t(i)].number();
        if (!(color[i] >= 0.0f && color[i] <= 1.0f)) {
            channels[std::size_t(i)].fail(
                "colour channel " + channels[std::size_t(i)].json().dump() + " is outside 0..1");
        }
    }
    return color;
}

glm::quat readRotation(const JsonValue& value) {
    JsonObject rotation(value);
    std::string given;
    int count = 0;
    for (std::string_view form : kRotationForms) {
        if (!rotation.contains(form))
            continue;
        given += (given.empty() ? "\"" : " and \"") + std::string(form) + "\"";
        ++count;
    }
    if (count != 1) {
        value.fail("give exactly one of \"euler\", \"quat\" or \"axis\"" +
                   (count == 0 ? std::string() : ", not " + given));
    }
    glm::quat q;
    if (rotation.contains("euler")) {
        q = readEuler(rotation);
    } else if (rotation.contains("quat")) {
        q = readQuat(rotation);
    } else {
        q = readAxisAngle(rotation);
    }
    rotation.finish();
    return q;
}

glm::vec3 readDirection(const JsonValue& value) {
    const auto v = largestToOne<3>(value);
    return {v[0], v[1], v[2]};
}

glm::vec3 readScale(const JsonValue& value) {
    // A scale the file gives as non-zero but that rounds to a float zero (1e-50) would hide the
    // subtree as a zero scale does, and the first frame that moves a node below it would fail
    // blaming a zero scale the file does not have: as for products that round so
    // (SceneBuilder::checkWorldMatrices), an error at load.
    const auto factor = [](const JsonValue& v) {
        const float f = v.number();
        if (f == 0.0f && v.doubleNumber() != 0.0) {
            v.fail(
                "scale " + v.json().dump() +
                " rounds to 0 as a 32-bit float, which would hide the subtree (write 0 for that)");
        }
        return f;
    };
    if (value.json().is_number())
        return glm::vec3(factor(value));
    if (!value.json().is_array()) {
        value.fail("expected a number or [x, y, z], got " +
                   std::string(json::describeKind(value.json())));
    }
    const std::vector<JsonValue> items = value.array(3);
    return {factor(items[0]), factor(items[1]), factor(items[2])};
}

TRS<float> readLocalTransform(JsonObject& node) {
    if (node.contains("matrix"))
        return readMatrix(node);
    TRS<float> trs;
    if (const auto position = node.get("position"))
        trs.translation = position->vec3();
    if (const auto rotation = node.get("rotation"))
        trs.rotation = readRotation(*rotation);
    if (const auto scale = node.get("scale"))
        trs.scale = readScale(*scale);
    node.get("matrix");  // known here too, so an unknown-key message lists it
    return trs;
}

}  // namespace sg::scenefile
