// Scene: the frame loop (hierarchy order, start once, enabling, edits during a frame), destroy
// and components, the main camera.

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "behaviour_support.hpp"
#include "sg/scene/scene.hpp"

namespace sg {
namespace {

using test::errorMessage;
using test::Recorder;

struct SceneLoop : ::testing::Test {
    Scene scene;
    Input input;
    std::vector<std::string> log;
    Recorder& add(const Transform& node, std::string label) {
        return scene.addBehaviour<Recorder>(node, log, std::move(label));
    }
    std::vector<std::string> updates() const {
        std::vector<std::string> out;
        for (const std::string& line : log) {
            if (line.starts_with("update "))
                out.push_back(line.substr(7));
        }
        return out;
    }
};

// Parents before children, siblings in order, a node's behaviours in the order added, whatever
// the order of creation and of adding.
TEST_F(SceneLoop, UpdatesRunInHierarchyOrder) {
    Transform a = scene.create("A");
    Transform d = scene.create("D");
    Transform b = scene.create("B", a);
    Transform c = scene.create("C", b);
    Transform e = scene.create("E", a);
    add(c, "C");
    add(d, "D");
    add(e, "E");
    add(a, "A1");
    add(b, "B");
    add(a, "A2");
    scene.step(0.1, input);
    EXPECT_EQ(updates(), (std::vector<std::string>{"A1", "A2", "B", "C", "E", "D"}));

    log.clear();
    e.setAsFirstSibling();  // A: E, B
    c.setParent(d);         // D: C
    scene.step(0.1, input);
    EXPECT_EQ(updates(), (std::vector<std::string>{"A1", "A2", "E", "B", "D", "C"}));
}

TEST_F(SceneLoop, StartRunsOnceBeforeTheFirstUpdateAndAllStartsComeFirst) {
    Transform a = scene.create("A");
    add(a, "A");
    add(scene.create("B"), "B");
    scene.step(0.1, input);
    scene.step(0.1, input);
    scene.step(0.1, input);
    EXPECT_EQ(log, (std::vector<std::string>{"start A", "start B", "update A", "update B",
                                             "update A", "update B", "update A", "update B"}));
}

TEST_F(SceneLoop, FrameTimeIsTheEndOfTheStep) {
    Recorder& r = add(scene.create("A"), "A");
    scene.step(0.25, input);
    scene.step(0.5, input);
    ASSERT_EQ(r.frames.size(), 2u);
    EXPECT_EQ(r.frames[0].deltaTime, 0.25);
    EXPECT_EQ(r.frames[0].time, 0.25);
    EXPECT_EQ(r.frames[1].deltaTime, 0.5);
    EXPECT_EQ(r.frames[1].time, 0.75);
    EXPECT_EQ(scene.time(), 0.75);
}

TEST_F(SceneLoop, DisabledBehavioursNeitherStartNorUpdate) {
    Recorder& r = add(scene.create("A"), "A");
    r.enabled = false;
    scene.step(0.1, input);
    EXPECT_TRUE(log.empty());
    r.enabled = true;
    scene.step(0.1, input);
    r.enabled = false;
    scene.step(0.1, input);
    EXPECT_EQ(log, (std::vector<std::string>{"start A", "update A"}));
}

TEST_F(SceneLoop, BehavioursAddedDuringAFrameRunFromTheNext) {
    Transform a = scene.create("A");
    Recorder& r = add(a, "A");
    r.action = [&](BehaviourContext& c) {
        if (log.size() == 2)
            add(c.scene.create("New", c.transform), "New");  // first frame only
    };
    scene.step(0.1, input);
    EXPECT_EQ(log, (std::vector<std::string>{"start A", "update A"}));
    scene.step(0.1, input);
    EXPECT_EQ(log, (std::vector<std::string>{"start A", "update A", "start New", "update A",
                                             "update New"}));
}

// A behaviour may destroy nodes, its own included, mid-frame: the destroyed behaviours do not
// run, and nothing is freed under the loop's feet (ASan checks this).
TEST_F(SceneLoop, DestroyingNodesDuringAFrameIsSafe) {
    Transform a = scene.create("A");
    Transform b = scene.create("B");
    Transform bChild = scene.create("BChild", b);
    Transform c = scene.create("C");
    add(a, "A").action = [&](BehaviourContext& context) {
        if (context.scene.transforms().contains(b.handle()))
            context.scene.destroy(b);
    };
    add(b, "B");
    add(bChild, "BChild");
    Recorder& self = add(c, "C");
    self.action = [&](BehaviourContext& context) { context.scene.destroy(context.transform); };
    add(c, "C2");  // same node, after the one that destroys it
    scene.step(0.1, input);
    EXPECT_EQ(updates(), (std::vector<std::string>{"A", "C"}));
    EXPECT_EQ(scene.behaviourCount(), 1u);
    log.clear();
    scene.step(0.1, input);
    EXPECT_EQ(updates(), (std::vector<std::string>{"A"}));
}

// Destroyed through the tree, behind the scene's back, mid-frame: skipped too.
TEST_F(SceneLoop, NodesDestroyedThroughTheTreeDuringAFrameAreSkipped) {
    Transform a = scene.create("A");
    Transform b = scene.create("B");
    add(a, "A").action = [&](BehaviourContext& c) {
        if (c.scene.transforms().contains(b.handle()))
            c.scene.transforms().destroy(b);
    };
    add(b, "B");
    scene.step(0.1, input);
    scene.step(0.1, input);
    EXPECT_EQ(updates(), (std::vector<std::string>{"A", "A"}));
    EXPECT_EQ(scene.behaviourCount(), 1u);
}

// Nodes created after the last addBehaviour lie beyond the per-slot filter; the walk checks.
TEST_F(SceneLoop, NodesCreatedAfterTheBehavioursAreWalkedSafely) {
    Transform first = scene.create("First");
    add(scene.create("A"), "A");
    for (int i = 0; i < 1000; ++i)
        scene.create("N" + std::to_string(i));
    first.setAsLastSibling();  // the walk now passes all of them before reaching A's end
    add(first, "First");
    scene.step(0.1, input);
    EXPECT_EQ(updates(), (std::vector<std::string>{"A", "First"}));
}

TEST_F(SceneLoop, StepRejectsBadTimesAndReentry) {
    EXPECT_EQ(errorMessage([&] { scene.step(-0.1, input); }, ErrorCode::InvalidArgument),
              "Scene::step(): deltaTime must be finite and >= 0, got -0.1");
    EXPECT_EQ(errorMessage([&] { scene.step(std::nan(""), input); }, ErrorCode::InvalidArgument),
              "Scene::step(): deltaTime must be finite and >= 0, got nan");
    scene.step(1.0, input);
    EXPECT_EQ(errorMessage([&] { scene.stepTo(0.5, input); }, ErrorCode::InvalidArgument),
              "Scene::stepTo(): time 0.5 is before the scene's time 1");
    Recorder& r = add(scene.create("A"), "A");
    r.action = [&](BehaviourContext& c) { c.scene.step(0.1, input); };
    // Named as every error of a behaviour's update is: which one called, on which node, when.
    EXPECT_EQ(errorMessage([&] { scene.step(0.1, input); }, ErrorCode::InvalidArgument),
              "Recorder::update() on 'A' at time 1.1: Scene::step(): called from a behaviour "
              "during a frame");
    r.action = [&](BehaviourContext& c) { c.scene.stepTo(5.0, input); };
    EXPECT_EQ(errorMessage([&] { scene.stepTo(1.5, input); }, ErrorCode::InvalidArgument),
              "Recorder::update() on 'A' at time 1.5: Scene::stepTo(): called from a behaviour "
              "during a frame");
    r.action = nullptr;
    scene.step(0.1, input);  // the failed frames left the scene usable
    EXPECT_EQ(r.frames.size(), 3u);
}

// A finite deltaTime whose sum with the scene's time overflows is step()'s error, in its words.
TEST_F(SceneLoop, StepNamesAnOverflowingTime) {
    scene.step(1e308, input);
    EXPECT_EQ(errorMessage([&] { scene.step(1e308, input); }, ErrorCode::InvalidArgument),
              "Scene::step(): the scene's time 1e+308 plus deltaTime 1e+308 is beyond the range "
              "of a double");
    EXPECT_EQ(scene.time(), 1e308);
}

TEST_F(SceneLoop, StepUpdatesWorldMatricesAndEndsTheInputFrame) {
    Transform a = scene.create("A");
    add(a, "A").action = [](BehaviourContext& c) { c.transform.translate({1, 0, 0}); };
    input.press(Key::W);
    scene.step(0.1, input);
    EXPECT_FALSE(input.pressed(Key::W));
    EXPECT_TRUE(input.held(Key::W));
    EXPECT_EQ(glm::vec3(a.worldAffine()[3]), glm::vec3(1, 0, 0));
}

TEST(Scene, AddBehaviourChecksItsArguments) {
    Scene scene, other;
    Transform a = scene.create("A");
    Transform stranger = other.create("Stranger");
    std::vector<std::string> log;
    EXPECT_EQ(errorMessage([&] { scene.addBehaviour(a, nullptr); }, ErrorCode::InvalidArgument),
              "Scene::addBehaviour(): null behaviour for 'A'");
    EXPECT_EQ(errorMessage([&] { scene.addBehaviour<Recorder>(stranger, log, "x"); },
                           ErrorCode::InvalidArgument),
              "Scene::addBehaviour(): the transform belongs to another scene");
    EXPECT_EQ(errorMessage([&] { scene.addBehaviour<Recorder>(Transform(), log, "x"); },
                           ErrorCode::StaleHandle),
              "Scene::addBehaviour(): null transform");
    scene.destroy(a);
    EXPECT_EQ(
        errorMessage([&] { scene.addBehaviour<Recorder>(a, log, "x"); }, ErrorCode::StaleHandle),
        "Scene::addBehaviour(): the transform's node was destroyed");
    EXPECT_EQ(scene.behaviourCount(), 0u);
}

TEST(Scene, BehavioursOfListsANodesBehavioursInOrder) {
    Scene scene;
    std::vector<std::string> log;
    Transform a = scene.create("A");
    Behaviour& first = scene.addBehaviour<Recorder>(a, log, "1");
    Behaviour& second = scene.addBehaviour<Recorder>(a, log, "2");
    EXPECT_EQ(scene.behavioursOf(a), (std::vector<Behaviour*>{&first, &second}));
    EXPECT_TRUE(scene.behavioursOf(scene.create("B")).empty());
    EXPECT_EQ(scene.behaviourCount(), 2u);
}

TEST(Scene, DestroyRemovesTheSubtreesComponentsAndBehaviours) {
    Scene scene;
    std::vector<std::string> log;
    Transform car = scene.create("Car");
    Transform body = scene.create("Body", car);
    Transform wheel = scene.create("Wheel", body);
    Transform keep = scene.create("Keep");
    for (const Transform& t : {car, body, wheel, keep}) {
        scene.meshes().set(t.handle(), {});
        scene.addBehaviour<Recorder>(t, log, t.name());
    }
    scene.cameras().set(wheel.handle(), {});
    scene.lights().set(body.handle(), {});
    scene.cameras().set(keep.handle(), {});

    scene.destroy(body);
    EXPECT_FALSE(body.alive());
    EXPECT_FALSE(wheel.alive());
    EXPECT_EQ(scene.meshes().size(), 2u);
    EXPECT_NE(scene.meshes().find(car.handle()), nullptr);
    EXPECT_NE(scene.meshes().find(keep.handle()), nullptr);
    EXPECT_EQ(scene.cameras().size(), 1u);
    EXPECT_TRUE(scene.lights().empty());
    EXPECT_EQ(scene.behaviourCount(), 2u);
    Input input;
    scene.step(0.1, input);
    EXPECT_EQ(log,
              (std::vector<std::string>{"start Car", "start Keep", "update Car", "update Keep"}));
    EXPECT_EQ(errorMessage([&] { scene.destroy(body); }, ErrorCode::StaleHandle),
              "Scene::destroy(): the transform's node was destroyed");
}

// forEachLive() walks the store's arrays: a visitor that moves them gets an error, not a read of
// freed or moved elements. Replacing the component of a node that has one moves nothing.
TEST(Scene, ForEachLiveRefusesAVisitorThatChangesTheStore) {
    constexpr const char* message =
        "Scene::forEachLive(): the visitor added or removed a component of the store it walks (or "
        "destroyed a node that has one)";
    struct Case {
        const char* name;
        void (*change)(Scene&, const Transform& visited);
    };
    const Case cases[] = {
        {"a component of a new node",
         [](Scene& s, const Transform&) { s.meshes().set(s.create("New").handle(), {}); }},
        {"removing the visited one",
         [](Scene& s, const Transform& node) { s.meshes().remove(node.handle()); }},
        {"destroying the visited node", [](Scene& s, const Transform& node) { s.destroy(node); }},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        Scene scene;
        for (const char* name : {"A", "B", "C", "D"})
            scene.meshes().set(scene.create(name).handle(), {});
        int visits = 0;
        EXPECT_EQ(errorMessage(
                      [&] {
                          scene.forEachLive(scene.meshes(),
                                            [&](const Transform& node, const MeshComponent&) {
                                                ++visits;
                                                c.change(scene, node);
                                            });
                      },
                      ErrorCode::InvalidArgument),
                  message);
        EXPECT_EQ(visits, 1);
    }

    Scene scene;
    for (const char* name : {"A", "B"})
        scene.meshes().set(scene.create(name).handle(), {});
    int visits = 0;
    scene.forEachLive(scene.meshes(), [&](const Transform& node, const MeshComponent&) {
        ++visits;
        scene.meshes().set(node.handle(), {});
    });
    EXPECT_EQ(visits, 2);
}

// Behaviours on nodes destroyed through the tree (bypassing the scene) are dropped, not run.
TEST(Scene, BehavioursOnNodesDestroyedThroughTheTreeAreDropped) {
    Scene scene;
    std::vector<std::string> log;
    Transform a = scene.create("A");
    scene.addBehaviour<Recorder>(a, log, "A");
    scene.addBehaviour<Recorder>(scene.create("B"), log, "B");
    scene.transforms().destroy(a);
    scene.create("Reuses A's slot");
    Input input;
    scene.step(0.1, input);
    EXPECT_EQ(log, (std::vector<std::string>{"start B", "update B"}));
    EXPECT_EQ(scene.behaviourCount(), 1u);
}

// The node that takes a dead node's slot keeps its own behaviours running, frame after frame:
// dropping the dead node's once cleared the slot's "may have behaviours" mark for both.
TEST(Scene, BehavioursOfANodeInADeadNodesSlotKeepRunning) {
    Scene scene;
    std::vector<std::string> log;
    Transform a = scene.create("A");
    scene.addBehaviour<Recorder>(a, log, "A");
    scene.transforms().destroy(a);
    const Transform b = scene.create("B");
    ASSERT_EQ(b.handle().index, a.handle().index);
    scene.addBehaviour<Recorder>(b, log, "B");
    Input input;
    for (int frame = 0; frame < 3; ++frame)
        scene.step(0.1, input);
    EXPECT_EQ(log, (std::vector<std::string>{"start B", "update B", "update B", "update B"}));
    EXPECT_EQ(scene.behaviourCount(), 1u);
}

TEST(Scene, MainCameraIsTheFirstCameraInHierarchyOrder) {
    Scene scene;
    EXPECT_FALSE(scene.mainCamera());
    Transform rig = scene.create("Rig");
    Transform late = scene.create("Late");
    Transform nested = scene.create("Nested", rig);
    scene.cameras().set(late.handle(), {});
    EXPECT_EQ(scene.mainCamera(), late);
    scene.cameras().set(nested.handle(), {});
    EXPECT_EQ(scene.mainCamera(), nested);  // Rig comes before Late
    late.setAsFirstSibling();
    EXPECT_EQ(scene.mainCamera(), late);
    scene.destroy(late);
    EXPECT_EQ(scene.mainCamera(), nested);
    scene.destroy(rig);
    EXPECT_FALSE(scene.mainCamera());
}

TEST(Scene, MovingKeepsTransformsAndBehavioursValid) {
    Scene scene;
    std::vector<std::string> log;
    Transform a = scene.create("A");
    scene.addBehaviour<Recorder>(a, log, "A").action = [](BehaviourContext& c) {
        c.transform.translate({0, 1, 0});
    };
    Scene moved = std::move(scene);
    Input input;
    moved.step(0.1, input);
    EXPECT_EQ(a.position(), glm::vec3(0, 1, 0));
    EXPECT_EQ(moved.find("A"), a);
    Scene assigned;
    assigned = std::move(moved);
    assigned.step(0.1, input);
    EXPECT_EQ(a.position(), glm::vec3(0, 2, 0));
}

}  // namespace
}  // namespace sg
