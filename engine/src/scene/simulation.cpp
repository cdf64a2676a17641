#include "sg/scene/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "scene/number_text.hpp"
#include "sg/core/error.hpp"

namespace sg {
// Step ends are computed, not typed, so `1.4 up W` must not miss the boundary at 35 * 0.04 =
// 1.4000000000000001. A boundary b stands for everything within a few ulps below it; the same
// shift applies to both ends of every window, so the windows still tile time and each event is
// applied exactly once.
double snapStepBoundary(double boundary) {
    return boundary - 16.0 * std::numeric_limits<double>::epsilon() * std::abs(boundary);
}

namespace {

// The index k of the first step boundary k * dt past `from`; one within rounding above `from`
// counts as reached (snapStepBoundary()), so that no sliver step follows a stop just short of
// it. The grid counts from time 0, not from `from`, so that a run stopped anywhere and resumed
// takes the steps of one straight run, plus the stop. simulate()'s checks keep from / dt below
// about 2^54, since dt is above the resolution of time there.
std::uint64_t firstBoundaryAfter(double from, double dt) {
    std::uint64_t k = static_cast<std::uint64_t>(std::max(0.0, std::floor(from / dt))) + 1;
    while (k > 1 && snapStepBoundary(double(k - 1) * dt) > from)
        --k;
    while (snapStepBoundary(double(k) * dt) <= from)
        ++k;
    return k;
}

}  // namespace

void simulate(Scene& scene, double endTime, double dt, const InputScript* script, Input* input) {
    const double start = scene.time();
    if (!std::isfinite(dt) || !(dt > 0.0)) {
        throw Error(ErrorCode::InvalidArgument,
                    "simulate(): dt must be finite and positive, got " + detail::numberText(dt));
    }
    if (!std::isfinite(endTime)) {
        throw Error(ErrorCode::InvalidArgument,
                    "simulate(): endTime must be finite, got " + detail::numberText(endTime));
    }
    if (endTime < start) {
        throw Error(ErrorCode::InvalidArgument,
                    "simulate(): endTime " + detail::numberText(endTime) +
                        " is before the scene's time " + detail::numberText(start));
    }
    // Steps that vanish in rounding would make frames with no time passing.
    if (endTime + dt == endTime) {
        throw Error(ErrorCode::InvalidArgument, "simulate(): dt " + detail::numberText(dt) +
                                                    " is below the resolution of time " +
                                                    detail::numberText(endTime));
    }
    Input fresh;
    Input& keys = input != nullptr ? *input : fresh;
    // The last step ends exactly at endTime; one that would end within rounding of it is the
    // last one too, so no step shorter than rounding noise is ever taken.
    const double last = snapStepBoundary(endTime);
    for (std::uint64_t k = firstBoundaryAfter(start, dt); scene.time() < endTime; ++k) {
        const double from = scene.time();
        double to = double(k) * dt;
        if (to >= last)
            to = endTime;
        if (script != nullptr)
            script->apply(snapStepBoundary(from), snapStepBoundary(to), keys);
        scene.stepTo(to, keys);
    }
}

}  // namespace sg
