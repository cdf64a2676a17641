// Private: the pieces of the glTF writer (sg/io/gltf_export.hpp), shared by its source files.
//
//   gltf_export.cpp           the public functions: containers (.gltf, .glb) and the file
//   gltf_export_document.cpp  the JSON document: nodes, cameras, lights, skins, the scene
//   gltf_export_mesh.cpp      meshes, materials, textures, images and samplers
//   gltf_export_bake.cpp      bakeAnimation() and the animation JSON
//   gltf_export_buffer.cpp    the binary buffer, bufferViews and accessors
//
// Every error message starts with `where` ("exportGltf(): 'out.glb'" or "encodeGltf()"), then
// names the node path or mesh it is about.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "io/gltf_export_buffer.hpp"
#include "sg/io/gltf_export.hpp"
#include "sg/scene/scene.hpp"

namespace sg::gltfexport {

struct GltfDocument {
    Json json;                      // everything but "buffers", which the container adds
    std::vector<std::uint8_t> bin;  // the one buffer's bytes (empty: no buffer)
};

GltfDocument buildDocument(Scene& scene, const GltfExportOptions& options,
                           const std::string& where);

// encodeGltf() with the file size limit as a parameter (kMaxGltfFileBytes there, which the
// importer holds files to), so that tests can reach it without writing a gibibyte.
std::vector<std::uint8_t> encodeWithin(const Scene& scene, GltfContainer container,
                                       const GltfExportOptions& options, const std::string& where,
                                       std::size_t maxFileBytes);

// "<field> 2 is outside glTF's range (0 to 1)": the refusal of a number `sg validate` would
// refuse, the same words for nodes' cameras and lights and for materials.
std::string outsideGltfRange(const char* field, double value, double low, double high);

// Node index in the glTF file of each scene node.
using NodeIndex = std::unordered_map<TransformHandle, int>;

// The "animations" entry for a bake; null when nothing moves (no tracks, or fewer than 2 keys).
Json animationJson(const BakedAnimation& animation, const NodeIndex& nodes, BufferBuilder& buffer,
                   const std::string& name, const std::string& where);

// Meshes and everything they reference, each written once however many nodes share it.
class MeshWriter {
  public:
    MeshWriter(BufferBuilder& buffer, const std::string& where) : buffer_(buffer), where_(where) {}

    // The glTF mesh index for a node's MeshComponent; `node` names it in messages. Its path is
    // built for each built-in shape's node (the colour check's message) and for an imported
    // mesh's first node: O(depth) each, the depth at most kMaxGltfNodeDepth, as build() checks
    // before it writes any node.
    int meshFor(const MeshComponent& component, const Transform& node);

    // Moves "meshes", "materials", "textures", "images", "samplers" (the non-empty ones) into
    // the document, and adds the extensions they use to `extensionsUsed`.
    void finish(Json& document, std::vector<std::string>& extensionsUsed);

  private:
    using Sampler = std::tuple<TextureFilter, TextureFilter, TextureWrap, TextureWrap>;
    using ColorKey = std::tuple<float, float, float, bool>;

    Json primitive(const MeshData& geometry, const std::string& what);
    Json attributes(const MeshData& geometry, const std::string& what);
    int builtinMaterial(const MeshComponent& component, const Transform& node);
    int material(const Material& material);
    Json textureSlot(const TextureSlot& slot, const char* scaleKey, const std::string& what);
    int texture(const Texture& texture, const std::string& what);
    int image(const Image& image);
    int sampler(const ::sg::Sampler& sampler);

    BufferBuilder& buffer_;
    const std::string& where_;
    Json meshes_ = Json::array();
    Json materials_ = Json::array();
    Json textures_ = Json::array();
    Json images_ = Json::array();
    Json samplers_ = Json::array();
    std::array<std::optional<Json>, 6> builtinPrimitives_;  // by BuiltinMesh, without material
    std::map<std::pair<BuiltinMesh, int>, int> builtinMeshes_;
    std::map<ColorKey, int> builtinMaterials_;
    std::unordered_map<const Mesh*, int> assetMeshes_;
    std::unordered_map<const MeshData*, Json> assetPrimitives_;  // without material
    std::unordered_map<const Material*, int> assetMaterials_;
    std::unordered_map<const Texture*, int> texturesByAddress_;
    std::unordered_map<const Image*, int> imagesByAddress_;
    std::map<Sampler, int> samplersByValue_;
    bool unlit_ = false;
    bool textureTransform_ = false;
};

}  // namespace sg::gltfexport
