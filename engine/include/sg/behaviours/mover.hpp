// sg/behaviours/mover.hpp: the lecture's Mover, keyboard control of a node (the SimpleTransform
// cube): drive it about, look at the camera, circle the camera.
//
// Held keys act every frame, one per frame, first in this order (the lecture's else-if chain):
//   W / S  translate forward / back along the node's own +Z at `speed` units per second
//   A / D  turn left / right about the node's own up axis at `turnSpeed` degrees per second
//          (D turns forward toward +X: the right of a camera facing the node's front, the
//          node's own left as it looks along forward on these right-handed axes)
//   L      look at the main camera (Scene::mainCamera(); none: nothing)
// and, independently of those, a press of R toggles isRotating: while it is on, the node circles
// the main camera about the world up axis (rotateAround) at turnSpeed degrees per second.
// The lecture toggles on every frame R is held and chains R into the else-ifs, so holding W
// blocked the toggle; here a press toggles once, whatever else is held.
// W/S, A/D and the circling total their distance and angles in double (ForwardDrive, SelfTurn,
// TurnAround), so a long drive ends at speed * t from its start to a float's rounding, whatever
// the steps: a float translate() per frame ended 339 units short of 100000 after 10000 s at
// 60 Hz, and a float rotateAround() per frame, circling at 137 degrees/s for 10000 s at 60 Hz,
// ended 1.6e-3 off the closed form, 1.7e-4 outside its radius of 10 and 1.2e-3 rad off its
// angle, in a way that changed with the step. Each key's step still starts from whatever the
// other keys, or anything else, did to the node the frame before, as the lecture's calls do.
// A step whose move or turn (speed x dt) is beyond the range of a double is OutOfRange.
#pragma once

#include <string_view>
#include <vector>

#include "sg/behaviours/accumulated_motion.hpp"
#include "sg/behaviours/behaviour.hpp"

namespace sg {

class Mover : public Behaviour {
  public:
    static constexpr std::string_view kTypeName = "Mover";

    float speed = 10.0f;      // units per second
    float turnSpeed = 90.0f;  // degrees per second, for A/D and for circling the camera
    bool isRotating = false;  // circling the main camera; R toggles it

    std::string_view typeName() const override { return kTypeName; }
    std::vector<Parameter> parameters() override;
    void update(BehaviourContext& context) override;

  private:
    ForwardDrive drive_;
    SelfTurn turn_;
    TurnAround circle_;
};

}  // namespace sg
