// sg/behaviours/spinner.hpp: the lecture's Spinner, which turns its node about one of its own
// axes at a constant speed (the SimpleCar's wheels, the SimpleSolar's planets).
//
// Each frame: rotate(axis, radians(speed) * dt, Space::Self), so the axis is in the node's local
// frame and turns with it. speed is in degrees per second, as in the lecture and scene files (not
// 90_deg, which is radians). Deviation from the lecture, whose Update rotates unconditionally and
// flips an unused isRotating (false by default) on every frame Space is held: here isRotating
// starts true, so spinners spin as in the lecture's scenes, and a Space press (not a hold) toggles
// it.
// The angle is totalled in double (SelfTurn), not rounded into the float rotation each frame:
// alone on its node, the local rotation is start * R(axis, speed * t) to a float's rounding
// whatever the steps (a float rotate() per frame ended 59 degrees off after 1e7 one-second steps
// at 120 degrees/s). Whatever else turns the node in between, or a changed axis, becomes where it
// goes on from, so it composes with other writers as rotate() would. A turn of one step beyond
// the range of a double (speed x dt) is OutOfRange.
#pragma once

#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "sg/behaviours/accumulated_motion.hpp"
#include "sg/behaviours/behaviour.hpp"

namespace sg {

class Spinner : public Behaviour {
  public:
    static constexpr std::string_view kTypeName = "Spinner";

    glm::vec3 axis{0.0f, 0.0f, 1.0f};  // local; any non-zero length (zero: ZeroVector)
                                       // (a scene file's zero axis fails as it loads)
    float speed = 30.0f;               // degrees per second
    bool isRotating = true;

    std::string_view typeName() const override { return kTypeName; }
    std::vector<Parameter> parameters() override;
    void update(BehaviourContext& context) override;

  private:
    SelfTurn turn_;
};

}  // namespace sg
