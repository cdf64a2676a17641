// The glTF writer's JSON document: nodes, cameras, lights, skins and the scene
// (io/gltf_export_document.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "io/gltf_export_document.hpp"
#include "io/gltf_node_trs.hpp"
#include "sg/core/error.hpp"
#include "sg/io/gltf_import.hpp"
#include "sg/io/lens_limits.hpp"
#include "sg/math/srgb.hpp"

namespace sg::gltfexport {
namespace {

bool isFinite(std::span<const float> values) {
    for (float v : values) {
        if (!std::isfinite(v))
            return false;
    }
    return true;
}

Json vec3Json(const glm::vec3& v) {
    return Json::array({jsonNumber(v.x), jsonNumber(v.y), jsonNumber(v.z)});
}

class DocumentBuilder {
  public:
    DocumentBuilder(Scene& scene, const GltfExportOptions& options, const std::string& where)
        : scene_(scene), options_(options), where_(where), meshes_(buffer_, where) {}

    GltfDocument build() {
        // Parents come first, so each node's depth is its parent's plus one. A file deeper than
        // the importer reads would not load back (a model imported as a scene sits under one more
        // level, its file's name, so a 256-level model exports to 257).
        std::vector<std::size_t> depth;
        for (Transform node : scene_.transforms().hierarchyOrder()) {
            const Transform parent = node.parent();
            depth.push_back(parent ? depth[std::size_t(index_.at(parent.handle()))] + 1 : 1);
            if (depth.back() > kMaxGltfNodeDepth) {
                fail(ErrorCode::OutOfRange, node,
                     "is at depth " + std::to_string(depth.back()) + ", deeper than the " +
                         std::to_string(kMaxGltfNodeDepth) + " levels sg reads from glTF");
            }
            index_.emplace(node.handle(), int(order_.size()));
            order_.push_back(node);
        }
        if (options_.animation) {
            for (const BakedTrack& track : options_.animation->tracks)
                tracks_.emplace(track.node, &track);
        }
        Json nodes = Json::array();
        for (const Transform& node : order_)
            nodes.push_back(nodeJson(node));

        Json roots = Json::array();
        for (Transform root : scene_.transforms().roots())
            roots.push_back(index_.at(root.handle()));
        Json sceneJson = Json::object();
        if (!scene_.name.empty())
            sceneJson["name"] = scene_.name;
        if (!roots.empty())
            sceneJson["nodes"] = std::move(roots);
        // Not glTF, but lets a reader that knows us restore what glTF has no place for.
        sceneJson["extras"] = {
            {"sg",
             {{"ambient", vec3Json(scene_.ambient)}, {"background", vec3Json(scene_.background)}}}};

        Json animations = Json::array();
        if (options_.animation) {
            Json animation =
                animationJson(*options_.animation, index_, buffer_, options_.animationName, where_);
            if (!animation.is_null())
                animations.push_back(std::move(animation));
        }

        Json document = Json::object();
        std::vector<std::string> extensionsUsed;
        Json body = Json::object();  // after "asset" and "extensionsUsed", in glTF's usual order
        body["scene"] = 0;
        body["scenes"] = Json::array({std::move(sceneJson)});
        if (!nodes.empty())
            body["nodes"] = std::move(nodes);
        meshes_.finish(body, extensionsUsed);
        if (!cameras_.empty())
            body["cameras"] = std::move(cameras_);
        if (!skins_.empty())
            body["skins"] = std::move(skins_);
        if (!animations.empty())
            body["animations"] = std::move(animations);
        if (!lights_.empty()) {
            extensionsUsed.insert(extensionsUsed.begin(), "KHR_lights_punctual");
            body["extensions"] = {{"KHR_lights_punctual", {{"lights", std::move(lights_)}}}};
        }
        Json accessors = buffer_.takeAccessors();
        Json views = buffer_.takeBufferViews();
        if (!accessors.empty())
            body["accessors"] = std::move(accessors);
        if (!views.empty())
            body["bufferViews"] = std::move(views);

        document["asset"] = {{"version", "2.0"}, {"generator", options_.generator}};
        if (!extensionsUsed.empty())
            document["extensionsUsed"] = extensionsUsed;
        for (auto& [key, value] : body.items())
            document[key] = std::move(value);
        return {std::move(document), buffer_.bytes()};
    }

  private:
    [[noreturn]] void fail(ErrorCode code, const Transform& node, const std::string& what) const {
        throw Error(code, where_ + ": node '" + node.path() + "': " + what);
    }

    // glTF's ranges as sg's validator holds files to (io/lens_limits.hpp): the export never
    // writes a file that `sg validate` refuses.
    void requireRange(const Transform& node, const char* what, double value, double low,
                      double high) const {
        if (!limits::withinAsFloats(value, low, high))
            fail(ErrorCode::InvalidArgument, node, outsideGltfRange(what, value, low, high));
    }

