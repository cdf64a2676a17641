// `sg dump` end to end: runs the executable on the lecture's scenes and checks what it prints
// against closed-form answers (orbits, spins, bounces, scripted driving, folding).

#include <gtest/gtest.h>

#include "support/run_command.hpp"

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

namespace {

using nlohmann::json;

using Outcome = sg::test::CommandOutcome;

// Runs `sg dump ARGS` with stderr folded into the output.
Outcome dump(const std::string& args) {
    const std::string command = std::string("\"") + SG_TOOL + "\" dump " + args + " 2>&1";
    return sg::test::runCommand(command);
}

std::string scene(const char* file) {
    return std::string("\"") + SG_SCENES_DIR + "/" + file + "\"";
}
std::string data(const char* file) {
    return std::string("\"") + SG_TEST_DATA + "/" + file + "\"";
}

// The printed document, parsed; fails the test when the run failed.
json dumped(const std::string& args) {
    const Outcome run = dump(args);
    EXPECT_EQ(run.status, 0) << run.out;
    return json::parse(run.out);
}

const json& node(const json& document, const std::string& path) {
    for (const json& n : document.at("nodes")) {
        if (n.at("path") == path)
            return n;
    }
    ADD_FAILURE() << "no node " << path;
    static const json none = json::object();
    return none;
}

glm::dvec3 worldPosition(const json& n) {
    const json& m = n.at("world");
    return {m.at(12).get<double>(), m.at(13).get<double>(), m.at(14).get<double>()};
}

glm::dquat localRotation(const json& n) {
    const json& r = n.at("local").at("rotation");
    return glm::dquat(r.at(3).get<double>(), r.at(0).get<double>(), r.at(1).get<double>(),
                      r.at(2).get<double>());
}

// The angle of the turn from a to b, from its sine and cosine: 2 acos(|a . b|) alone has no
// precision near 0, where a float quaternion's last ulp (6e-8 in the dot) reads as 0.03 degrees.
double degreesBetween(const glm::dquat& a, const glm::dquat& b) {
    const glm::dquat d = glm::conjugate(a) * b;
    return glm::degrees(2.0 * std::atan2(glm::length(glm::dvec3(d.x, d.y, d.z)), std::abs(d.w)));
}

// Unity's Quaternion.Euler(x, y, z) in degrees.
glm::dquat euler(double x, double y, double z) {
    return glm::angleAxis(glm::radians(y), glm::dvec3(0, 1, 0)) *
           glm::angleAxis(glm::radians(x), glm::dvec3(1, 0, 0)) *
           glm::angleAxis(glm::radians(z), glm::dvec3(0, 0, 1));
}

void expectNear(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

TEST(SgDump, StaticSceneInHierarchyOrder) {
    const json document = dumped(scene("simple_solar.json"));
    EXPECT_EQ(document.at("time"), 0);
    const json& nodes = document.at("nodes");
    ASSERT_EQ(nodes.size(), 9u);
    EXPECT_EQ(nodes.at(2).at("path"), "SimpleSolar");
    EXPECT_EQ(nodes.at(8).at("path"), "SimpleSolar/Earth/Moon/MoonObject");
    const json& moon = node(document, "SimpleSolar/Earth/Moon");
    EXPECT_EQ(moon.at("local").at("position"), json::parse("[2, 0, 0]"));
    EXPECT_EQ(moon.at("local").at("rotation"), json::parse("[0, 0, 0, 1]"));
    EXPECT_EQ(moon.at("local").at("scale"), json::parse("[1, 1, 1]"));
    EXPECT_EQ(moon.at("world"), json::parse("[1,0,0,0, 0,1,0,0, 0,0,1,0, 8,0,0,1]"));
    // Shortest round-trip floats: 0.6f prints as 0.6, not 0.60000002384185791.
    EXPECT_NE(dump(scene("simple_solar.json")).out.find(R"("scale": [0.6, 0.6, 0.6])"),
              std::string::npos);
}

// Orbit: Earth at 40 degrees/s on the circle of radius 6 about the Sun, counter-clockwise seen
// from above (+Y): (6 cos a, 0, -6 sin a). The Moon: 90 degrees/s, radius 2, about the Earth.
TEST(SgDump, EarthAndMoonOrbit) {
    const double t = 1.0;
    const json document = dumped(scene("simple_solar.json") + " --time 1");
    EXPECT_EQ(document.at("time"), 1);
    const double a = glm::radians(40.0 * t), b = glm::radians(90.0 * t);
    const glm::dvec3 earth(6 * std::cos(a), 0, -6 * std::sin(a));
    expectNear(worldPosition(node(document, "SimpleSolar/Earth")), earth, 1e-4);
    expectNear(worldPosition(node(document, "SimpleSolar/Earth/Moon")),
               earth + glm::dvec3(2 * std::cos(b), 0, -2 * std::sin(b)), 1e-4);
    // The Sun's tilt does not tilt the orbit: the Earth is not the Sun's child.
    EXPECT_NEAR(worldPosition(node(document, "SimpleSolar/Earth")).y, 0.0, 1e-6);
}

// Spinner: the wheel turns 100 degrees/s about its own Z, after its (0, 90, 90) placement.
TEST(SgDump, WheelSpinsAtItsSpeed) {
    const double t = 0.5;
    const json document = dumped(scene("simple_car.json") + " --time 0.5");
    const glm::dquat expected =
        euler(0, 90, 90) * glm::angleAxis(glm::radians(100.0 * t), glm::dvec3(0, 0, 1));
    EXPECT_LT(degreesBetween(localRotation(node(document, "SimpleCar/Wheel1")), expected), 1e-3);
    EXPECT_LT(degreesBetween(localRotation(node(document, "SimpleCar/Wheel4")), expected), 1e-3);
}

// Bouncer: x = 3 sin(5 t) for the car, the wheels carried along.
TEST(SgDump, CarBouncesAlongX) {
    const double t = 0.3;
    const json document = dumped(scene("simple_car.json") + " --time 0.3 --dt 0.01");
    const double x = 3 * std::sin(5 * t);
    expectNear(worldPosition(node(document, "SimpleCar")), {x, 0, 0}, 1e-5);
    expectNear(worldPosition(node(document, "SimpleCar/Wheel2")), {x + 1, -0.5, -1}, 1e-5);
}

// Mover: W held from 0 to 1 s drives 10 units along the cube's forward (+Z); then it stops.
TEST(SgDump, MoverDrivesForwardWhileWIsHeld) {
    const json document =
        dumped(scene("simple_transform.json") + " --time 2 --input " + data("mover_forward.txt"));
    expectNear(worldPosition(node(document, "Cube")), {0, 0, 10}, 1e-4);
    // The other cubes stay where the file put them.
    expectNear(worldPosition(node(document, "CubeTransform/White")), {0, 0, 0}, 0);
}

// RotateFromTo after one Space press: the remaining angle to toRotation shrinks as
// 90 exp(-smooth t) (smooth = 2), whatever the step.
TEST(SgDump, RotateFromToApproachesTo) {
    const double t = 1.0;
    for (const char* dt : {"0.01", "0.05"}) {
        const json document = dumped(scene("simple_cube3d.json") + " --time 1 --dt " + dt +
                                     " --input " + data("space_tap.txt"));
        const double left = degreesBetween(
            localRotation(node(document, "SimpleCube3D/LeftPivotPoint")), euler(0, -90, 0));
        EXPECT_NEAR(left, 90 * std::exp(-2 * t), 1e-3) << "dt " << dt;
        const double front = degreesBetween(
            localRotation(node(document, "SimpleCube3D/FrontPivotPoint")), euler(90, 0, 0));
        EXPECT_NEAR(front, 90 * std::exp(-2 * t), 1e-3) << "dt " << dt;
    }
    // Without the press nothing folds.
    const json still = dumped(scene("simple_cube3d.json") + " --time 1");
    EXPECT_EQ(node(still, "SimpleCube3D/LeftPivotPoint").at("local").at("rotation"),
              json::parse("[0, 0, 0, 1]"));
}

// Orbits listed before the Bouncer they follow (one follows the Bouncer's node's child) run after
// it in each frame: every node where the scene with the Bouncer first has it, to the bit, at
// every time (in hierarchy order the early ones would trail by a step).
TEST(SgDump, OrbitsFollowABouncerListedAfterThemInTheSameFrame) {
    for (const char* t : {"0.1", "0.5", "1", "2.35"}) {
        SCOPED_TRACE(std::string("at ") + t + " s");
        const json reversed = dumped(data("orbit_lag.json") + " --time " + t);
        const json forward = dumped(data("orbit_lag_forward.json") + " --time " + t);
        ASSERT_EQ(reversed.at("nodes").size(), 5u);
        for (const json& n : reversed.at("nodes")) {
            const std::string path = n.at("path").get<std::string>();
            EXPECT_EQ(n.at("world"), node(forward, path).at("world")) << path;
        }
        const glm::dvec3 early = worldPosition(node(reversed, "Early"));
        const glm::dvec3 bouncer = worldPosition(node(reversed, "T"));
        EXPECT_NEAR(glm::length(early - bouncer), 5.0, 1e-4) << "Early keeps its radius";
    }
}

TEST(SgDump, LoadErrorsExitOne) {
    const Outcome bad = dump(data("bad_reference.json"));
    EXPECT_EQ(bad.status, 1);
    EXPECT_NE(bad.out.find("bad_reference.json: /nodes/0/children/1/behaviours/0/objectToOrbit: "
                           "no node at path 'SimpleSolar/Sunn'"),
              std::string::npos)
        << bad.out;
    const Outcome key =
        dump(scene("simple_transform.json") + " --time 1 --input " + data("bad_key.txt"));
    EXPECT_EQ(key.status, 1);
    EXPECT_NE(key.out.find("bad_key.txt:2: unknown key 'Shift'"), std::string::npos) << key.out;
}

}  // namespace
