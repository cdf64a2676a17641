// Meshes, materials, textures, images and samplers of the glTF writer
// (io/gltf_export_document.hpp).
#include <cmath>
#include <cstdio>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "io/gltf_export_document.hpp"
#include "sg/core/error.hpp"
#include "sg/geometry/builtin_mesh.hpp"
#include "sg/io/image.hpp"
#include "sg/io/lens_limits.hpp"
#include "sg/math/srgb.hpp"

namespace sg::gltfexport {
namespace {

// Built-in shapes are matte dielectrics: the Blinn-Phong look of the renderer's scene-file
// meshes (a diffuse colour with a dim, broad highlight) is closest to roughness 0.5.
constexpr float kBuiltinMetallic = 0.0f;
constexpr float kBuiltinRoughness = 0.5f;

int modeCode(PrimitiveMode mode) {
    switch (mode) {
        case PrimitiveMode::Points:
            return 0;
        case PrimitiveMode::Lines:
            return 1;
        case PrimitiveMode::Triangles:
            break;
    }
    return 4;
}

int filterCode(TextureFilter filter) {
    switch (filter) {
        case TextureFilter::Nearest:
            return 9728;
        case TextureFilter::Linear:
            return 9729;
        case TextureFilter::NearestMipmapNearest:
            return 9984;
        case TextureFilter::LinearMipmapNearest:
            return 9985;
        case TextureFilter::NearestMipmapLinear:
            return 9986;
        case TextureFilter::LinearMipmapLinear:
            break;
    }
    return 9987;
}

int wrapCode(TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::ClampToEdge:
            return 33071;
        case TextureWrap::MirroredRepeat:
            return 33648;
        case TextureWrap::Repeat:
            break;
    }
    return 10497;
}

// A filter or wrap that is none of its enum's values (a corrupt Sampler, set from C++) has no
// glTF number: filterCode() and wrapCode() would write their defaults' numbers, and a magFilter
// so was refused as "magnification filter 9987", a value nobody set.
void checkSamplerValues(const Texture& t, const std::string& what) {
    const auto check = [&](const char* field, auto value, int count, const char* type) {
        if (int(value) < count)
            return;
        throw Error(ErrorCode::InvalidArgument, what + ": texture '" + t.name + "': sampler " +
                                                    field + " is " + type + "(" +
                                                    std::to_string(int(value)) + "), none of the " +
                                                    std::to_string(count) + " " + type + " values");
    };
    check("magFilter", t.sampler.magFilter, kTextureFilterCount, "TextureFilter");
    check("minFilter", t.sampler.minFilter, kTextureFilterCount, "TextureFilter");
    check("wrapS", t.sampler.wrapS, kTextureWrapCount, "TextureWrap");
    check("wrapT", t.sampler.wrapT, kTextureWrapCount, "TextureWrap");
}

const char* alphaModeName(AlphaMode mode) {
    switch (mode) {
        case AlphaMode::Mask:
            return "MASK";
        case AlphaMode::Blend:
            return "BLEND";
        case AlphaMode::Opaque:
            break;
    }
    return "OPAQUE";
}

template <typename V>
void checkFinite(const std::vector<V>& values, const std::string& what, const char* attribute) {
    for (float v : floatsOf(values)) {
        if (!std::isfinite(v)) {
            throw Error(ErrorCode::NonFinite,
                        what + ": " + attribute + " has a NaN or infinite value");
        }
    }
}

bool isFinite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// glTF's range for a material number, as sg's validator holds files to it
// (gltf_validate_objects.cpp): the export never writes a material that `sg validate` refuses.
void requireRange(std::span<const float> values, const std::string& what, const char* field,
                  double low, double high) {
    for (float v : values) {
        if (!limits::withinAsFloats(v, low, high))  // false for NaN too
            throw Error(ErrorCode::InvalidArgument,
                        what + ": " + outsideGltfRange(field, v, low, high));
    }
}

}  // namespace

