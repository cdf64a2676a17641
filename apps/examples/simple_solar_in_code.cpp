// Example: the lecture's SimpleSolar built in C++ instead of loaded from a file, then checked
// against assets/scenes/simple_solar.json: after the same simulated time both must agree.
// Usage: simple_solar_in_code <path to simple_solar.json>
#include <cstdio>

#include <glm/geometric.hpp>

#include "sg/behaviours/behaviour_registry.hpp"
#include "sg/behaviours/orbit.hpp"
#include "sg/behaviours/spinner.hpp"
#include "sg/core/error.hpp"
#include "sg/io/scene_file.hpp"
#include "sg/math/euler.hpp"
#include "sg/scene/simulation.hpp"

namespace {

void addCube(sg::Scene& scene, sg::Transform node, glm::vec3 color) {
    sg::MeshComponent cube;
    cube.mesh = sg::BuiltinMesh::Cube;
    cube.color = color;
    scene.meshes().set(node.handle(), cube);
}

sg::Spinner& spin(sg::Scene& scene, sg::Transform node, float degreesPerSecond) {
    sg::Spinner& spinner = scene.addBehaviour<sg::Spinner>(node);
    spinner.speed = degreesPerSecond;
    return spinner;
}

void orbit(sg::Scene& scene, sg::Transform node, sg::Transform around, float degreesPerSecond) {
    sg::Orbit& orbit = scene.addBehaviour<sg::Orbit>(node);
    orbit.objectToOrbit.node = around;
    orbit.speed = degreesPerSecond;
}

sg::Scene buildSimpleSolar() {
    sg::Scene scene;
    sg::Transform solar = scene.create("SimpleSolar");
    sg::Transform sun = scene.create("Sun", solar);
    sun.setLocalRotation(sg::unityEulerToQuat(glm::vec3(10.0f, 0.0f, 10.0f)));
    sg::Transform sunObject = scene.create("SunObject", sun);
    sunObject.setLocalScale(glm::vec3(2.0f));
    addCube(scene, sunObject, {1.0f, 0.92f, 0.016f});
    spin(scene, sunObject, 10.0f);

    sg::Transform earth = scene.create("Earth", solar);
    earth.setLocalPosition({6.0f, 0.0f, 0.0f});
    orbit(scene, earth, sun, 40.0f);
    sg::Transform earthObject = scene.create("EarthObject", earth);
    addCube(scene, earthObject, {0.0f, 0.0f, 1.0f});
    spin(scene, earthObject, 60.0f);

    sg::Transform moon = scene.create("Moon", earth);
    moon.setLocalPosition({2.0f, 0.0f, 0.0f});
    orbit(scene, moon, earth, 90.0f);
    sg::Transform moonObject = scene.create("MoonObject", moon);
    moonObject.setLocalScale(glm::vec3(0.6f));
    addCube(scene, moonObject, {0.5f, 0.5f, 0.5f});
    spin(scene, moonObject, 120.0f);
    return scene;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: simple_solar_in_code <simple_solar.json>\n");
        return 2;
    }
    try {
        sg::Scene built = buildSimpleSolar();
        sg::Scene loaded = sg::loadSceneFile(argv[1], sg::BehaviourRegistry::withBuiltins());
        sg::simulate(built, 2.0);
        sg::simulate(loaded, 2.0);
        int mismatches = 0;
        for (const char* path :
             {"SimpleSolar/Earth", "SimpleSolar/Earth/Moon", "SimpleSolar/Earth/Moon/MoonObject"}) {
            const glm::vec3 a = built.find(path).position(), b = loaded.find(path).position();
            // Both run the same float arithmetic in the same order: they agree to rounding.
            const bool same = glm::distance(a, b) <= 1e-5f;
            mismatches += same ? 0 : 1;
            std::printf("%-36s built (%.5f, %.5f, %.5f)  file (%.5f, %.5f, %.5f)  %s\n", path, a.x,
                        a.y, a.z, b.x, b.y, b.z, same ? "same" : "DIFFERENT");
        }
        return mismatches == 0 ? 0 : 1;
    } catch (const sg::Error& e) {
        std::fprintf(stderr, "simple_solar_in_code: %s\n", e.what());
        return 1;
    }
}
