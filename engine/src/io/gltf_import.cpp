#include "sg/io/gltf_import.hpp"

#include <string>

#include "io/gltf_build.hpp"
#include "io/gltf_validate.hpp"
#include "sg/core/error.hpp"

namespace sg {
namespace gltf {

LoadedGltf loadGltf(std::span<const std::uint8_t> bytes, const Context& context) {
    LoadedGltf loaded;
    loaded.parsed = parseGltf(bytes, context);
    validateModel(loaded.parsed, context);
    loaded.prepared.materials = prepareMaterials(loaded.parsed, context);
    loaded.prepared.meshes = prepareMeshes(loaded.parsed, loaded.prepared.materials, context);
    loaded.prepared.clips = prepareAnimations(loaded.parsed, context);
    loaded.prepared.skinMatrices = prepareSkinMatrices(loaded.parsed, context);
    return loaded;
}

}  // namespace gltf

namespace {

gltf::Context makeContext(std::string source, std::filesystem::path baseDirectory,
                          const GltfImportOptions& options) {
    gltf::Context context;
    context.source = std::move(source);
    context.baseDirectory = std::move(baseDirectory);
    context.warnings = options.warnings;
    return context;
}

// The folder external files are looked up in: the file's own ("." for a bare file name).
std::filesystem::path folderOf(const std::filesystem::path& path) {
    return path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
}

std::string rootName(std::string_view sourceName) {
    std::string name = std::filesystem::path(std::string(sourceName)).stem().string();
    std::replace(name.begin(), name.end(), '/', '_');
    return name.empty() ? "gltf" : name;
}

// Warnings are kept aside until the import succeeds, so a failed one adds none.
void importInto(Scene& scene, const Transform& parent, std::span<const std::uint8_t> bytes,
                gltf::Context context, const GltfImportOptions& options) {
    std::vector<std::string> warnings;
    context.warnings = options.warnings != nullptr ? &warnings : nullptr;
    const gltf::LoadedGltf loaded = gltf::loadGltf(bytes, context);
    gltf::buildGltfScene(scene, parent, loaded, options.scene, context);
    if (options.warnings != nullptr)
        options.warnings->insert(options.warnings->end(), warnings.begin(), warnings.end());
}

}  // namespace

Scene importGltfFromMemory(std::span<const std::uint8_t> bytes, std::string_view sourceName,
                           const std::filesystem::path& baseDirectory,
                           const GltfImportOptions& options) {
    Scene scene;
    const Transform root = scene.create(rootName(sourceName));
    importInto(scene, root, bytes, makeContext(std::string(sourceName), baseDirectory, options),
               options);
    return scene;
}

Scene importGltf(const std::filesystem::path& path, const GltfImportOptions& options) {
    const std::vector<std::uint8_t> bytes = gltf::readWholeFile(path, "importGltf");
    Scene scene;
    const Transform root = scene.create(rootName(path.string()));
    importInto(scene, root, bytes, makeContext(path.string(), folderOf(path), options), options);
    return scene;
}

void importGltfInto(Scene& scene, const Transform& parent, const std::filesystem::path& path,
                    const GltfImportOptions& options) {
    if (!parent.alive() || parent.tree() != &scene.transforms()) {
        throw Error(ErrorCode::InvalidArgument,
                    "importGltfInto(): the parent is not a live node of the scene");
    }
    const std::vector<std::uint8_t> bytes = gltf::readWholeFile(path, "importGltfInto");
    importInto(scene, parent, bytes, makeContext(path.string(), folderOf(path), options), options);
}

}  // namespace sg