Json MeshWriter::attributes(const MeshData& geometry, const std::string& what) {
    Json out = Json::object();
    const auto add = [&](const char* name, const auto& values, std::size_t components,
                         const char* type, bool bounds) {
        if (values.empty())
            return;
        checkFinite(values, what, name);
        out[name] = buffer_.addFloats(floatsOf(values), components, type, kArrayBuffer, bounds);
    };
    add("POSITION", geometry.positions, 3, "VEC3", true);
    add("NORMAL", geometry.normals, 3, "VEC3", false);
    add("TANGENT", geometry.tangents, 4, "VEC4", false);
    add("TEXCOORD_0", geometry.texcoords0, 2, "VEC2", false);
    add("TEXCOORD_1", geometry.texcoords1, 2, "VEC2", false);
    add("COLOR_0", geometry.colors, 4, "VEC4", false);
    if (!geometry.joints.empty()) {
        const std::span<const std::uint16_t> joints(
            reinterpret_cast<const std::uint16_t*>(geometry.joints.data()),
            geometry.joints.size() * 4);
        out["JOINTS_0"] = buffer_.addUnsignedShort4(joints);
    }
    add("WEIGHTS_0", geometry.weights, 4, "VEC4", false);
    return out;
}

Json MeshWriter::primitive(const MeshData& geometry, const std::string& what) {
    if (const std::string problem = describeMeshDataProblem(geometry); !problem.empty())
        throw Error(ErrorCode::InvalidArgument, what + ": " + problem);
    if (geometry.positions.empty())
        throw Error(ErrorCode::InvalidArgument, what + ": no vertices (glTF needs POSITION)");
    Json out = {{"attributes", attributes(geometry, what)}};
    if (!geometry.indices.empty())
        out["indices"] = buffer_.addIndices(geometry.indices, geometry.vertexCount());
    if (geometry.mode != PrimitiveMode::Triangles)
        out["mode"] = modeCode(geometry.mode);
    if (!geometry.morphTargets.empty()) {
        Json targets = Json::array();
        for (std::size_t t = 0; t < geometry.morphTargets.size(); ++t) {
            const MorphTarget& target = geometry.morphTargets[t];
            const std::string targetWhat = what + " morph target " + std::to_string(t);
            Json attributes = Json::object();
            const auto add = [&](const char* name, const std::vector<glm::vec3>& values,
                                 bool bounds) {
                if (values.empty())
                    return;
                checkFinite(values, targetWhat, name);
                attributes[name] =
                    buffer_.addFloats(floatsOf(values), 3, "VEC3", kArrayBuffer, bounds);
            };
            // glTF: a morph target names only attributes the primitive has (the importer
            // refuses others), and normals the geometry always has.
            if (!target.tangents.empty() && geometry.tangents.empty()) {
                throw Error(ErrorCode::InvalidArgument,
                            targetWhat +
                                ": tangents, but the primitive has none for them to "
                                "displace (glTF allows a morph target only the "
                                "primitive's attributes)");
            }
            add("POSITION", target.positions, true);
            add("NORMAL", target.normals, false);
            add("TANGENT", target.tangents, false);
            // A target that moves nothing still needs an attribute: zero offsets.
            if (attributes.empty())
                add("POSITION", std::vector<glm::vec3>(geometry.vertexCount(), glm::vec3(0.0f)),
                    true);
            targets.push_back(std::move(attributes));
        }
        out["targets"] = std::move(targets);
    }
    return out;
}

