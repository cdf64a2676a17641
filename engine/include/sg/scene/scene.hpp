// sg/scene/scene.hpp: a TransformTree plus what hangs on its nodes (meshes, cameras, a light,
// behaviours) and the frame loop that runs the behaviours.
//
// A Scene is what scene files load into, what `sg dump` prints and what renderers draw. It owns
// its TransformTree on the heap, so moving a Scene keeps every Transform (and every behaviour's
// NodeReference) valid.
//
// Frame loop: step(dt, input) advances time by dt, runs start() on behaviours that have not
// started, then update() on every enabled behaviour, in the frame order (hierarchy order, with a
// behaviour that references a node moved after the behaviours that move it: see step()), then
// updates the world matrices and ends the input frame. Deterministic: the same steps and input
// give the same scene.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "sg/behaviours/behaviour.hpp"
#include "sg/behaviours/input.hpp"
#include "sg/geometry/bounds.hpp"
#include "sg/geometry/builtin_mesh.hpp"
#include "sg/math/angle.hpp"
#include "sg/scene/component_store.hpp"
#include "sg/scene/mesh.hpp"
#include "sg/scene/transform.hpp"
#include "sg/scene/transform_tree.hpp"

namespace sg {

class FrameOrder;  // src/scene/frame_order.hpp

// Colours in scenes are sRGB, as colour pickers and Unity's inspector show them; renderers
// convert them to linear before lighting.
// A node shows either a built-in shape in one colour (scene files) or, when `asset` is set, a
// Mesh of its own with its materials (glTF); then `mesh`, `color` and `doubleSided` are unused.
struct MeshComponent {
    BuiltinMesh mesh = BuiltinMesh::Cube;
    glm::vec3 color{1.0f};
    bool doubleSided = false;  // draw the back side too (quads and planes seen from behind)
    std::shared_ptr<const Mesh> asset;
    // This node's morph weights (glTF node.weights, animated); empty means asset->defaultWeights.
    std::vector<float> morphWeights;
};

// The box around what the component draws, in its node's frame: the built-in shape's, or the
// union of its asset's primitives with the component's morph weights applied (its own, else the
// asset's defaults) and no skin (empty for an asset without vertices; a primitive without
// geometry adds none). Computed on each call, linear in an asset's vertices times its weighted
// targets. Pitfall: the framing camera of a scene without one and the viewer's grid ask for it
// every frame.
Bounds localBounds(const MeshComponent& mesh);

// A camera looking down its node's local -Z, +Y up (OpenGL, glTF). Unity's defaults.
// Perspective uses verticalFov; orthographic shows orthoHalfHeight above and below the axis
// (glTF's ymag). aspect 0 means "the image's"; glTF's aspectRatio sets it.
struct CameraComponent {
    enum class Projection : std::uint8_t { Perspective, Orthographic };
    Projection projection = Projection::Perspective;
    float verticalFov = radians(60.0f);
    float orthoHalfHeight = 1.0f;
    float aspect = 0.0f;
    float nearPlane = 0.3f;
    float farPlane = 1000.0f;  // +infinity: no far plane (perspective only, as in glTF)
};

// Light from infinitely far away travelling along its node's local -Z (glTF's convention).
struct DirectionalLightComponent {
    glm::vec3 color{1.0f};  // sRGB
    float intensity = 1.0f;
};

// KHR_lights_punctual point and spot lights, at their node's world position; a spot shines
// along the node's local -Z. Intensity in candela as glTF defines it; range 0 means unlimited.
struct PunctualLightComponent {
    enum class Type : std::uint8_t { Point, Spot };
    Type type = Type::Point;
    glm::vec3 color{1.0f};  // linear RGB (glTF's), unlike the sRGB of scene-file colours
    float intensity = 1.0f;
    float range = 0.0f;
    float innerConeAngle = 0.0f;            // radians, spot only
    float outerConeAngle = radians(45.0f);  // radians, spot only
};

class Scene {
  public:
    Scene();
    ~Scene();
    // Moving keeps the nodes where they are (the tree is on the heap): Transforms and handles into
    // a scene go on working in the Scene it was moved into. Pitfalls: a moved-from Scene may only
    // be destroyed or assigned to; and assigning a Scene over another destroys the old one's
    // nodes, so Transforms taken from it dangle as they do when a Scene is destroyed (take new
    // ones from the new scene, e.g. by find()).
    Scene(Scene&&) noexcept;
    Scene& operator=(Scene&&) noexcept;

