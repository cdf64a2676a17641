// sg/scene/simulation.hpp: deterministic time for tests, `sg dump` and `sg render --time`.
//
// simulate() steps a scene from its current time to exactly `endTime` on a grid of steps of `dt`
// that counts from time 0: step boundaries are k * dt, computed by multiplication rather than by
// adding dt up, so the times are the same however long the run. A run that starts off the grid
// (the scene stopped at 0.5 with dt = 1/60) first steps to the next boundary, and the last step is
// shortened to land on endTime. So stopping anywhere and going on takes the steps of one straight
// run, split at the stop: a bake that stops at every key, or `sg render --frames`, steps as
// `sg dump --time` does. Input-script events at times in [step start, step end) are applied
// before that step runs, so a key pressed at t acts from the frame that covers t (in a split run,
// the part of a step after the stop, when t falls there). Because step ends are computed, an
// event within rounding (16 epsilon, relative) below a step boundary counts as at the boundary:
// `1.4 up W` with dt = 0.04 releases W before the step that starts at 1.4, although 35 * 0.04
// is 1.4000000000000001; likewise a start within rounding below a boundary counts as on it, so
// no sliver step is taken. Splitting a run (simulate to 1, then to 2) applies every event once.
#pragma once

#include "sg/behaviours/input.hpp"
#include "sg/io/input_script.hpp"
#include "sg/scene/scene.hpp"

namespace sg {

inline constexpr double kDefaultTimeStep = 1.0 / 60.0;

// InvalidArgument for a non-finite or non-positive dt, a non-finite endTime or one before the
// scene's time, and a dt too small to advance time at endTime. endTime == scene.time() takes no
// step. `script` may be null. `input` carries key state between calls (default: a fresh one,
// so keys held at the end of one call are not held in the next).
// Where a window of script events that ends (or starts) at the computed step boundary `boundary`
// really ends: a few ulps below it (16 epsilon, relative), so that an event typed as 1.4 counts
// as at the boundary 35 * 0.04. simulate() shifts both ends of every step's window by this, and
// so should anything else that steps through an input script (the viewer's scripted mode), so
// that the same script gives the same frames.
double snapStepBoundary(double boundary);

void simulate(Scene& scene, double endTime, double dt = kDefaultTimeStep,
              const InputScript* script = nullptr, Input* input = nullptr);

}  // namespace sg
