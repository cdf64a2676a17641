// apps/examples/pulse.hpp: Pulse, a behaviour written in C++ (the node's scale breathes on a
// sine). custom_behaviour.cpp registers it for a scene file; docs/scenes-in-code.md shows it, and
// tests/render/scenes_in_code_test.cpp runs that page's examples with it.
#pragma once

#include <cmath>
#include <numbers>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "sg/behaviours/behaviour.hpp"

namespace sg::examples {

class Pulse : public sg::Behaviour {
  public:
    float amplitude = 0.25f;  // fraction of the start scale
    float frequency = 1.0f;   // pulses per second

    std::string_view typeName() const override { return "Pulse"; }
    std::vector<sg::Parameter> parameters() override {
        return {{"amplitude", &amplitude, "fraction of the start scale"},
                {"frequency", &frequency, "pulses per second"}};
    }
    void start(sg::BehaviourContext& context) override { base_ = context.transform.localScale(); }
    void update(sg::BehaviourContext& context) override {
        const double phase = 2.0 * std::numbers::pi * frequency * context.frame.time;
        context.transform.setLocalScale(base_ * float(1.0 + amplitude * std::sin(phase)));
    }

  private:
    glm::vec3 base_{1.0f};
};

}  // namespace sg::examples
