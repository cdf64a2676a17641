// apps/viewer/time_control.hpp: how the viewer's clock drives scene time: play, pause, single
// step, speed.
//
// Interactive, each frame advances the scene by the real time since the last frame times the
// speed (capped, so a stall in the debugger does not fling everything off). Scripted, with a fixed
// step, frame k after the last restart shows exactly restartTime + k * step * speed, computed by
// multiplication as simulate() does, so a scripted run at speed 1 lands on the same times, and
// the same scene, as `sg dump --dt step` and `sg render`.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

namespace sg::viewer {

class TimeControl {
  public:
    // The speeds [ and ] step through: 1/16 to 16 times real time.
    static constexpr std::array<double, 9> kSpeeds = {0.0625, 0.125, 0.25, 0.5, 1.0,
                                                      2.0,    4.0,   8.0,  16.0};
    // The longest real frame time taken at once; longer frames run in slow motion.
    static constexpr double kMaxFrameSeconds = 0.1;
    static constexpr double kDefaultStep = 1.0 / 60.0;

    // fixedStep: seconds per frame in scripted runs; nullopt for real time.
    explicit TimeControl(std::optional<double> fixedStep = std::nullopt);

    bool paused() const { return paused_; }
    void setPaused(bool paused);
    void togglePause() { setPaused(!paused_); }
    // One step (the fixed step, else 1/60 s; not scaled by the speed) at the next frame, and
    // pause: stepping is for looking at one frame after another.
    void requestStep();

    double speed() const { return kSpeeds[speedIndex_]; }
    void slower();
    void faster();
    // The nearest of kSpeeds.
    void setSpeed(double speed);

    // The time the scene should show after this frame, or nullopt when it stays where it is
    // (paused, no step asked for). `sceneTime` is the scene's time now; `frameSeconds` the real
    // time since the last frame (ignored with a fixed step).
    std::optional<double> nextTime(double sceneTime, double frameSeconds);
    // Call when the scene's time jumps (a load, a reload, a scrub): fixed steps count from here.
    void restart(double sceneTime);

  private:
    std::optional<double> fixedStep_;
    bool paused_ = false;
    bool stepRequested_ = false;
    std::size_t speedIndex_ = 4;  // 1x
    double anchorTime_ = 0.0;     // fixed steps: the scene time they count from
    std::uint64_t anchorFrames_ = 0;
};

}  // namespace sg::viewer
