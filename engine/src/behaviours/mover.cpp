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
    const float step = float(double(speed) * dt);
    // Whole turns taken out in double: a huge turnSpeed or step would make the float infinite.
    const float turn = float(wrapSigned(radians(double(turnSpeed)) * dt));
    const glm::vec3 up(0.0f, 1.0f, 0.0f);

    if (input.held(Key::W)) {
        self.translate({0.0f, 0.0f, step}, Space::Self);
    } else if (input.held(Key::S)) {
        self.translate({0.0f, 0.0f, -step}, Space::Self);
    } else if (input.held(Key::A)) {
        self.rotate(up, -turn, Space::Self);
    } else if (input.held(Key::D)) {
        self.rotate(up, turn, Space::Self);
    } else if (input.held(Key::L)) {
        if (const Transform camera = context.scene.mainCamera())
            self.lookAt(camera.position());
    }

    if (input.pressed(Key::R))
        isRotating = !isRotating;
    if (isRotating) {
        if (const Transform camera = context.scene.mainCamera()) {
            self.rotateAround(camera.position(), up, turn);
        }
    }
}

}  // namespace sg