    // glTF's colours are linear and in 0..1; an sRGB colour is in 0..1 exactly when its linear
    // one is.
    void requireColor(const Transform& node, const char* what, const glm::vec3& color) const {
        for (int c = 0; c < 3; ++c)
            requireRange(node, what, color[c], 0.0, 1.0);
    }

    Json nodeJson(const Transform& node) {
        glm::vec3 t = node.localPosition();
        glm::quat r = node.localRotation();
        glm::vec3 s = node.localScale();
        // With a bake, the static pose is the one at the bake's start.
        if (const auto it = tracks_.find(node.handle()); it != tracks_.end()) {
            const BakedTrack& track = *it->second;
            if (!track.translations.empty())
                t = track.translations.front();
            if (!track.rotations.empty())
                r = track.rotations.front();
            if (!track.scales.empty())
                s = track.scales.front();
        }
        const float trs[10] = {t.x, t.y, t.z, r.x, r.y, r.z, r.w, s.x, s.y, s.z};
        if (!isFinite(trs))
            fail(ErrorCode::NonFinite, node, "local TRS has a NaN or infinite value");

        Json json = Json::object();
        if (!node.name().empty())
            json["name"] = node.name();
        if (node.childCount() > 0) {
            Json children = Json::array();
            for (Transform child : node.children())
                children.push_back(index_.at(child.handle()));
            json["children"] = std::move(children);
        }
        if (t != glm::vec3(0.0f))
            json["translation"] = vec3Json(t);
        TRS<float> written{t, quatXYZW(0.0f, 0.0f, 0.0f, 1.0f), s};
        if (r != glm::quat(1.0f, 0.0f, 0.0f, 0.0f)) {
            const glm::quat u = unitQuaternion(r);
            json["rotation"] = {jsonNumber(u.x), jsonNumber(u.y), jsonNumber(u.z), jsonNumber(u.w)};
            written.rotation = u;
        }
        if (s != glm::vec3(1.0f))
            json["scale"] = vec3Json(s);
        // Finite TRS can still multiply to an infinite world matrix (scales of 1e30 on a node
        // and its parent), which the importer refuses: computed as it computes it, parents
        // first (hierarchy order), under the identity its file's root node has.
        const Transform parent = node.parent();
        worlds_.push_back(gltf::worldOf(
            parent ? worlds_[std::size_t(index_.at(parent.handle()))] : affine::identity(),
            written));
        if (const std::string problem = gltf::worldProblem(worlds_.back()); !problem.empty()) {
            fail(ErrorCode::OutOfRange, node,
                 "world matrix overflows 32-bit floats (" + problem +
                     "): the translations and scales of the node and its ancestors are too "
                     "large together, and glTF readers (sg's among them) refuse the file");
        }

        const TransformHandle handle = node.handle();
        if (const MeshComponent* mesh = scene_.meshes().find(handle)) {
            json["mesh"] = meshes_.meshFor(*mesh, node);
            const std::vector<float>& weights = staticWeights(*mesh, handle);
            // glTF: a node's weights are one per morph target of its mesh.
            if (!mesh->asset && !weights.empty()) {
                fail(ErrorCode::InvalidArgument, node,
                     "built-in shape has " + std::to_string(weights.size()) +
                         " morph weights, but no morph targets for them (glTF's weights are one "
                         "per target)");
            }
            if (mesh->asset && !weights.empty() && weights.size() != morphTargetCount(*mesh)) {
                fail(ErrorCode::InvalidArgument, node,
                     std::to_string(weights.size()) + " morph weights for the " +
                         std::to_string(morphTargetCount(*mesh)) + " morph targets of mesh '" +
                         mesh->asset->name + "'; glTF needs one weight per target");
            }
            if (!weights.empty())
                json["weights"] = jsonNumbers(weights);
        }
        if (const SkinComponent* skin = scene_.skins().find(handle))
            json["skin"] = skinIndex(*skin, node);
        if (const CameraComponent* camera = scene_.cameras().find(handle))
            json["camera"] = cameraIndex(*camera, node);
        const DirectionalLightComponent* directional = scene_.lights().find(handle);
        const PunctualLightComponent* punctual = scene_.punctualLights().find(handle);
        if (directional && punctual) {
            fail(ErrorCode::InvalidArgument, node,
                 "has a directional and a punctual light; a glTF node holds one light");
        }
        if (directional || punctual) {
            const int light =
                directional ? lightIndex(*directional, node) : lightIndex(*punctual, node);
            json["extensions"] = {{"KHR_lights_punctual", {{"light", light}}}};
        }
        return json;
    }

