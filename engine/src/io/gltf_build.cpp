#include "io/gltf_build.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <unordered_map>

#include "core/in_quotes.hpp"
#include "io/gltf_node_trs.hpp"
#include "io/gltf_validate.hpp"
#include "sg/math/srgb.hpp"
#include "sg/math/trs.hpp"

namespace sg::gltf {
namespace {

// -1 when the file has no scene to show.
int chooseScene(const tinygltf::Model& model, const GltfSceneChoice& choice,
                const Context& context) {
    const std::size_t count = model.scenes.size();
    if (const auto* index = std::get_if<std::size_t>(&choice)) {
        if (*index >= count) {
            context.fail("/scenes", "no scene " + str(*index) + " (there are " + str(count) + ")",
                         ErrorCode::NotFound);
        }
        return int(*index);
    }
    if (const auto* name = std::get_if<std::string>(&choice)) {
        // Each by its index too, which chooses an unnamed one (or one named as another is).
        std::string names;
        for (std::size_t s = 0; s < count; ++s) {
            if (model.scenes[s].name == *name)
                return int(s);
            names +=
                (s == 0 ? "" : ", ") + str(s) +
                (model.scenes[s].name.empty() ? " unnamed" : " " + inQuotes(model.scenes[s].name));
        }
        context.fail("/scenes",
                     "no scene named " + inQuotes(*name) +
                         " (scenes: " + (names.empty() ? "none" : names) + ")",
                     ErrorCode::NotFound);
    }
    if (model.defaultScene >= 0)
        return model.defaultScene;
    if (count == 0) {
        context.warn("/scenes", "the file has no scenes; nothing is imported");
        return -1;
    }
    return 0;
}

// The nodes of the scene in preorder (parents first, children in file order), without recursion.
std::vector<int> sceneNodes(const tinygltf::Model& model, int scene) {
    std::vector<int> order;
    if (scene < 0)
        return order;
    std::vector<int> stack(model.scenes[std::size_t(scene)].nodes.rbegin(),
                           model.scenes[std::size_t(scene)].nodes.rend());
    while (!stack.empty()) {
        const int node = stack.back();
        stack.pop_back();
        order.push_back(node);
        const std::vector<int>& children = model.nodes[std::size_t(node)].children;
        stack.insert(stack.end(), children.rbegin(), children.rend());
    }
    return order;
}

// Skins used in the scene: every joint in the scene, every JOINTS_0 value below the joint count.
void checkSkins(const tinygltf::Model& model, const std::vector<int>& nodes,
                const PreparedGltf& prepared, const Context& context) {
    std::vector<char> inScene(model.nodes.size(), 0);
    for (int node : nodes)
        inScene[std::size_t(node)] = 1;
    for (int node : nodes) {
        const tinygltf::Node& n = model.nodes[std::size_t(node)];
        if (n.skin < 0)
            continue;
        const tinygltf::Skin& skin = model.skins[std::size_t(n.skin)];
        for (std::size_t j = 0; j < skin.joints.size(); ++j) {
            if (!inScene[std::size_t(skin.joints[j])]) {
                context.fail(ptr("skins", n.skin, "joints", j),
                             "joint node " + std::to_string(skin.joints[j]) +
                                 " is not in the scene of node " + std::to_string(node));
            }
        }
        const Mesh& mesh = *prepared.meshes[std::size_t(n.mesh)];
        for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
            for (const glm::u16vec4& joints : mesh.primitives[p].geometry->joints) {
                const std::size_t top = std::max({joints.x, joints.y, joints.z, joints.w});
                if (top >= skin.joints.size()) {
                    context.fail(ptr("meshes", n.mesh, "primitives", p, "attributes", "JOINTS_0"),
                                 "joint " + str(top) + " is not below the " +
                                     str(skin.joints.size()) + " joints of skin " +
                                     std::to_string(n.skin) + " (node " + std::to_string(node) +
                                     ")");
                }
            }
        }
    }
}

void setTrs(Transform node, const TRS<float>& trs) {
    node.setLocalPosition(trs.translation);
    node.setLocalRotation(trs.rotation);
    node.setLocalScale(trs.scale);
}

// The names taken among one parent's children: a later sibling with a taken name becomes
// "<name>_1", "<name>_2", ... (the first free one, and not one that a sibling has in the file:
// that sibling keeps its own name, so a path written for it reaches it), so that every node has
// a path of its own.
//
// One table holds both what the siblings are named in the file and what is taken, so that a node
// whose name is its own costs one entry; a claimed name is handed out as the table's key, which
// stays where it is while the table grows.
class SiblingNames {
  public:
    void addWritten(std::string_view name) { flags(name) |= kWritten; }
    void addTaken(std::string_view name) { flags(name) |= kTaken; }

