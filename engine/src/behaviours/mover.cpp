#include "sg/behaviours/mover.hpp"

#include <glm/vec3.hpp>

#include "sg/math/angle.hpp"
#include "sg/scene/scene.hpp"

namespace sg {

std::vector<Parameter> Mover::parameters() {
    return {
        {"speed", &speed, "W/S speed, units per second"},
        {"turnSpeed", &turnSpeed, "A/D and circling speed, degrees per second"},
        {"isRotating", &isRotating, "circling the main camera; R toggles it"},
    };
}

void Mover::update(BehaviourContext& context) {
    const Input& input = context.input;
    Transform& self = context.transform;
    const double dt = context.frame.deltaTime;
    const double step = double(speed) * dt;
    const double turnDegrees = double(turnSpeed) * dt;
    const glm::vec3 up(0.0f, 1.0f, 0.0f);

    if (input.held(Key::W)) {
        drive_.drive(self, step);
    } else if (input.held(Key::S)) {
        drive_.drive(self, -step);
    } else if (input.held(Key::A)) {
        turn_.turn("Mover::update()", self, up, -turnDegrees);
    } else if (input.held(Key::D)) {
        turn_.turn("Mover::update()", self, up, turnDegrees);
    } else if (input.held(Key::L)) {
        if (const Transform camera = context.scene.mainCamera())
            self.lookAt(camera.position());
    }

    if (input.pressed(Key::R))
        isRotating = !isRotating;
    if (isRotating) {
        if (const Transform camera = context.scene.mainCamera()) {
            // Whole turns taken out in double: the float angle of a huge step would be infinite.
            self.rotateAround(camera.position(), up, float(wrapSigned(radians(turnDegrees))));
        }
    }
}

}  // namespace sg
