#include "time_control.hpp"

#include <algorithm>
#include <cmath>

namespace sg::viewer {

TimeControl::TimeControl(std::optional<double> fixedStep) : fixedStep_(fixedStep) {}

void TimeControl::setPaused(bool paused) {
    paused_ = paused;
    anchorFrames_ = 0;  // the anchor is rebased on the next frame (see nextTime)
    anchorTime_ = -1.0;
}

void TimeControl::requestStep() {
    stepRequested_ = true;
    paused_ = true;
}

void TimeControl::slower() {
    if (speedIndex_ > 0)
        --speedIndex_;
    anchorTime_ = -1.0;
}

void TimeControl::faster() {
    if (speedIndex_ + 1 < kSpeeds.size())
        ++speedIndex_;
    anchorTime_ = -1.0;
}

void TimeControl::setSpeed(double speed) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < kSpeeds.size(); ++i) {
        if (std::abs(std::log(kSpeeds[i] / speed)) < std::abs(std::log(kSpeeds[best] / speed)))
            best = i;
    }
    if (best != speedIndex_) {
        speedIndex_ = best;
        anchorTime_ = -1.0;
    }
}

void TimeControl::restart(double sceneTime) {
    anchorTime_ = sceneTime;
    anchorFrames_ = 0;
}

std::optional<double> TimeControl::nextTime(double sceneTime, double frameSeconds) {
    if (stepRequested_) {
        stepRequested_ = false;
        const double next = sceneTime + fixedStep_.value_or(kDefaultStep);
        anchorTime_ = -1.0;
        return next;
    }
    if (paused_)
        return std::nullopt;
    if (!fixedStep_) {
        const double seconds = std::clamp(frameSeconds, 0.0, kMaxFrameSeconds);
        return sceneTime + seconds * speed();
    }
    // A negative anchor means "rebase here": after a pause, a step or a speed change.
    if (anchorTime_ < 0.0)
        restart(sceneTime);
    ++anchorFrames_;
    return anchorTime_ + double(anchorFrames_) * (*fixedStep_ * speed());
}

}  // namespace sg::viewer
