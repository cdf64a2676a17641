#include "rotation_request.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "json_line_writer.hpp"
#include "request_line.hpp"
#include "sg/core/ascii_case.hpp"
#include "sg/math/angle.hpp"
#include "sg/math/axis_angle.hpp"
#include "sg/math/euler.hpp"
#include "sg/math/quaternion.hpp"
#include "sg/math/rotation_matrix.hpp"
#include "tool_output.hpp"

namespace sg::tool {
namespace {

using Json = nlohmann::ordered_json;
using Quat = glm::dquat;

// sg::normalize() refuses a quaternion whose squared length is below the smallest normal double.
constexpr const char* kSmallestNormalText = "2.2250738585072014e-308";

// A request error: the message names the field. Thrown inside this file only.
struct RequestError {
    std::string message;
};

[[noreturn]] void fail(std::string message) {
    throw RequestError{std::move(message)};
}

// "field 'value.axis[1]'": a field's whole path inside the quotes, as request_line.cpp spells
// the fields its own errors name.
std::string field(const std::string& path) {
    return "field '" + path + "'";
}

enum class Unit { Degrees, Radians };

// An input angle (or a rotation vector's length) beyond kMaxAngleDegrees is refused: it has lost
// the digits that set its rotation (sg/math/angle.hpp, kMaxInputAngleDegrees, says why).
static_assert(kMaxAngleDegrees == 1e9, "kMaxAngleText states it");
constexpr const char* kMaxAngleText = "1e9 degrees";
constexpr double kMaxAngleRadians = kMaxInputAngleRadians;  // 17453292.519943297

// "beyond 1e9 degrees" or "beyond 17453292.519943297 radians (1e9 degrees)", in the messages.
std::string angleLimitText(Unit unit) {
    if (unit == Unit::Degrees)
        return std::string("beyond ") + kMaxAngleText;
    return "beyond " + numberText(kMaxAngleRadians) + " radians (" + kMaxAngleText + ")";
}

// `what` (e.g. "angle 1e+300 degrees") is too large: the error for `where`.
[[noreturn]] void failTooLarge(const std::string& where, const std::string& what, Unit unit) {
    fail(where + ": " + what + " is " + angleLimitText(unit) +
         ", too large to be meaningful (see sg rotation --help)");
}

double checkedAngle(double angle, Unit unit, const std::string& where) {
    const double limit = unit == Unit::Degrees ? kMaxAngleDegrees : kMaxAngleRadians;
    if (std::abs(angle) > limit) {
        failTooLarge(
            where, "angle " + numberText(angle) + (unit == Unit::Degrees ? " degrees" : " radians"),
            unit);
    }
    return angle;
}

double fromRadians(double angle, Unit unit) {
    return unit == Unit::Degrees ? degrees(angle) : angle;
}

const Json* optionalField(const Json& request, const char* name) {
    auto it = request.find(name);
    return it == request.end() ? nullptr : &*it;
}

// Throws naming the first key of `object` that is not among `names` ("id, from, value, to,
// order, frame or unit" in the message).
void allowOnly(const Json& object, std::initializer_list<std::string_view> names,
               const std::string& where) {
    for (const auto& [key, value] : object.items()) {
        if (std::find(names.begin(), names.end(), key) != names.end())
            continue;
        std::string expected;
        for (std::size_t i = 0; i < names.size(); ++i) {
            if (i > 0)
                expected += i + 1 == names.size() ? " or " : ", ";
            expected += names.begin()[i];
        }
        fail(where + "unknown key '" + key + "' (expected " + expected + ")");
    }
}

std::string stringField(const Json& request, const char* name, const char* fallback) {
    const Json* field = optionalField(request, name);
    if (field == nullptr)
        return fallback;
    if (!field->is_string())
        fail(std::string("field '") + name + "': expected a string");
    return field->get<std::string>();
}

EulerOrder parseOrder(std::string_view text, std::string_view where) {
    if (auto order = parseEulerOrder(text))
        return *order;
    fail(std::string(where) + ": unknown Euler order '" + std::string(text) +
         "' (expected XYZ, XZY, YXZ, YZX, ZXY, ZYX, XYX, XZX, YXY, YZY, ZXZ or ZYZ)");
}

EulerFrame parseFrame(std::string_view text, std::string_view where) {
    if (auto frame = parseEulerFrame(text))
        return *frame;
    fail(std::string(where) + ": unknown frame '" + std::string(text) +
         "' (expected extrinsic or intrinsic)");
}

// Names a request chooses among (forms, targets, orders, frames, units) match in any case, as the
// engine's Euler order, frame and key names do: no two differ in case alone, and "ZXY" next to
// "deg" in one target leaves a learner guessing which case each part wants. Keys stay as JSON
// has them, case-sensitive. ASCII only: a byte beyond it matches no name anyway.
Unit parseUnit(std::string_view text, std::string_view where) {
    const std::string unit = asciiLowerCase(text);
    if (unit == "deg")
        return Unit::Degrees;
    if (unit == "rad")
        return Unit::Radians;
    fail(std::string(where) + ": unknown unit '" + std::string(text) + "' (expected deg or rad)");
}

double finiteNumber(const Json& value, const std::string& path) {
    if (!value.is_number())
        fail(field(path) + ": expected a number");
    const double number = value.get<double>();
    if (!std::isfinite(number))
        fail(field(path) + ": not a finite number");
    return number;
}

template <std::size_t N>
std::array<double, N> numberArray(const Json& value, const std::string& path) {
    if (!value.is_array() || value.size() != N) {
        fail(field(path) + ": expected an array of " + std::to_string(N) + " numbers");
    }
    std::array<double, N> numbers{};
    for (std::size_t i = 0; i < N; ++i) {
        numbers[i] = finiteNumber(value[i], path + "[" + std::to_string(i) + "]");
    }
    return numbers;
}

glm::dvec3 vec3(const std::array<double, 3>& a) {
    return {a[0], a[1], a[2]};
}

// The three angles of "value", each within the limit.
std::array<double, 3> threeAngles(const Json& value, Unit unit) {
    const auto a = numberArray<3>(value, "value");
    for (std::size_t i = 0; i < a.size(); ++i)
        checkedAngle(a[i], unit, field("value[" + std::to_string(i) + "]"));
    return a;
}

Quat parseEuler(const Json& request, const Json& value) {
    const EulerOrder order = parseOrder(stringField(request, "order", "ZXY"), "field 'order'");
    const EulerFrame frame =
        parseFrame(stringField(request, "frame", "extrinsic"), "field 'frame'");
    const Unit unit = parseUnit(stringField(request, "unit", "deg"), "field 'unit'");
    const glm::dvec3 a = vec3(threeAngles(value, unit));
    const EulerConvention convention{order, frame};
    return unit == Unit::Degrees ? eulerDegreesToQuat(a, convention)
                                 : toQuat(EulerAngles<double>{a, convention});
}

// Unity's Quaternion.Euler(x, y, z), in degrees: extrinsic ZXY (z, x, y), as unityEuler() and
// scene files read it, so that a learner types the lecture's numbers as they stand.
Quat parseUnity(const Json& value) {
    return unityEulerToQuat(vec3(threeAngles(value, Unit::Degrees)));
}

Quat parseQuat(const Json& value) {
    const auto a = numberArray<4>(value, "value");
    bool degenerate = false;
    const Quat q = sg::normalize(quatXYZW(a[0], a[1], a[2], a[3]), &degenerate);
    if (degenerate)
        fail(std::string("field 'value': zero-length quaternion (x*x + y*y + z*z + w*w below ") +
             kSmallestNormalText + ")");
    return q;
}

Quat parseMatrix(const Json& value) {
    if (!value.is_array() || value.size() != 3)
        fail("field 'value': expected three rows");
    glm::dmat3 m(1.0);
    for (int row = 0; row < 3; ++row) {
        const auto r = numberArray<3>(value[row], "value[" + std::to_string(row) + "]");
        for (int col = 0; col < 3; ++col)
            m[col][row] = r[col];
    }
    // 1e-6 accepts matrices printed with 7 significant digits, as most tools print floats.
    if (!isRotationMatrix(m, 1e-6)) {
        fail("field 'value': not a rotation matrix (rows must be orthonormal with determinant +1)");
    }
    return toQuat(m);
}

Quat parseAxisAngle(const Json& request, const Json& value) {
    if (!value.is_object())
        fail("field 'value': expected {\"axis\": [x, y, z], \"angle\": a}");
    allowOnly(value, {"axis", "angle"}, "field 'value': ");
    const Json* axis = optionalField(value, "axis");
    const Json* angle = optionalField(value, "angle");
    if (axis == nullptr)
        fail("field 'value.axis': missing");
    if (angle == nullptr)
        fail("field 'value.angle': missing");
    const Unit unit = parseUnit(stringField(request, "unit", "deg"), "field 'unit'");
    const double degreesOrRadians =
        checkedAngle(finiteNumber(*angle, "value.angle"), unit, "field 'value.angle'");
    const glm::dvec3 direction = vec3(numberArray<3>(*axis, "value.axis"));
    bool degenerate = false;
    const Quat q = unit == Unit::Degrees
                       ? axisAngleDegreesToQuat(direction, degreesOrRadians, &degenerate)
                       : toQuat(AxisAngle<double>{direction, degreesOrRadians}, &degenerate);
    if (degenerate)
        fail("field 'value.axis': zero-length axis");
    return q;
}

Quat parseRotationVector(const Json& value) {
    const glm::dvec3 v = vec3(numberArray<3>(value, "value"));
    const double length = std::hypot(v.x, v.y, v.z);  // no overflow for components up to 1e308
    if (length > kMaxAngleRadians) {
        failTooLarge("field 'value'", "rotation vector of length " + numberText(length),
                     Unit::Radians);
    }
    return toQuat(RotationVector<double>{v});
}

// Why `from` has no use for the key `name`, for the forms whose own rule a learner may not know.
std::string unusedFieldReason(const std::string& from, std::string_view name) {
    if (from == "rotvec" && name == "unit")
        return " (a rotation vector is in radians)";
    if (from == "unity" && name == "unit")
        return " (Unity's angles are degrees)";
    if (from == "unity") {
        return " (Unity's Euler(x, y, z) is extrinsic ZXY (z, x, y); from 'euler' takes any "
               "order and frame)";
    }
    return "";
}

// Order and frame belong to Euler input, a unit to Euler and axis/angle input; elsewhere they
// would be ignored without a word (a rotation vector with "unit": "deg" read as radians).
// `from` lowered, `given` as the request wrote it (the message quotes what the user typed).
void refuseUnusedFields(const Json& request, const std::string& from, const std::string& given) {
    for (const char* name : {"order", "frame", "unit"}) {
        const bool used =
            from == "euler" || (from == "axis_angle" && name == std::string_view("unit"));
        if (used || optionalField(request, name) == nullptr)
            continue;
        fail(std::string("field '") + name + "': from '" + given + "' takes no " + name +
             unusedFieldReason(from, name));
    }
}

Quat parseRotation(const Json& request) {
    const Json* value = optionalField(request, "value");
    if (value == nullptr)
        fail("field 'value': missing");
    // Absent is "missing"; present but empty ("from": "") is an unknown form, named as given.
    if (optionalField(request, "from") == nullptr)
        fail("field 'from': missing");
    const std::string given = stringField(request, "from", "");
    const std::string from = asciiLowerCase(given);
    if (from == "unity" || from == "quat" || from == "matrix" || from == "axis_angle" ||
        from == "rotvec")
        refuseUnusedFields(request, from, given);
    if (from == "euler")
        return parseEuler(request, *value);
    if (from == "unity")
        return parseUnity(*value);
    if (from == "quat")
        return parseQuat(*value);
    if (from == "matrix")
        return parseMatrix(*value);
    if (from == "axis_angle")
        return parseAxisAngle(request, *value);
    if (from == "rotvec")
        return parseRotationVector(*value);
    fail("field 'from': unknown form '" + given +
         "' (expected euler, unity, quat, matrix, axis_angle or rotvec)");
}

// "euler[:ORDER[:FRAME[:UNIT]]]" -> its angles.
void writeEuler(JsonLineWriter& out, const Quat& q, std::string_view target,
                const std::string& where) {
    std::array<std::string_view, 4> parts{"euler", "ZXY", "extrinsic", "deg"};
    std::size_t count = 0;
    for (std::size_t start = 0; start <= target.size();) {
        const std::size_t end = std::min(target.find(':', start), target.size());
        if (count == parts.size())
            fail(where + ": too many ':' parts in '" + std::string(target) + "'");
        parts[count++] = target.substr(start, end - start);
        start = end + 1;
    }
    const EulerConvention convention{parseOrder(parts[1], where), parseFrame(parts[2], where)};
    const Unit unit = parseUnit(parts[3], where);
    const glm::dvec3 a = toEuler(q, convention).angles;
    out.key(target).numbers(
        {fromRadians(a.x, unit), fromRadians(a.y, unit), fromRadians(a.z, unit)});
}

// The answer to `target` under its name as requested ("Quat" answers as "Quat").
void writeTarget(JsonLineWriter& out, const Quat& q, std::string_view target,
                 const std::string& where) {
    const std::string name = asciiLowerCase(target);
    if (name == "quat") {
        const Quat c = q.w < 0.0 ? -q : q;
        out.key(target).numbers({c.x, c.y, c.z, c.w});
    } else if (name == "matrix") {
        const glm::dmat3 m = toMat3(q);
        out.key(target).beginArray();
        for (int row = 0; row < 3; ++row)
            out.numbers({m[0][row], m[1][row], m[2][row]});
        out.endArray();
    } else if (name == "axis_angle") {
        const AxisAngle<double> a = toAxisAngle(q);
        out.key(target).beginObject();
        out.key("axis").numbers({a.axis.x, a.axis.y, a.axis.z});
        out.key("angle").number(a.angle);
        out.endObject();
    } else if (name == "rotvec") {
        const glm::dvec3 v = toRotationVector(q).value;
        out.key(target).numbers({v.x, v.y, v.z});
    } else if (name == "unity") {
        const glm::dvec3 xyz = unityEulerDegrees(q);
        out.key(target).numbers({xyz.x, xyz.y, xyz.z});
    } else if (name == "euler" || name.starts_with("euler:")) {
        writeEuler(out, q, target, where);
    } else {
        fail(where + ": unknown target '" + std::string(target) +
             "' (expected quat, matrix, axis_angle, rotvec, unity or euler:ORDER:FRAME:UNIT)");
    }
}

}  // namespace

RotationResponse rotationErrorResponse(std::string_view id, std::string_view message) {
    JsonLineWriter out;
    out.key("id").rawValue(id).key("error").rawValue(dumpJsonLine(Json(message)));
    return {std::move(out).finish(), true};
}

RotationResponse answerRotationRequest(std::string_view line, std::optional<int> decimals) {
    const RequestLine parsed = parseRequestLine(line);
    const std::string& id = parsed.id;
    try {
        if (!parsed.error.empty())
            fail(parsed.error);
        const Json& request = parsed.json;
        if (!request.is_object())
            fail("line is not a JSON object");
        allowOnly(request, {"id", "from", "value", "to", "order", "frame", "unit"}, "");
        const Json* targets = optionalField(request, "to");
        if (targets == nullptr)
            fail("field 'to': missing");
        if (!targets->is_array())
            fail("field 'to': expected an array of target names");
        const Quat q = parseRotation(request);
        JsonLineWriter out(decimals);
        out.key("id").rawValue(id);
        // A target asked for twice is answered once, where it first appears, as a JSON object
        // cannot hold a key twice.
        std::unordered_set<std::string_view> written;
        for (std::size_t i = 0; i < targets->size(); ++i) {
            const std::string where = field("to[" + std::to_string(i) + "]");
            if (!(*targets)[i].is_string())
                fail(where + ": expected a string");
            const std::string_view target = (*targets)[i].get_ref<const std::string&>();
            if (!written.insert(target).second)
                continue;
            writeTarget(out, q, target, where);
        }
        return {std::move(out).finish(), false};
    } catch (const RequestError& error) {
        return rotationErrorResponse(id, error.message);
    }
}

}  // namespace sg::tool
