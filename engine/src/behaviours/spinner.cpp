#include "sg/behaviours/spinner.hpp"

#include "sg/math/angle.hpp"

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
    // Whole turns taken out in double: a huge speed or step would make the float angle infinite.
    const double angle = wrapSigned(radians(double(speed)) * context.frame.deltaTime);
    context.transform.rotate(axis, float(angle), Space::Self);
}

}  // namespace sg
