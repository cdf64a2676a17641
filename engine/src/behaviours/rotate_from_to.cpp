#include "sg/behaviours/rotate_from_to.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "behaviours/step_range.hpp"
#include "sg/math/euler.hpp"
#include "sg/math/quaternion.hpp"

namespace sg {

std::vector<Parameter> RotateFromTo::parameters() {
    return {
        {"state", &state, "heading for toRotation (Space toggles it)"},
        {"smooth", &smooth, "approach rate per second"},
        {"fromRotation", &fromRotation, "local rotation while state is false", true},
        {"toRotation", &toRotation, "local rotation while state is true", true},
    };
}

void RotateFromTo::update(BehaviourContext& context) {
    if (context.input.pressed(Key::Space))
        state = !state;
    // What C++ code may set and a scene file cannot: refused here, naming the parameter, rather
    // than as the NaN rotation Transform::setLocalRotation() would be given. An infinite smooth
    // is not refused: +inf snaps to the target, -inf holds still, as their limits do.
    const char* where = "RotateFromTo::update()";
    if (std::isnan(smooth))
        detail::requireFiniteParameter(where, "smooth", context.transform, smooth, "per second");
    detail::requireFiniteParameter(where, state ? "toRotation" : "fromRotation", context.transform,
                                   state ? toRotation : fromRotation, "degrees");
    const glm::dquat target = unityEulerToQuat(state ? toRotation : fromRotation);
    // -expm1 keeps the digits of 1 - exp(-x) for the small x of high frame rates. A step of 0
    // moves nothing, also for an infinite smooth (whose product with it is NaN).
    const double rateTimesStep = double(smooth) * context.frame.deltaTime;
    const double blend =
        std::isnan(rateTimesStep) ? 0.0 : std::clamp(-std::expm1(-rateTimesStep), 0.0, 1.0);
    const glm::quat stored = context.transform.localRotation();
    if (written_.overwritten(stored))
        current_ = glm::dquat(stored);  // moved by someone else (or first frame)
    current_ = sg::slerp(current_, target, blend);
    context.transform.setLocalRotation(glm::quat(current_));
    written_.record(context.transform.localRotation());
}

}  // namespace sg