    // The most any primitive has (glTF wants them all to have as many).
    static std::size_t morphTargetCount(const MeshComponent& mesh) {
        std::size_t count = 0;
        for (const MeshPrimitive& p : mesh.asset->primitives)
            count = std::max(count, p.geometry->morphTargets.size());
        return count;
    }

    // With a bake, the weights at its start, as for the TRS (the scene is at its end).
    const std::vector<float>& staticWeights(const MeshComponent& mesh, TransformHandle node) const {
        if (options_.animation) {
            const auto& start = options_.animation->startMorphWeights;
            if (const auto it = start.find(node); it != start.end())
                return it->second;
        }
        return mesh.morphWeights;
    }

    int cameraIndex(const CameraComponent& c, const Transform& node) {
        // A perspective camera's far plane may be +infinity: glTF says so by leaving zfar out.
        const bool infiniteFar = c.projection == CameraComponent::Projection::Perspective &&
                                 c.farPlane == std::numeric_limits<float>::infinity();
        const float values[5] = {c.verticalFov, c.orthoHalfHeight, c.aspect, c.nearPlane,
                                 infiniteFar ? 0.0f : c.farPlane};
        if (c.projection == CameraComponent::Projection::Orthographic &&
            c.farPlane == std::numeric_limits<float>::infinity()) {
            fail(ErrorCode::NonFinite, node,
                 "orthographic camera has an infinite far plane, and glTF needs a finite zfar "
                 "for one (only a perspective camera may leave it out)");
        }
        if (!isFinite(values))
            fail(ErrorCode::NonFinite, node, "camera has a NaN or infinite value");
        if (c.farPlane <= c.nearPlane || c.aspect < 0.0f)
            fail(ErrorCode::InvalidArgument, node, "camera needs 0 <= near < far and aspect >= 0");
        Json json = Json::object();
        if (!node.name().empty())
            json["name"] = node.name();
        if (c.projection == CameraComponent::Projection::Perspective) {
            if (c.nearPlane <= 0.0f || c.verticalFov <= 0.0f)
                fail(ErrorCode::InvalidArgument, node,
                     "perspective camera needs near > 0 and a field of view > 0");
            requireRange(node, "camera's field of view (radians)", c.verticalFov,
                         limits::kMinFieldOfView, limits::kMaxFieldOfView);
            requireRange(node, "camera's near plane", c.nearPlane, limits::kMinPerspectiveNear,
                         limits::kMaxMagnitude);
            if (!infiniteFar) {
                requireRange(node, "camera's far plane", c.farPlane,
                             double(c.nearPlane) * limits::kMinFarOverNear, limits::kMaxMagnitude);
            }
            if (c.aspect > 0.0f) {
                requireRange(node, "camera's aspect ratio", c.aspect, limits::kMinAspect,
                             limits::kMaxAspect);
            }
            Json p = Json::object();
            if (c.aspect > 0.0f)
                p["aspectRatio"] = jsonNumber(c.aspect);
            p["yfov"] = jsonNumber(c.verticalFov);
            if (!infiniteFar)
                p["zfar"] = jsonNumber(c.farPlane);
            p["znear"] = jsonNumber(c.nearPlane);
            json["type"] = "perspective";
            json["perspective"] = std::move(p);
        } else {
            if (c.orthoHalfHeight <= 0.0f)
                fail(ErrorCode::InvalidArgument, node,
                     "orthographic camera needs a half height > 0");
            // glTF needs xmag; "the image's aspect" (0) has no number, so it is written as 1.
            const float aspect = c.aspect > 0.0f ? c.aspect : 1.0f;
            requireRange(node, "camera's half width", double(c.orthoHalfHeight) * aspect,
                         limits::kMinOrthographicMagnitude, limits::kMaxMagnitude);
            requireRange(node, "camera's half height", c.orthoHalfHeight,
                         limits::kMinOrthographicMagnitude, limits::kMaxMagnitude);
            requireRange(node, "camera's near plane", c.nearPlane, 0.0, limits::kMaxMagnitude);
            requireRange(node, "camera's far plane", c.farPlane,
                         limits::minOrthographicFar(c.nearPlane), limits::kMaxMagnitude);
            json["type"] = "orthographic";
            json["orthographic"] = {{"xmag", jsonNumber(c.orthoHalfHeight * aspect)},
                                    {"ymag", jsonNumber(c.orthoHalfHeight)},
                                    {"zfar", jsonNumber(c.farPlane)},
                                    {"znear", jsonNumber(c.nearPlane)}};
        }
        cameras_.push_back(std::move(json));
        return int(cameras_.size() - 1);
    }