    const std::string& claim(std::string_view name) { return claimFrom(name, false); }
    // For a name the file does not have (a matrix's extra parent, an unnamed node's "node<i>", a
    // name with '_' for '/'): not even its first choice may be a name a sibling has in the file.
    const std::string& claimUnwritten(std::string_view name) { return claimFrom(name, true); }

  private:
    enum Flag : std::uint8_t { kWritten = 1, kTaken = 2 };
    struct Hash {
        using is_transparent = void;  // looked up by string_view, without a key string
        std::size_t operator()(std::string_view name) const {
            return std::hash<std::string_view>{}(name);
        }
    };

    std::uint8_t& flags(std::string_view name) {
        auto found = names_.find(name);
        if (found == names_.end())
            found = names_.emplace(name, 0).first;
        return found->second;
    }

    const std::string& claimFrom(std::string_view name, bool avoidWritten) {
        auto found = names_.find(name);
        if (found == names_.end())
            return names_.emplace(name, kTaken).first->first;
        if (!(found->second & kTaken) && !(avoidWritten && (found->second & kWritten))) {
            found->second |= kTaken;
            return found->first;
        }
        std::size_t& suffix = nextSuffix_[std::string(name)];
        for (;;) {
            // Free only if it is in the table neither way.
            const auto [at, added] = names_.try_emplace(
                std::string(name) + "_" + std::to_string(++suffix), std::uint8_t(kTaken));
            if (added)
                return at->first;
        }
    }

