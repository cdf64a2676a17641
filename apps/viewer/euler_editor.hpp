// apps/viewer/euler_editor.hpp: the inspector's rotation as Euler angles in any of the 12 orders,
// extrinsic or intrinsic, with the gimbal-lock warning and the gimbal rings' axes.
//
// Reading angles back from a rotation is not the inverse of typing them: near gimbal lock many
// angle triples give one rotation, and toEuler() picks one (third angle 0 at the lock). So while
// the user edits, the editor keeps the angles as typed and shows them for as long as the node
// still holds the rotation they made; once anything else turns the node (a behaviour, another
// field), the angles are read from the rotation again.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "sg/math/euler.hpp"
#include "sg/scene/transform_handle.hpp"

namespace sg::viewer {

class EulerEditor {
  public:
    // The angles, in degrees in the convention's axis order, to show for `rotation` of `node`.
    glm::vec3 displayedDegrees(TransformHandle node, const glm::quat& rotation,
                               EulerConvention convention) const;
    // The user set these angles: returns the rotation to give the node, and remembers them.
    // Angles that name no rotation (one not finite) are refused as rotationFromEuler()
    // (edit_checks.hpp) refuses them, and nothing is remembered.
    glm::quat edit(TransformHandle node, const glm::vec3& degrees, EulerConvention convention);

  private:
    TransformHandle node_;
    EulerConvention convention_{};
    glm::vec3 degrees_{0.0f};
    glm::quat rotation_{1.0f, 0.0f, 0.0f, 0.0f};
    bool valid_ = false;
};

// What each of the inspector's three angle boxes is labelled with, in the order's sequence: its
// axis ("Z", "X", "Y" for ZXY), numbered where a proper Euler order repeats one ("Z1", "X", "Z2"
// for ZXZ). Unlabelled boxes in sequence order read as Unity's (x, y, z): ZXY's (0, 90, 0) is 90
// degrees about X, not Y.
std::array<std::string, 3> eulerBoxLabels(EulerOrder order);

// How close a set of angles is to gimbal lock, from the engine's query (sg/math/euler.hpp).
enum class GimbalState : std::uint8_t {
    Free,
    Near,    // within kNearGimbalLockDegrees: the first and third angles are ill-conditioned
    Locked,  // within kGimbalLockedDegrees: the first and third axes coincide
};
inline constexpr float kNearGimbalLockDegrees = 10.0f;
// Wider than gimbalLockEpsilon(): angles typed in degrees carry float rounding from the
// conversion, and the warning is for people, who read 90.000 as locked.
inline constexpr float kGimbalLockedDegrees = 0.01f;

struct GimbalStatus {
    GimbalState state = GimbalState::Free;
    float distanceDegrees = 0.0f;  // of the middle angle from its singular value
};
GimbalStatus gimbalStatus(const EulerAngles<float>& euler);

// The rotation axes of the three gimbals that realise `euler`, in the parent's frame, outermost
// first: for intrinsic ijk (a, b, c) the outer gimbal turns about i, the middle one (carried by
// the outer) about Ri(a) j, the inner one about Ri(a) Rj(b) k; extrinsic ijk is intrinsic kji.
// At gimbal lock the inner axis lies on the outer one, which is what the rings show.
struct GimbalRings {
    std::array<glm::vec3, 3> axes;  // unit
    std::array<Axis, 3> names;      // which local axis each gimbal turns about
};
GimbalRings gimbalRings(const EulerAngles<float>& euler);

}  // namespace sg::viewer