    TransformTree& transforms() { return *tree_; }
    const TransformTree& transforms() const { return *tree_; }
    Transform create(std::string_view name, const Transform& parent = {});
    // Destroys the node's subtree and every component and behaviour on it. Safe inside a
    // behaviour's update(), its own node included: the behaviours are freed after the frame.
    // Pitfall: transforms().destroy() removes the nodes only; components keyed by their handles
    // stay in the stores (behaviours on them are dropped at the next step()).
    void destroy(const Transform& node);
    Transform find(std::string_view path) { return tree_->find(path); }

    // --- Components, at most one of each kind per node, keyed by node.handle().
    ComponentStore<MeshComponent>& meshes() { return meshes_; }
    const ComponentStore<MeshComponent>& meshes() const { return meshes_; }
    ComponentStore<CameraComponent>& cameras() { return cameras_; }
    const ComponentStore<CameraComponent>& cameras() const { return cameras_; }
    ComponentStore<DirectionalLightComponent>& lights() { return lights_; }
    const ComponentStore<DirectionalLightComponent>& lights() const { return lights_; }
    ComponentStore<PunctualLightComponent>& punctualLights() { return punctualLights_; }
    const ComponentStore<PunctualLightComponent>& punctualLights() const { return punctualLights_; }
    ComponentStore<SkinComponent>& skins() { return skins_; }
    const ComponentStore<SkinComponent>& skins() const { return skins_; }
    // visit(node, component) for each component in `store` (one of the above) whose node is
    // alive, in the store's order (not the hierarchy's). The walk every reader of the stores needs:
    // transforms().destroy() leaves components behind (the pitfall above). The visitor must not
    // add a component of a new node to `store`, remove one, or destroy a node that has one: that
    // moves the elements under the walk, which then throws InvalidArgument (collect the nodes,
    // change them after the walk).
    template <typename T, typename Visit>
    void forEachLive(const ComponentStore<T>& store, Visit&& visit) {
        const auto handles = store.handles();
        const auto values = store.values();
        const std::size_t layout = store.layoutChanges();
        for (std::size_t i = 0; i < handles.size(); ++i) {
            if (tree_->contains(handles[i]))
                visit(Transform(*tree_, handles[i]), values[i]);
            if (store.layoutChanges() != layout)
                throwStoreChangedDuringWalk();
        }
    }
    // Unity's Camera.main: the first camera in hierarchy order; null when there is none. O(1) for
    // one camera; with several, a walk of the hierarchy up to the first of them.
    Transform mainCamera();
    // The glTF scene's name when the scene is a glTF file's ("" otherwise, or unnamed), which
    // sg export writes back, so that --scene NAME picks it from the exported file too.
    std::string name;
    glm::vec3 ambient{0.2f};                   // sRGB ambient light colour
    glm::vec3 background{0.19f, 0.3f, 0.47f};  // sRGB clear colour (Unity's default skybox blue)

    // --- Behaviours. Added behaviours run from the next step(); a node's behaviours run in the
    // order they were added (but for one that references that node: step()). addBehaviour reads
    // the behaviour's parameters() once, for its references; it refuses a null behaviour and a node
    // of another scene (InvalidArgument) and a null or destroyed node (StaleHandle).
    Behaviour& addBehaviour(const Transform& node, std::unique_ptr<Behaviour> behaviour);
    template <typename B, typename... Args>
    B& addBehaviour(const Transform& node, Args&&... args) {
        return static_cast<B&>(
            addBehaviour(node, std::make_unique<B>(std::forward<Args>(args)...)));
    }
    // The behaviours on one node, in order (empty for none). StaleHandle for a dead node.
    std::vector<Behaviour*> behavioursOf(const Transform& node);
    std::size_t behaviourCount() const { return behaviourCount_; }

