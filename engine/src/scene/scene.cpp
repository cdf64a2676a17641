// Scene: nodes, their components and behaviours, and the frame loop.

#include "sg/scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

#include "core/in_quotes.hpp"
#include "scene/frame_order.hpp"
#include "sg/core/error.hpp"
#include "sg/core/number_text.hpp"

namespace sg {

Bounds localBounds(const MeshComponent& mesh) {
    if (!mesh.asset)
        return builtinMeshBounds(mesh.mesh);
    const std::vector<float>& weights =
        mesh.morphWeights.empty() ? mesh.asset->defaultWeights : mesh.morphWeights;
    Bounds box;
    for (const MeshPrimitive& primitive : mesh.asset->primitives) {
        // A primitive without geometry draws nothing: the renderer refuses it, naming it, and
        // the box is what the others draw, as for an asset without vertices.
        if (primitive.geometry == nullptr)
            continue;
        const MeshData& geometry = *primitive.geometry;
        const std::size_t targets = std::min(weights.size(), geometry.morphTargets.size());
        for (std::size_t v = 0; v < geometry.positions.size(); ++v) {
            // Where the renderer draws the vertex: its position plus each target's weighted
            // offset (a target without positions moves none).
            glm::vec3 p = geometry.positions[v];
            for (std::size_t t = 0; t < targets; ++t) {
                const std::vector<glm::vec3>& offsets = geometry.morphTargets[t].positions;
                if (weights[t] != 0.0f && v < offsets.size())
                    p += weights[t] * offsets[v];
            }
            box.add(p);
        }
    }
    return box;
}

namespace {

// "Mover::update() on 'Cube' at time 6.1": where a behaviour's call went wrong.
std::string behaviourCall(const Behaviour& behaviour, const char* call, const Transform& node,
                          double time) {
    const std::string where = node.alive() ? inQuotes(node.path()) : "a destroyed node";
    return std::string(behaviour.typeName()) + "::" + call + "() on " + where + " at time " +
           numberText(time);
}

// Runs start() or update() (`call`). Whatever sg::Error it throws gets the behaviour, its node
// and the time in front, its code kept: the Transform calls refuse values that are not finite
// (a speed or distance so large that the motion leaves the range of 32-bit floats) and world
// setters refuse a singular parent, and either names only the node it moved, not which
// behaviour moved it or when. A message that starts with the same "Orbit::update(): " loses
// that start, which the prefix repeats.
template <typename Call>
void runNamed(const Behaviour& behaviour, const char* call, const BehaviourContext& context,
              Call&& run) {
    try {
        run();
    } catch (const Error& e) {
        std::string_view what = e.what();
        const std::string own = std::string(behaviour.typeName()) + "::" + call + "(): ";
        if (what.starts_with(own))
            what.remove_prefix(own.size());
        throw Error(e.code(),
                    behaviourCall(behaviour, call, context.transform, context.frame.time) + ": " +
                        std::string(what));
    }
}

}  // namespace

// Heap-allocated, so that the frame's snapshot can point at slots while behaviours add others.
struct Scene::BehaviourSlot {
    TransformHandle node;
    std::unique_ptr<Behaviour> behaviour;
    // Its reference parameters, taken once: a behaviour's parameter list never changes, and
    // asking for it every frame would allocate.
    std::vector<NodeReference*> references;
    bool started = false;
    bool destroyed = false;  // its node was destroyed during the frame; it awaits freeing
};

Scene::Scene() : tree_(std::make_unique<TransformTree>()) {}
Scene::~Scene() = default;
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;

Transform Scene::create(std::string_view name, const Transform& parent) {
    return tree_->create(name, parent);
}

void Scene::throwStoreChangedDuringWalk() {
    throw Error(ErrorCode::InvalidArgument,
                "Scene::forEachLive(): the visitor added or removed a component of the store it "
                "walks (or destroyed a node that has one)");
}

void Scene::checkOwnNode(const Transform& node, const char* where) const {
    if (!node)
        throw Error(ErrorCode::StaleHandle, std::string(where) + ": null transform");
    if (node.tree() != tree_.get()) {
        throw Error(ErrorCode::InvalidArgument,
                    std::string(where) + ": the transform belongs to another scene");
    }
    if (!node.alive()) {
        throw Error(ErrorCode::StaleHandle,
                    std::string(where) + ": the transform's node was destroyed");
    }
}

// --- Destruction -------------------------------------------------------------------------------

void Scene::dropBehavioursOf(TransformHandle node) {
    SlotList* slots = behaviours_.find(node);
    if (slots == nullptr)
        return;
    behaviourCount_ -= slots->size();
    for (const auto& slot : *slots)
        referencingCount_ -= slot->references.empty() ? 0 : 1;
    if (inFrame_) {
        for (auto& slot : *slots) {
            slot->destroyed = true;
            destroyedThisFrame_.push_back(std::move(slot));
        }
    }
    behaviours_.remove(node);
    // A dead node's slot may have a new owner by now, with behaviours of its own: its mark stays
    // (a mark may be stale-true, never stale-false).
    if (tree_->contains(node))
        mayHaveBehaviours_[node.index] = false;
}

void Scene::destroy(const Transform& node) {
    checkOwnNode(node, "Scene::destroy()");
    const bool anyComponents = !meshes_.empty() || !cameras_.empty() || !lights_.empty() ||
                               !punctualLights_.empty() || !skins_.empty() || !behaviours_.empty();
    if (anyComponents) {
        // Walk the subtree through its links: unlike hierarchyOrder() this never relayouts, so a
        // destroy stays O(subtree) as TransformTree::destroy is.
        std::vector<Transform> pending{node};
        while (!pending.empty()) {
            const Transform t = pending.back();
            pending.pop_back();
            const TransformHandle handle = t.handle();
            meshes_.remove(handle);
            cameras_.remove(handle);
            lights_.remove(handle);
            punctualLights_.remove(handle);
            skins_.remove(handle);
            dropBehavioursOf(handle);
            for (Transform child : t.children())
                pending.push_back(child);
        }
    }
    tree_->destroy(node);
}

Transform Scene::mainCamera() {
    if (cameras_.empty())
        return {};
    if (cameras_.size() == 1) {
        const TransformHandle only = cameras_.handles()[0];
        return tree_->contains(only) ? Transform(*tree_, only) : Transform();
    }
    for (Transform t : tree_->hierarchyOrder()) {
        if (cameras_.find(t.handle()) != nullptr)
            return t;
    }
    return {};
}

// --- Behaviours --------------------------------------------------------------------------------

Behaviour& Scene::addBehaviour(const Transform& node, std::unique_ptr<Behaviour> behaviour) {
    constexpr const char* where = "Scene::addBehaviour()";
    checkOwnNode(node, where);
    if (!behaviour) {
        throw Error(ErrorCode::InvalidArgument,
                    std::string(where) + ": null behaviour for " + inQuotes(node.path()));
    }
    const TransformHandle handle = node.handle();
    auto slot = std::make_unique<BehaviourSlot>();
    slot->node = handle;
    for (const Parameter& parameter : behaviour->parameters()) {
        if (NodeReference* const* reference = std::get_if<NodeReference*>(&parameter.value))
            slot->references.push_back(*reference);
    }
    if (!slot->references.empty() && !referenceOrder_)
        referenceOrder_ = std::make_unique<FrameOrder>();
    if (mayHaveBehaviours_.size() <= handle.index)
        mayHaveBehaviours_.resize(handle.index + 1);
    SlotList* slots = behaviours_.find(handle);
    if (slots == nullptr)
        slots = &behaviours_.set(handle, {});
    slot->behaviour = std::move(behaviour);
    Behaviour& added = *slot->behaviour;
    const bool referencing = !slot->references.empty();
    slots->push_back(std::move(slot));
    mayHaveBehaviours_[handle.index] = true;
    ++behaviourCount_;
    referencingCount_ += referencing ? 1 : 0;
    return added;
}

std::vector<Behaviour*> Scene::behavioursOf(const Transform& node) {
    checkOwnNode(node, "Scene::behavioursOf()");
    std::vector<Behaviour*> out;
    if (const SlotList* slots = behaviours_.find(node.handle())) {
        for (const auto& slot : *slots)
            out.push_back(slot->behaviour.get());
    }
    return out;
}

// --- Frame loop --------------------------------------------------------------------------------

void Scene::collectHierarchyOrder() {
    frameOrder_.clear();
    if (behaviourCount_ == 0)
        return;
    for (Transform t : tree_->hierarchyOrder()) {
        const TransformHandle handle = t.handle();
        if (handle.index >= mayHaveBehaviours_.size() || !mayHaveBehaviours_[handle.index])
            continue;
        const SlotList* slots = behaviours_.find(handle);
        if (slots == nullptr)
            continue;
        for (const auto& slot : *slots)
            frameOrder_.push_back(slot.get());
        if (frameOrder_.size() == behaviourCount_)
            return;  // the rest has none: stop early
    }
    // Some behaviours sit on nodes destroyed behind the scene's back (transforms().destroy()).
    std::vector<TransformHandle> dead;
    for (const TransformHandle handle : behaviours_.handles()) {
        if (!tree_->contains(handle))
            dead.push_back(handle);
    }
    for (const TransformHandle handle : dead)
        dropBehavioursOf(handle);
}

// Hands the hierarchy order and the references' targets to referenceOrder_, which orders them.
// A disabled behaviour sits the frame out (collectFrameOrder()), so its references wait on
// nothing: otherwise a cycle through it was broken, and warned about, though it does not run
// (A -> B -> C -> A with C's disabled ran A before B, which it follows). It stays in the order,
// whose indices are frameOrder_'s, as a mover of its node; readers waiting on it lose nothing.
void Scene::computeReferenceOrder() {
    FrameOrder& order = *referenceOrder_;
    order.clear();
    for (const BehaviourSlot* slot : frameOrder_) {
        order.addBehaviour(slot->node);
        if (!slot->behaviour->enabled)
            continue;
        for (const NodeReference* reference : slot->references)
            order.addReference(reference->node);
    }
    order.compute(*tree_);
}

void Scene::collectFrameOrder() {
    collectHierarchyOrder();
    if (referencingCount_ != 0) {  // else hierarchy order as it is, at no cost
        computeReferenceOrder();
        const std::span<const std::uint32_t> order = referenceOrder_->order();
        if (!order.empty()) {
            reordered_.clear();
            for (const std::uint32_t index : order)
                reordered_.push_back(frameOrder_[index]);
            frameOrder_.swap(reordered_);
        }
    }
    // A behaviour disabled as the frame begins sits the frame out, even if one before it enables
    // it: its references did not order it, so it could run before what it reads.
    std::erase_if(frameOrder_, [](const BehaviourSlot* slot) { return !slot->behaviour->enabled; });
}

std::string Scene::LateReference::why() const {
    return inQuotes(reference->node.path()) + " is moved by a behaviour of " +
           inQuotes(mover.path()) + ", which follows " + inQuotes(readerNode.path()) +
           " in turn (the references form a cycle, which no order of the frame satisfies)";
}

std::vector<Scene::LateReference> Scene::lateReferences() {
    if (inFrame_) {
        throw Error(ErrorCode::InvalidArgument,
                    "Scene::lateReferences(): called from a behaviour during a frame");
    }
    std::vector<LateReference> out;
    collectHierarchyOrder();
    if (referencingCount_ != 0) {
        computeReferenceOrder();
        for (const FrameOrder::Late& late : referenceOrder_->lateReferences()) {
            const BehaviourSlot& reader = *frameOrder_[late.reader];
            out.push_back({reader.behaviour.get(), reader.references[late.referenceOfReader],
                           Transform(*tree_, reader.node),
                           Transform(*tree_, frameOrder_[late.mover]->node)});
        }
    }
    frameOrder_.clear();
    return out;
}

void Scene::runFrame(const FrameTime& frame, Input& input) {
    collectFrameOrder();
    // Skips what a behaviour earlier in the frame destroyed, through the scene or the tree.
    const auto gone = [&](const BehaviourSlot* slot) {
        return slot->destroyed || !tree_->contains(slot->node);
    };
    // Two passes over the same snapshot, as Unity: every Start() of the frame before any Update().
    for (BehaviourSlot* slot : frameOrder_) {
        if (gone(slot) || slot->started || !slot->behaviour->enabled)
            continue;
        BehaviourContext context{*this, Transform(*tree_, slot->node), frame, input};
        runNamed(*slot->behaviour, "start", context, [&] { slot->behaviour->start(context); });
        // Only now: a start() that threw left the behaviour half set up (an Orbit without its
        // radius), so it must not be updated, and the next step tries start() again once the
        // reported cause is fixed.
        slot->started = true;
    }
    for (BehaviourSlot* slot : frameOrder_) {
        if (gone(slot) || !slot->started || !slot->behaviour->enabled)
            continue;
        BehaviourContext context{*this, Transform(*tree_, slot->node), frame, input};
        runNamed(*slot->behaviour, "update", context, [&] { slot->behaviour->update(context); });
    }
}

void Scene::step(double deltaTime, Input& input) {
    if (!std::isfinite(deltaTime) || deltaTime < 0.0) {
        throw Error(
            ErrorCode::InvalidArgument,
            "Scene::step(): deltaTime must be finite and >= 0, got " + numberText(deltaTime));
    }
    const double time = time_ + deltaTime;
    if (!std::isfinite(time)) {
        throw Error(ErrorCode::InvalidArgument,
                    "Scene::step(): the scene's time " + numberText(time_) + " plus deltaTime " +
                        numberText(deltaTime) + " is beyond the range of a double");
    }
    runFrameTo(time, input, "Scene::step()");
}

void Scene::stepTo(double time, Input& input) {
    if (!std::isfinite(time) || time < time_) {
        throw Error(ErrorCode::InvalidArgument,
                    "Scene::stepTo(): time " + numberText(time) +
                        (std::isfinite(time) ? " is before the scene's time " + numberText(time_)
                                             : " is not finite"));
    }
    runFrameTo(time, input, "Scene::stepTo()");
}

void Scene::runFrameTo(double time, Input& input, const char* where) {
    if (inFrame_)
        throw Error(ErrorCode::InvalidArgument,
                    std::string(where) + ": called from a behaviour during a frame");
    // Ends the frame state however the frame ends, exceptions included.
    struct FrameGuard {
        Scene& scene;
        explicit FrameGuard(Scene& s) : scene(s) { scene.inFrame_ = true; }
        ~FrameGuard() {
            scene.inFrame_ = false;
            scene.frameOrder_.clear();
            scene.reordered_.clear();
            scene.destroyedThisFrame_.clear();
        }
    } guard(*this);
    const FrameTime frame{time - time_, time};
    time_ = time;
    runFrame(frame, input);
    tree_->update();
    input.endFrame();
}

}  // namespace sg
