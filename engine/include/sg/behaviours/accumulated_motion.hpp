// sg/behaviours/accumulated_motion.hpp: motions that a behaviour adds to its node a little every
// frame (Spinner's turn, Mover's drive, turn and circling), totalled in double. Yours may use them
// too.
//
// Adding a float step to a float rotation or position every frame rounds every frame, and the
// roundings pile up with the number of frames: a Spinner at 120 degrees/s ended 59 degrees off
// speed * t after 1e7 one-second steps, and a Mover driving at 10 units/s was 339 units short
// after 10000 s at 60 Hz, and one circling a point drifted off its circle. These keep the total
// since a base value in double and write base * turn(total), base + total * direction or the base
// turned by the total about a point, so the node stays within a float's rounding of the closed
// form however many steps it took. Each remembers what it wrote: when the node holds
// something else at the next call (another behaviour, the user or the inspector changed it), that
// becomes the new base, so the motion still adds to whatever else moves the node, step by step, as
// Transform::rotate() and translate() would.
#pragma once

#include <optional>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "sg/scene/transform.hpp"

namespace sg {

// What a behaviour last wrote into one of its node's values, to tell at the next frame whether
// anything else has written there since.
template <typename T>
class LastWrite {
  public:
    // True before the first record(), and when `current` differs from the value recorded.
    bool overwritten(const T& current) const { return !written_ || !(*written_ == current); }
    void record(const T& value) { written_ = value; }

  private:
    std::optional<T> written_;
};

// Frame after frame of rotate(axis, angle, Space::Self): localRotation = base * R(axis, total).
class SelfTurn {
  public:
    // Turns `node` by `degrees` (finite) more about `axis`, in the node's own frame: any finite,
    // non-zero length (NonFinite, ZeroVector otherwise, their message starting with `where`).
    // A changed axis starts from the node's rotation as it is.
    void turn(const char* where, Transform& node, const glm::vec3& axis, double degrees);

  private:
    glm::quat base_{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 axis_{0.0f};
    glm::dvec3 unit_{0.0};  // axis_ normalized
    // Turned since base_, in [0, 720): a whole turn of the half-angle quaternion, so that the
    // written quaternion keeps its sign from frame to frame as rotate()'s products do.
    double degrees_ = 0.0;
    LastWrite<glm::quat> written_;  // the node's local rotation after the last turn
};

// Frame after frame of translate({0, 0, distance}, Space::Self): localPosition = base + total *
// the step that one world unit along the node's forward is in its parent's space.
class ForwardDrive {
  public:
    // Moves `node` `distance` (finite) world units more along its own +Z (back for negative).
    // A changed forward (the node or its parent turned, the parent's scale changed) starts from
    // the node's position as it is.
    void drive(Transform& node, double distance);

  private:
    glm::dvec3 base_{0.0};
    glm::vec3 direction_{0.0f};  // in the parent's space, for one world unit
    double distance_ = 0.0;
    LastWrite<glm::vec3> written_;  // the node's local position after the last drive
};

// Frame after frame of rotateAround(point, axis, angle): the world pose is the base pose turned
// by the total about the world axis through point, position = point + R(total) (base - point)
// and rotation = R(total) base. What tells another write is the world pose, not the local one:
// a parent that moved carries the node off its circle as it would under rotateAround().
class TurnAround {
  public:
    // Turns `node` by `degrees` (finite) more about the world `axis` through `point`: a finite
    // point and a finite, non-zero axis (NonFinite, ZeroVector otherwise, their message starting
    // with `where`). A changed point or axis starts from the node's pose as it is.
    void turn(const char* where, Transform& node, const glm::vec3& point, const glm::vec3& axis,
              double degrees);

  private:
    struct Pose {
        glm::vec3 position{0.0f};
        glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
        bool operator==(const Pose&) const = default;
    };
    glm::dvec3 basePosition_{0.0};
    glm::dquat baseRotation_{1.0, 0.0, 0.0, 0.0};
    glm::vec3 point_{0.0f};
    glm::vec3 axis_{0.0f};
    glm::dvec3 unit_{0.0};     // axis_ normalized
    double degrees_ = 0.0;     // turned since the base, in [0, 720) as SelfTurn's
    LastWrite<Pose> written_;  // the node's world pose after the last turn
};

}  // namespace sg