int MeshWriter::meshFor(const MeshComponent& component, const Transform& node) {
    if (component.asset) {
        const Mesh& mesh = *component.asset;
        if (const auto it = assetMeshes_.find(&mesh); it != assetMeshes_.end())
            return it->second;
        const std::string what =
            where_ + ": mesh '" + mesh.name + "' (on node '" + node.path() + "')";
        if (mesh.primitives.empty())
            throw Error(ErrorCode::InvalidArgument, what + ": no primitives");
        for (std::size_t i = 0; i < mesh.primitives.size(); ++i) {
            if (mesh.primitives[i].geometry == nullptr) {
                throw Error(ErrorCode::InvalidArgument,
                            what + ": primitive " + std::to_string(i) + " has no geometry");
            }
        }
        // glTF: every primitive has as many morph targets, and the weights are one per target.
        const std::size_t targets = mesh.primitives[0].geometry->morphTargets.size();
        for (std::size_t i = 1; i < mesh.primitives.size(); ++i) {
            const std::size_t count = mesh.primitives[i].geometry->morphTargets.size();
            if (count != targets) {
                throw Error(ErrorCode::InvalidArgument,
                            what + ": primitive " + std::to_string(i) + " has " +
                                std::to_string(count) + " morph targets, primitive 0 has " +
                                std::to_string(targets) +
                                "; glTF needs the same number in every primitive");
            }
        }
        if (!mesh.defaultWeights.empty() && mesh.defaultWeights.size() != targets) {
            throw Error(ErrorCode::InvalidArgument,
                        what + ": " + std::to_string(mesh.defaultWeights.size()) +
                            (mesh.defaultWeights.size() == 1 ? " default morph weight for "
                                                             : " default morph weights for ") +
                            std::to_string(targets) +
                            " morph targets; glTF needs one weight per target");
        }
        Json primitives = Json::array();
        for (std::size_t i = 0; i < mesh.primitives.size(); ++i) {
            const MeshPrimitive& p = mesh.primitives[i];
            // Geometry that meshes share (the importer shares what a file's accessors do) is
            // written once, so that import and export again keeps the file's size.
            auto written = assetPrimitives_.find(p.geometry.get());
            if (written == assetPrimitives_.end()) {
                written =
                    assetPrimitives_
                        .emplace(p.geometry.get(),
                                 primitive(*p.geometry, what + " primitive " + std::to_string(i)))
                        .first;
            }
            Json json = written->second;
            if (p.material)
                json["material"] = material(*p.material);
            primitives.push_back(std::move(json));
        }
        Json json = Json::object();
        if (!mesh.name.empty())
            json["name"] = mesh.name;
        json["primitives"] = std::move(primitives);
        if (!mesh.defaultWeights.empty())
            json["weights"] = jsonNumbers(mesh.defaultWeights);
        meshes_.push_back(std::move(json));
        return assetMeshes_[&mesh] = int(meshes_.size() - 1);
    }
    const int materialIndex = builtinMaterial(component, node);
    const auto key = std::make_pair(component.mesh, materialIndex);
    if (const auto it = builtinMeshes_.find(key); it != builtinMeshes_.end())
        return it->second;
    std::optional<Json>& geometry = builtinPrimitives_.at(std::size_t(component.mesh));
    const std::string name(builtinMeshName(component.mesh));
    if (!geometry)
        geometry = primitive(makeBuiltinMesh(component.mesh), where_ + ": built-in " + name);
    Json json = *geometry;
    json["material"] = materialIndex;
    meshes_.push_back({{"name", name}, {"primitives", Json::array({std::move(json)})}});
    return builtinMeshes_[key] = int(meshes_.size() - 1);
}

int MeshWriter::builtinMaterial(const MeshComponent& component, const Transform& node) {
    const glm::vec3 c = component.color;
    if (!isFinite(c)) {
        throw Error(ErrorCode::NonFinite, where_ + ": node '" + node.path() +
                                              "': mesh colour has a NaN or infinite value");
    }
    const float rgb[3] = {c.r, c.g, c.b};  // sRGB, in 0..1 exactly when the linear one is
    requireRange(rgb, where_ + ": node '" + node.path() + "'", "mesh colour", 0.0, 1.0);
    const ColorKey key{c.r, c.g, c.b, component.doubleSided};
    if (const auto it = builtinMaterials_.find(key); it != builtinMaterials_.end())
        return it->second;
    const glm::vec3 linear = srgbToLinear(c);
    Json json = {
        {"name", "sRGB(" + Json(jsonNumber(c.r)).dump() + ", " + Json(jsonNumber(c.g)).dump() +
                     ", " + Json(jsonNumber(c.b)).dump() + ")"},
        {"pbrMetallicRoughness",
         {{"baseColorFactor",
           {jsonNumber(linear.r), jsonNumber(linear.g), jsonNumber(linear.b), 1.0}},
          {"metallicFactor", jsonNumber(kBuiltinMetallic)},
          {"roughnessFactor", jsonNumber(kBuiltinRoughness)}}}};
    if (component.doubleSided)
        json["doubleSided"] = true;
    materials_.push_back(std::move(json));
    return builtinMaterials_[key] = int(materials_.size() - 1);
}

