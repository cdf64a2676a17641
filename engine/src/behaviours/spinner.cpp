#include "sg/behaviours/spinner.hpp"

namespace sg {

std::vector<Parameter> Spinner::parameters() {
    return {
        {.name = "axis",
         .value = &axis,
         .description = "axis to turn about, in the node's own frame",
         .direction = true},
        {"speed", &speed, "degrees per second"},
        {"isRotating", &isRotating, "spinning; Space toggles it"},
    };
}

void Spinner::update(BehaviourContext& context) {
    if (context.input.pressed(Key::Space))
        isRotating = !isRotating;
    if (!isRotating)
        return;
    turn_.turn("Spinner::update()", context.transform, axis,
               double(speed) * context.frame.deltaTime);
}

}  // namespace sg
