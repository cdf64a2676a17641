// sg/math/euler.hpp: Euler angles in all 12 axis orders, extrinsic and intrinsic.
//
// An EulerAngles value lists its three angles (radians) in the order of its axis sequence.
//   Extrinsic (fixed axes) ZXY (a, b, c): turn a about world Z, then b about world X, then c about
//   world Y, so R = Ry(c) * Rx(b) * Rz(a).
//   Intrinsic (moving axes) ZXY (a, b, c): turn a about Z, then b about the new X, then c about the
//   newest Y, so R = Rz(a) * Rx(b) * Ry(c). Intrinsic ijk (a, b, c) == extrinsic kji (c, b, a).
// The default convention, extrinsic ZXY, is Unity's Quaternion.Euler(x, y, z) == extrinsic ZXY
// (z, x, y): see unityEuler().
//
// Extraction (toEuler) returns, for Tait-Bryan orders (three different axes), the first and third
// angle in [-pi, pi] and the middle one in [-pi/2, pi/2]; for proper Euler orders (first axis ==
// third), the middle one is in [0, pi]. At gimbal lock (middle angle within gimbalLockEpsilon<T>()
// of its singular value: +-pi/2 Tait-Bryan, 0 or pi proper) only the sum or difference of the
// first and third angles is defined: the third angle is set to 0 and the first carries the whole
// turn. Near (not at) the lock, the angles are ill-conditioned but the rotation they rebuild is
// accurate. wrap() moves the angles into another range.
// Functions taking an EulerOrder throw sg::Error (InvalidArgument) for a value outside the enum,
// and so does eulerFrameName for an EulerFrame.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace sg {

enum class Axis : std::uint8_t { X = 0, Y = 1, Z = 2 };

// The six Tait-Bryan orders, then the six proper Euler orders.
enum class EulerOrder : std::uint8_t { XYZ, XZY, YXZ, YZX, ZXY, ZYX, XYX, XZX, YXY, YZY, ZXZ, ZYZ };
enum class EulerFrame : std::uint8_t { Extrinsic, Intrinsic };

inline constexpr std::array<EulerOrder, 12> kAllEulerOrders = {
    EulerOrder::XYZ, EulerOrder::XZY, EulerOrder::YXZ, EulerOrder::YZX,
    EulerOrder::ZXY, EulerOrder::ZYX, EulerOrder::XYX, EulerOrder::XZX,
    EulerOrder::YXY, EulerOrder::YZY, EulerOrder::ZXZ, EulerOrder::ZYZ};

struct EulerConvention {
    EulerOrder order = EulerOrder::ZXY;
    EulerFrame frame = EulerFrame::Extrinsic;
    friend constexpr bool operator==(EulerConvention, EulerConvention) = default;
};

// Unity's Quaternion.Euler / Transform.eulerAngles convention, and our default.
inline constexpr EulerConvention kUnityEuler{EulerOrder::ZXY, EulerFrame::Extrinsic};

// The axes of an order in sequence: ZXY -> {Z, X, Y}.
std::array<Axis, 3> eulerAxes(EulerOrder order);
// True for the six orders whose first and third axes are the same (XYX ... ZYZ).
bool isProperEuler(EulerOrder order);

// "ZXY"; "extrinsic" / "intrinsic".
std::string_view eulerOrderName(EulerOrder order);
std::string_view eulerFrameName(EulerFrame frame);
// Case-insensitive; nullopt for anything else.
std::optional<EulerOrder> parseEulerOrder(std::string_view name);
std::optional<EulerFrame> parseEulerFrame(std::string_view name);

template <typename T>
struct EulerAngles {
    glm::vec<3, T> angles{T(0)};  // radians, in the order of convention.order's axes
    EulerConvention convention{};
};

// Unity's Quaternion.Euler(x, y, z) with x, y, z in degrees, as our extrinsic ZXY (z, x, y)
// radians, each reduced modulo 720 degrees (reducedRadians in angle.hpp), so huge angles keep
// their exact rotation. For the quaternion itself, unityEulerToQuat(xyzDegrees) is more accurate
// than toQuat(unityEuler(xyzDegrees)): radians hold a quarter turn only to the rounding of pi<T>.
template <typename T>
EulerAngles<T> unityEuler(const glm::vec<3, T>& xyzDegrees);
// Unity's Quaternion.Euler(x, y, z), degrees, computed from the degrees (halfAngleSinCosDegrees in
// angle.hpp): within 1.5 epsilon per component for any finite angles, and multiples of
// 90 degrees give the exact quarter-turn quaternions, so Euler(180, 0, 180) reads back through
// unityEulerDegrees as exactly (0, 180, 0). The scene files and `sg rotation` use it.
template <typename T>
glm::qua<T> unityEulerToQuat(const glm::vec<3, T>& xyzDegrees);
// toQuat() of Euler angles given in degrees (in the order of convention's axes), as
// unityEulerToQuat() computes them.
template <typename T>
glm::qua<T> eulerDegreesToQuat(const glm::vec<3, T>& degrees, EulerConvention convention);
// Unity's Quaternion.eulerAngles: (x, y, z) degrees, each wrapped to [0, 360). At x = +-90 degrees
// (gimbal lock) y is 0 and z carries the turn, by the rule above.
template <typename T>
glm::vec<3, T> unityEulerDegrees(const glm::qua<T>& rotation);

template <typename T>
glm::qua<T> toQuat(const EulerAngles<T>& euler);
template <typename T>
glm::mat<3, 3, T> toMat3(const EulerAngles<T>& euler);

// The quaternion need not be unit length; the zero quaternion reads as the identity, as in
// toMat3().
template <typename T>
EulerAngles<T> toEuler(const glm::qua<T>& rotation, EulerConvention convention = kUnityEuler);
template <typename T>
EulerAngles<T> toEuler(const glm::mat<3, 3, T>& rotation, EulerConvention convention = kUnityEuler);
// The same orientation in another convention.
template <typename T>
EulerAngles<T> toEuler(const EulerAngles<T>& euler, EulerConvention convention);

// The middle-angle distance below which toEuler treats the angles as locked: 8 epsilon (1.8e-15
// for double, 9.5e-7 for float). That is just above the rounding noise (about 2 epsilon) of a
// rotation built exactly at the lock, so those read back with the third angle 0, and small enough
// that zeroing the third angle moves the rotation (by at most the distance) no more than the
// conversions' own rounding does. A wider band would cost accuracy for nothing: the extraction
// has no asin near 1 that needs guarding.
template <typename T>
constexpr T gimbalLockEpsilon() {
    return T(8) * std::numeric_limits<T>::epsilon();
}

// How far (radians, >= 0) the middle angle is from its singular value; 0 means locked.
template <typename T>
T gimbalLockDistance(const EulerAngles<T>& euler);
// True when the middle angle is within `tolerance` radians of its singular value.
template <typename T>
bool isGimbalLocked(const EulerAngles<T>& euler, T tolerance);

enum class AngleRange : std::uint8_t {
    Signed,    // each angle in (-pi, pi]
    Positive,  // each angle in [0, 2 pi), as Unity's eulerAngles
};
// Wraps each angle into the range independently; the rotation is unchanged.
template <typename T>
EulerAngles<T> wrap(const EulerAngles<T>& euler, AngleRange range);

}  // namespace sg