int MeshWriter::material(const Material& m) {
    if (const auto it = assetMaterials_.find(&m); it != assetMaterials_.end())
        return it->second;
    const std::string what = where_ + ": material '" + m.name + "'";
    const auto finite = [&](std::span<const float> values, const char* field) {
        for (float v : values) {
            if (!std::isfinite(v))
                throw Error(ErrorCode::NonFinite, what + ": " + field + " is NaN or infinite");
        }
    };
    const float base[4] = {m.baseColorFactor.r, m.baseColorFactor.g, m.baseColorFactor.b,
                           m.baseColorFactor.a};
    const float emissive[3] = {m.emissiveFactor.r, m.emissiveFactor.g, m.emissiveFactor.b};
    finite(base, "baseColorFactor");
    finite(emissive, "emissiveFactor");
    finite(std::span<const float>(&m.metallicFactor, 1), "metallicFactor");
    finite(std::span<const float>(&m.roughnessFactor, 1), "roughnessFactor");
    finite(std::span<const float>(&m.alphaCutoff, 1), "alphaCutoff");
    requireRange(base, what, "baseColorFactor", 0.0, 1.0);
    requireRange(emissive, what, "emissiveFactor", 0.0, 1.0);
    requireRange(std::span<const float>(&m.metallicFactor, 1), what, "metallicFactor", 0.0, 1.0);
    requireRange(std::span<const float>(&m.roughnessFactor, 1), what, "roughnessFactor", 0.0, 1.0);
    if (m.alphaMode == AlphaMode::Mask)
        requireRange(std::span<const float>(&m.alphaCutoff, 1), what, "alphaCutoff", 0.0, 1e30);
    if (m.occlusionTexture) {
        finite(std::span<const float>(&m.occlusionTexture.scale, 1), "occlusionTexture strength");
        requireRange(std::span<const float>(&m.occlusionTexture.scale, 1), what,
                     "occlusionTexture strength", 0.0, 1.0);
    }
    if (m.normalTexture) {
        finite(std::span<const float>(&m.normalTexture.scale, 1), "normalTexture scale");
        requireRange(std::span<const float>(&m.normalTexture.scale, 1), what, "normalTexture scale",
                     -1e30, 1e30);
    }

    // A set above 1 would name a TEXCOORD_n that no primitive here has (sg holds and writes
    // TEXCOORD_0/1 only), and a negative one is not glTF.
    const std::pair<const TextureSlot*, const char*> slots[] = {
        {&m.baseColorTexture, "baseColorTexture"},
        {&m.metallicRoughnessTexture, "metallicRoughnessTexture"},
        {&m.normalTexture, "normalTexture"},
        {&m.occlusionTexture, "occlusionTexture"},
        {&m.emissiveTexture, "emissiveTexture"}};
    for (const auto& [slot, field] : slots) {
        if (*slot && (slot->texCoord < 0 || slot->texCoord > 1)) {
            throw Error(ErrorCode::InvalidArgument,
                        what + ": " + field + " texCoord " + std::to_string(slot->texCoord) +
                            " is not 0 or 1 (the exporter writes TEXCOORD_0 and TEXCOORD_1 only)");
        }
    }

    Json pbr = {{"baseColorFactor", jsonNumbers(base)},
                {"metallicFactor", jsonNumber(m.metallicFactor)},
                {"roughnessFactor", jsonNumber(m.roughnessFactor)}};
    if (m.baseColorTexture)
        pbr["baseColorTexture"] = textureSlot(m.baseColorTexture, nullptr, what);
    if (m.metallicRoughnessTexture)
        pbr["metallicRoughnessTexture"] = textureSlot(m.metallicRoughnessTexture, nullptr, what);
    Json json = Json::object();
    if (!m.name.empty())
        json["name"] = m.name;
    json["pbrMetallicRoughness"] = std::move(pbr);
    if (m.normalTexture)
        json["normalTexture"] = textureSlot(m.normalTexture, "scale", what);
    if (m.occlusionTexture)
        json["occlusionTexture"] = textureSlot(m.occlusionTexture, "strength", what);
    if (m.emissiveTexture)
        json["emissiveTexture"] = textureSlot(m.emissiveTexture, nullptr, what);
    if (m.emissiveFactor != glm::vec3(0.0f))
        json["emissiveFactor"] = jsonNumbers(emissive);
    if (m.alphaMode != AlphaMode::Opaque)
        json["alphaMode"] = alphaModeName(m.alphaMode);
    if (m.alphaMode == AlphaMode::Mask)
        json["alphaCutoff"] = jsonNumber(m.alphaCutoff);
    if (m.doubleSided)
        json["doubleSided"] = true;
    if (m.unlit) {
        json["extensions"] = {{"KHR_materials_unlit", Json::object()}};
        unlit_ = true;
    }
    materials_.push_back(std::move(json));
    return assetMaterials_[&m] = int(materials_.size() - 1);
}