    // --- Time. One frame, in this order: time advances; start() runs on every enabled behaviour
    // that has not started, all of them before any update() (as Unity), so a Start() that reads
    // another node sees it as it was before the frame; update() runs on every enabled, started
    // behaviour; the world matrices are updated; input.endFrame().
    // Both passes take the behaviours in the frame order: hierarchy order (parents before
    // children, siblings in order, a node's behaviours in the order added), except that a
    // behaviour with a NodeReference parameter runs after every other behaviour on the referenced
    // node or on its ancestors (those move it), so it reads the node where this frame puts it.
    // Readers move no further than that (the stable topological order closest to hierarchy
    // order), so a scene whose references all point back keeps hierarchy order. References on a
    // cycle (A follows B, B follows A, directly or through ancestors) cannot all be satisfied:
    // when every behaviour left waits, the first in hierarchy order of those that wait on nothing
    // outside their cycle runs as if its wait were over, and sees its target a step late
    // (lateReferences() lists those). A behaviour disabled when the step begins sits the step out
    // (enabled during it, it runs from the next), so its references constrain nothing and close
    // no cycle. The order is made anew each step,
    // from the hierarchy, behaviours, their enabled flags and references as they are then
    // (src/scene/frame_order.hpp); without references it costs nothing beyond the hierarchy walk.
    // step() advances by deltaTime (finite, >= 0); stepTo() to exactly `time` (finite, not before
    // time()), which is what simulate() uses so that step ends never accumulate rounding.
    // InvalidArgument for other values and for a call from inside a behaviour. If a behaviour
    // throws, the exception leaves step() with the frame half done (matrices and input not ended);
    // an sg::Error does so with its code and "<Type>::update() on '<path>' at time <t>: " in front.
    void step(double deltaTime, Input& input);
    void stepTo(double time, Input& input);
    double time() const { return time_; }

    // A reference that the frame order cannot satisfy, because it lies on a cycle (A follows B
    // while B follows A, directly or through their ancestors): `reader`, on `readerNode`, reads
    // the node of `reference` before a behaviour of `mover`, which moves that node, has run, and
    // so sees it where it was a step before.
    struct LateReference {
        Behaviour* reader = nullptr;
        const NodeReference* reference = nullptr;
        Transform readerNode;
        Transform mover;  // the node of the behaviour that moves the referenced node later
        // Why, for warnings (scene files and sgview add where): "'B' is moved by a behaviour of
        // 'M', which follows 'R' in turn (the references form a cycle, which no order of the
        // frame satisfies)".
        std::string why() const;
    };
    // Every such reference of the order the next step() would use, by reader in hierarchy order;
    // empty without cycles. Costs what ordering a frame costs, plus O(behaviours). Drops the
    // behaviours of nodes destroyed through transforms() as step() would. InvalidArgument from
    // inside a behaviour.
    std::vector<LateReference> lateReferences();

  private:
    struct BehaviourSlot;
    using SlotList = std::vector<std::unique_ptr<BehaviourSlot>>;

    void checkOwnNode(const Transform& node, const char* where) const;
    [[noreturn]] static void throwStoreChangedDuringWalk();
    void collectHierarchyOrder();
    void computeReferenceOrder();
    void collectFrameOrder();
    void dropBehavioursOf(TransformHandle node);
    void runFrame(const FrameTime& frame, Input& input);
    void runFrameTo(double time, Input& input, const char* where);

    std::unique_ptr<TransformTree> tree_;
    ComponentStore<MeshComponent> meshes_;
    ComponentStore<CameraComponent> cameras_;
    ComponentStore<DirectionalLightComponent> lights_;
    ComponentStore<PunctualLightComponent> punctualLights_;
    ComponentStore<SkinComponent> skins_;
    // Behaviours per node, and a per-slot-index filter that lets the frame's hierarchy walk skip
    // nodes without behaviours without a hash lookup (it may be stale-true, never stale-false).
    ComponentStore<SlotList> behaviours_;
    std::vector<bool> mayHaveBehaviours_;
    std::size_t behaviourCount_ = 0;
    // Behaviours with reference parameters, and the ordering they need (made for the first one).
    std::size_t referencingCount_ = 0;
    std::unique_ptr<FrameOrder> referenceOrder_;
    // Per frame: the snapshot of the order, and behaviours destroyed during the frame, which
    // live until it ends so that the snapshot never points at freed memory. reordered_ is where
    // the reference order is built.
    std::vector<BehaviourSlot*> frameOrder_;
    std::vector<BehaviourSlot*> reordered_;
    std::vector<std::unique_ptr<BehaviourSlot>> destroyedThisFrame_;
    bool inFrame_ = false;
    double time_ = 0.0;
};

}  // namespace sg
