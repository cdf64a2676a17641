// Example: a behaviour written in C++ (Pulse, pulse.hpp: the node's scale breathes on a sine),
// registered by name next to the built-in ones and used from a scene file,
// custom_behaviour_scene.json.
// Usage: custom_behaviour <path to custom_behaviour_scene.json>
#include <cmath>
#include <cstdio>

#include "pulse.hpp"
#include "sg/behaviours/behaviour_registry.hpp"
#include "sg/core/error.hpp"
#include "sg/io/scene_file.hpp"
#include "sg/scene/simulation.hpp"

using sg::examples::Pulse;

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: custom_behaviour <custom_behaviour_scene.json>\n");
        return 2;
    }
    try {
        sg::BehaviourRegistry registry = sg::BehaviourRegistry::withBuiltins();
        registry.add<Pulse>("Pulse");
        sg::Scene scene = sg::loadSceneFile(argv[1], registry);
        sg::simulate(scene, 0.125);  // an eighth of a 1 Hz pulse: sin(pi / 4)
        const float scale = scene.find("Heart").localScale().x;
        const float expected = 2.0f * (1.0f + 0.5f * std::sin(3.14159265f / 4.0f));
        std::printf("Heart scale at 0.125 s: %.6f (expected %.6f)\n", scale, expected);
        return std::abs(scale - expected) <= 1e-5f ? 0 : 1;  // float sine and products: ~1e-7
    } catch (const sg::Error& e) {
        std::fprintf(stderr, "custom_behaviour: %s\n", e.what());
        return 1;
    }
}