Json MeshWriter::textureSlot(const TextureSlot& slot, const char* scaleKey,
                             const std::string& what) {
    Json json = {{"index", texture(*slot.texture, what)}};
    if (slot.texCoord != 0)
        json["texCoord"] = slot.texCoord;
    if (scaleKey && slot.scale != 1.0f)
        json[scaleKey] = jsonNumber(slot.scale);
    const TextureTransform& t = slot.transform;
    if (t.offset != glm::vec2(0.0f) || t.rotation != 0.0f || t.scale != glm::vec2(1.0f)) {
        json["extensions"] = {{"KHR_texture_transform",
                               {{"offset", {jsonNumber(t.offset.x), jsonNumber(t.offset.y)}},
                                {"rotation", jsonNumber(t.rotation)},
                                {"scale", {jsonNumber(t.scale.x), jsonNumber(t.scale.y)}}}}};
        textureTransform_ = true;
    }
    return json;
}

int MeshWriter::texture(const Texture& t, const std::string& what) {
    if (const auto it = texturesByAddress_.find(&t); it != texturesByAddress_.end())
        return it->second;
    if (!t.image)
        throw Error(ErrorCode::InvalidArgument, what + ": texture '" + t.name + "' has no image");
    checkSamplerValues(t, what);
    if (t.sampler.magFilter != TextureFilter::Nearest &&
        t.sampler.magFilter != TextureFilter::Linear) {
        throw Error(ErrorCode::InvalidArgument,
                    what + ": texture '" + t.name + "' has magnification filter " +
                        std::to_string(filterCode(t.sampler.magFilter)) +
                        ", which glTF does not allow (9728, nearest, or 9729, linear)");
    }
    Json json = {{"sampler", sampler(t.sampler)}, {"source", image(*t.image)}};
    if (!t.name.empty())
        json["name"] = t.name;
    textures_.push_back(std::move(json));
    return texturesByAddress_[&t] = int(textures_.size() - 1);
}

int MeshWriter::image(const Image& image) {
    if (const auto it = imagesByAddress_.find(&image); it != imagesByAddress_.end())
        return it->second;
    const std::vector<std::uint8_t> png = encodePng(image);
    images_.push_back({{"bufferView", buffer_.addView(png)}, {"mimeType", "image/png"}});
    return imagesByAddress_[&image] = int(images_.size() - 1);
}

int MeshWriter::sampler(const ::sg::Sampler& s) {
    const Sampler key{s.magFilter, s.minFilter, s.wrapS, s.wrapT};
    if (const auto it = samplersByValue_.find(key); it != samplersByValue_.end())
        return it->second;
    samplers_.push_back({{"magFilter", filterCode(s.magFilter)},
                         {"minFilter", filterCode(s.minFilter)},
                         {"wrapS", wrapCode(s.wrapS)},
                         {"wrapT", wrapCode(s.wrapT)}});
    return samplersByValue_[key] = int(samplers_.size() - 1);
}

void MeshWriter::finish(Json& document, std::vector<std::string>& extensionsUsed) {
    const auto move = [&](const char* key, Json& array) {
        if (!array.empty())
            document[key] = std::move(array);
    };
    move("meshes", meshes_);
    move("materials", materials_);
    move("textures", textures_);
    move("images", images_);
    move("samplers", samplers_);
    if (unlit_)
        extensionsUsed.push_back("KHR_materials_unlit");
    if (textureTransform_)
        extensionsUsed.push_back("KHR_texture_transform");
}

}  // namespace sg::gltfexport