    std::unordered_map<std::string, std::uint8_t, Hash, std::equal_to<>> names_;
    std::unordered_map<std::string, std::size_t> nextSuffix_;
};

// The Transforms of glTF node `index` under `parent`: returns {the topmost, the node itself}.
// A matrix that is not a TRS is kept as given by two Transforms (splitAffine()): a parent
// "<name> (matrix)" with the outer TRS and the node below it with the inner rotation, so that the
// node's world matrix is the file's. On a node an animation moves (glTF forbids the matrix there)
// or with a projection, it becomes the closest TRS instead. Both cases are reported. The values
// are nodeTrs()'s, which the validator has checked are finite (checkNodeTrs()).
std::pair<Transform, Transform> createNode(Scene& scene, const Transform& parent,
                                           const tinygltf::Model& model, int index, bool animated,
                                           const std::string& name, SiblingNames& siblings,
                                           const Context& context) {
    const NodeTrs trs = nodeTrs(model, std::size_t(index), animated);
    if (trs.form == NodeTrs::Form::Trs) {
        Transform node = scene.create(name, parent);
        setTrs(node, trs.outer);
        return {node, node};
    }
    const std::string what =
        "not a translation-rotation-scale (" + std::string(trsStatusMessage(trs.status)) + "); ";
    if (trs.form == NodeTrs::Form::Closest) {
        Transform node = scene.create(name, parent);
        setTrs(node, trs.outer);
        context.warn(
            ptr("nodes", index, "matrix"),
            what + (animated ? "the node is animated, so " : "") + "replaced by the closest one");
        return {node, node};
    }
    const std::string extraName = siblings.claimUnwritten(name + " (matrix)");
    Transform node = scene.create(extraName, parent);
    setTrs(node, trs.outer);
    Transform inner = scene.create(name, node);
    inner.setLocalRotation(trs.inner);
    context.warn(ptr("nodes", index, "matrix"),
                 what + "kept as given, by an extra parent node '" + extraName + "'");
    return {node, inner};
}

float toSrgb(double linear) {
    return linearToSrgb(std::clamp(linear, 0.0, 1.0));
}

void addComponents(Scene& scene, Transform node, const tinygltf::Model& model, int index,
                   const PreparedGltf& prepared) {
    const tinygltf::Node& n = model.nodes[std::size_t(index)];
    if (n.mesh >= 0) {
        MeshComponent mesh;
        mesh.asset = prepared.meshes[std::size_t(n.mesh)];
        for (double w : n.weights)
            mesh.morphWeights.push_back(float(w));
        scene.meshes().set(node.handle(), std::move(mesh));
    }
    if (n.camera >= 0) {
        const tinygltf::Camera& source = model.cameras[std::size_t(n.camera)];
        CameraComponent camera;
        if (source.type == "orthographic") {
            camera.projection = CameraComponent::Projection::Orthographic;
            camera.orthoHalfHeight = float(std::abs(source.orthographic.ymag));
            camera.aspect = float(std::abs(source.orthographic.xmag / source.orthographic.ymag));
            camera.nearPlane = float(source.orthographic.znear);
            camera.farPlane = float(source.orthographic.zfar);
        } else {
            camera.verticalFov = float(source.perspective.yfov);
            camera.aspect = float(source.perspective.aspectRatio);
            camera.nearPlane = float(source.perspective.znear);
            camera.farPlane = source.perspective.zfar > 0.0
                                  ? float(source.perspective.zfar)
                                  : std::numeric_limits<float>::infinity();
        }
        scene.cameras().set(node.handle(), camera);
    }
    if (const tinygltf::Value* ext = lightsExtension(n)) {
        const tinygltf::Light& light = model.lights[std::size_t(ext->Get("light").Get<int>())];
        glm::dvec3 color(1.0);
        for (std::size_t c = 0; c < light.color.size(); ++c)
            color[int(c)] = light.color[c];
        if (light.type == "directional") {
            // Our directional lights take sRGB colours (as scene files do); glTF's are linear.
            scene.lights().set(node.handle(), {{toSrgb(color.r), toSrgb(color.g), toSrgb(color.b)},
                                               float(light.intensity)});
        } else {
            PunctualLightComponent punctual;
            punctual.type = light.type == "spot" ? PunctualLightComponent::Type::Spot
                                                 : PunctualLightComponent::Type::Point;
            punctual.color = glm::vec3(color);
            punctual.intensity = float(light.intensity);
            punctual.range = float(light.range);
            punctual.innerConeAngle = float(light.spot.innerConeAngle);
            punctual.outerConeAngle = float(light.spot.outerConeAngle);
            scene.punctualLights().set(node.handle(), punctual);
        }
    }
}

// A node's name: the file's, or one made for it: "node<i>" (its index) for an unnamed node, and
// '_' for each '/' (which paths use). Only a name as written is one the file has (the one a path
// written for that node uses), so only such a name may be claimed over a made one.
bool nameAsWritten(const tinygltf::Node& node) {
    return !node.name.empty() && node.name.find('/') == std::string::npos;
}

std::string madeName(const tinygltf::Node& node, int index) {
    if (node.name.empty())
        return "node" + std::to_string(index);
    std::string made = node.name;
    std::replace(made.begin(), made.end(), '/', '_');
    return made;
}

std::string renamedWarning(const tinygltf::Node& node, bool asWritten, std::string_view wanted,
                           const std::string& name) {
    const std::string why = asWritten ? ""
                            : node.name.empty()
                                ? " (the name made for this unnamed node)"
                                : " (this node's " + inQuotes(node.name) + " with '_' for '/')";
    return "another node under the same parent is named " + inQuotes(wanted) + why +
           "; imported as " + inQuotes(name);
}

}  // namespace