    int lightIndex(const DirectionalLightComponent& light, const Transform& node) {
        const float values[4] = {light.color.r, light.color.g, light.color.b, light.intensity};
        if (!isFinite(values))
            fail(ErrorCode::NonFinite, node, "light has a NaN or infinite value");
        requireColor(node, "light's colour (sRGB)", light.color);
        requireRange(node, "light's intensity", light.intensity, 0.0, limits::kMaxMagnitude);
        Json json = Json::object();
        if (!node.name().empty())
            json["name"] = node.name();
        json["type"] = "directional";
        json["color"] = vec3Json(srgbToLinear(light.color));  // ours is sRGB, glTF's linear
        json["intensity"] = jsonNumber(light.intensity);
        lights_.push_back(std::move(json));
        return int(lights_.size() - 1);
    }

    int lightIndex(const PunctualLightComponent& light, const Transform& node) {
        const float values[7] = {light.color.r,       light.color.g, light.color.b,
                                 light.intensity,     light.range,   light.innerConeAngle,
                                 light.outerConeAngle};
        if (!isFinite(values))
            fail(ErrorCode::NonFinite, node, "light has a NaN or infinite value");
        requireColor(node, "light's colour (linear)", light.color);
        requireRange(node, "light's intensity", light.intensity, 0.0, limits::kMaxMagnitude);
        requireRange(node, "light's range", light.range, 0.0, limits::kMaxMagnitude);
        const bool spot = light.type == PunctualLightComponent::Type::Spot;
        if (spot) {  // the validator's margins (gltf_validate_objects.cpp)
            requireRange(node, "spot light's outer cone angle", light.outerConeAngle, 1e-6,
                         std::numbers::pi / 2 + 1e-6);
            requireRange(node, "spot light's inner cone angle", light.innerConeAngle, 0.0,
                         light.outerConeAngle * (1.0 - 1e-6));
        }
        Json json = Json::object();
        if (!node.name().empty())
            json["name"] = node.name();
        json["type"] = spot ? "spot" : "point";
        json["color"] = vec3Json(light.color);  // already linear
        json["intensity"] = jsonNumber(light.intensity);
        if (light.range > 0.0f)
            json["range"] = jsonNumber(light.range);
        if (spot) {
            json["spot"] = {{"innerConeAngle", jsonNumber(light.innerConeAngle)},
                            {"outerConeAngle", jsonNumber(light.outerConeAngle)}};
        }
        lights_.push_back(std::move(json));
        return int(lights_.size() - 1);
    }

    int skinIndex(const SkinComponent& skin, const Transform& node) {
        if (skin.joints.empty())
            fail(ErrorCode::InvalidArgument, node, "skin has no joints");
        if (!skin.inverseBindMatrices.empty() &&
            skin.inverseBindMatrices.size() != skin.joints.size()) {
            fail(ErrorCode::InvalidArgument, node,
                 "skin has " + std::to_string(skin.inverseBindMatrices.size()) +
                     " inverse bind matrices for " + std::to_string(skin.joints.size()) +
                     " joints");
        }
        Json joints = Json::array();
        for (std::size_t i = 0; i < skin.joints.size(); ++i) {
            const auto it = index_.find(skin.joints[i]);
            if (it == index_.end()) {
                fail(ErrorCode::InvalidArgument, node,
                     "skin joint " + std::to_string(i) + " is not a node of this scene");
            }
            joints.push_back(it->second);
        }
        Json json = {{"joints", std::move(joints)}};
        if (!skin.inverseBindMatrices.empty()) {
            const std::span<const float> values = floatsOf(skin.inverseBindMatrices);
            if (!isFinite(values))
                fail(ErrorCode::NonFinite, node, "skin has a NaN or infinite inverse bind matrix");
            json["inverseBindMatrices"] = buffer_.addFloats(values, 16, "MAT4", 0, false);
        }
        skins_.push_back(std::move(json));
        return int(skins_.size() - 1);
    }

    Scene& scene_;
    const GltfExportOptions& options_;
    const std::string& where_;
    BufferBuilder buffer_;
    MeshWriter meshes_;
    std::vector<Transform> order_;
    NodeIndex index_;
    std::vector<affine::Affine> worlds_;  // of the nodes written so far, as the importer has them
    std::unordered_map<TransformHandle, const BakedTrack*> tracks_;
    Json cameras_ = Json::array();
    Json lights_ = Json::array();
    Json skins_ = Json::array();
};

}  // namespace

std::string outsideGltfRange(const char* field, double value, double low, double high) {
    char text[192];
    std::snprintf(text, sizeof text, "%s %.9g is outside glTF's range (%.9g to %.9g)", field, value,
                  low, high);
    return text;
}

GltfDocument buildDocument(Scene& scene, const GltfExportOptions& options,
                           const std::string& where) {
    return DocumentBuilder(scene, options, where).build();
}

}  // namespace sg::gltfexport