int buildGltfScene(Scene& scene, const Transform& parent, const LoadedGltf& loaded,
                   const GltfSceneChoice& choice, const Context& context) {
    const tinygltf::Model& model = loaded.parsed.model;
    const PreparedGltf& prepared = loaded.prepared;
    const int chosen = chooseScene(model, choice, context);
    const std::vector<int> order = sceneNodes(model, chosen);
    checkSkins(model, order, prepared, context);
    const std::vector<char> animated = animatedNodes(model);

    std::vector<Transform> made(model.nodes.size());
    std::vector<int> parents(model.nodes.size(), -1);
    for (std::size_t i = 0; i < model.nodes.size(); ++i) {
        for (int child : model.nodes[i].children)
            parents[std::size_t(child)] = int(i);
    }
    std::vector<Transform> roots;
    // Sibling names per glTF parent (-1: the scene roots, next to what `parent` already holds).
    std::unordered_map<int, SiblingNames> siblings;
    for (const Transform& child : parent.children())
        siblings[-1].addTaken(child.name());
    for (int index : order) {
        const tinygltf::Node& n = model.nodes[std::size_t(index)];
        if (nameAsWritten(n))
            siblings[parents[std::size_t(index)]].addWritten(n.name);
    }
    try {
        for (int index : order) {
            const int up = parents[std::size_t(index)];
            const tinygltf::Node& n = model.nodes[std::size_t(index)];
            const bool asWritten = nameAsWritten(n);
            const std::string madeUp = asWritten ? std::string() : madeName(n, index);
            const std::string_view wanted = asWritten ? std::string_view(n.name) : madeUp;
            SiblingNames& names = siblings[up];
            const std::string& name =
                asWritten ? names.claim(wanted) : names.claimUnwritten(wanted);
            if (name != wanted)
                context.warn(ptr("nodes", index), renamedWarning(n, asWritten, wanted, name));
            const auto [top, node] =
                createNode(scene, up >= 0 ? made[std::size_t(up)] : parent, model, index,
                           animated[std::size_t(index)] != 0, name, names, context);
            if (up < 0)
                roots.push_back(top);
            made[std::size_t(index)] = node;
            addComponents(scene, node, model, index, prepared);
        }
        for (int index : order) {
            const tinygltf::Node& n = model.nodes[std::size_t(index)];
            if (n.skin < 0)
                continue;
            SkinComponent skin;
            for (int joint : model.skins[std::size_t(n.skin)].joints)
                skin.joints.push_back(made[std::size_t(joint)].handle());
            skin.inverseBindMatrices = prepared.skinMatrices[std::size_t(n.skin)];
            scene.skins().set(made[std::size_t(index)].handle(), std::move(skin));
        }
        if (!prepared.clips.empty()) {
            auto animation = std::make_unique<GltfAnimation>();
            for (const PreparedClip& source : prepared.clips) {
                AnimationClip& clip = animation->clips.emplace_back();
                clip.name = source.name;
                clip.samplers = source.samplers;
                clip.duration = source.duration;
                for (const PreparedChannel& channel : source.channels) {
                    if (made[std::size_t(channel.node)])  // nodes of other scenes stay out
                        clip.channels.push_back(
                            {made[std::size_t(channel.node)], channel.path, channel.sampler});
                }
            }
            animation->apply(scene, scene.time());
            scene.addBehaviour(parent, std::move(animation));
        }
    } catch (...) {
        for (Transform& root : roots)
            scene.destroy(root);
        throw;
    }
    scene.transforms().update();
    return chosen;
}

void readSceneExtras(Scene& scene, const tinygltf::Model& model, int chosen,
                     const Context& context) {
    if (chosen < 0)
        return;
    scene.name = model.scenes[std::size_t(chosen)].name;
    // (tinygltf's Value::Get() asserts that the value is an object: asked in that order.)
    const tinygltf::Value& extras = model.scenes[std::size_t(chosen)].extras;
    if (!extras.IsObject() || !extras.Has("sg") || !extras.Get("sg").IsObject())
        return;  // none, or someone else's: extras are free-form
    const tinygltf::Value& sg = extras.Get("sg");
    for (auto [key, out] :
         {std::pair{"ambient", &scene.ambient}, {"background", &scene.background}}) {
        if (!sg.Has(key))
            continue;
        const tinygltf::Value& value = sg.Get(key);
        glm::vec3 colour;
        bool ok = value.IsArray() && value.ArrayLen() == 3;
        for (int i = 0; ok && i < 3; ++i) {
            const tinygltf::Value& channel = value.Get(i);
            ok = channel.IsNumber() && channel.GetNumberAsDouble() >= 0.0 &&
                 channel.GetNumberAsDouble() <= 1.0;
            colour[i] = ok ? float(channel.GetNumberAsDouble()) : 0.0f;
        }
        if (ok) {
            *out = colour;
        } else {
            context.warn(ptr("scenes", std::size_t(chosen)) + "/extras/sg/" + key,
                         "not an sRGB colour of three numbers in 0..1; ignored");
        }
    }
}

}  // namespace sg::gltf
