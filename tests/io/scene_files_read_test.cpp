// SceneLoadOptions::files: every file a load reads, which the tools check their outputs against
// (apps/sg/input_files.hpp): a glTF file's external buffers and images, a scene file's models
// and theirs.
#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "sg/behaviours/behaviour_registry.hpp"
#include "sg/io/image.hpp"
#include "sg/io/scene_loader.hpp"
#include "support/temp_folder.hpp"
#include "support/textured_model.hpp"

namespace sg {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> filesReadBy(const fs::path& path) {
    std::vector<fs::path> files;
    SceneLoadOptions options;
    options.files = &files;
    loadScene(path, BehaviourRegistry::withBuiltins(), options);
    return files;
}

TEST(SceneFilesRead, GltfListsItselfItsBufferAndItsImage) {
    const test::TempFolder dir;
    writePng(dir / "any.png", makeImage(2, 2));
    test::writeTexturedModel(dir, dir / "any.png");
    EXPECT_EQ(filesReadBy(dir / "textured.gltf"),
              (std::vector<fs::path>{dir / "textured.gltf", dir / "tri.bin", dir / "tex.png"}));
}

TEST(SceneFilesRead, SceneFileListsItselfAndItsModelsFiles) {
    const test::TempFolder dir;
    writePng(dir / "any.png", makeImage(2, 2));
    test::writeTexturedModel(dir, dir / "any.png");
    EXPECT_EQ(filesReadBy(dir / "textured_scene.json"),
              (std::vector<fs::path>{dir / "textured_scene.json", dir / "textured.gltf",
                                     dir / "tri.bin", dir / "tex.png"}));
}

// A scene file without models, or a self-contained glTF file (data URIs), reads itself alone.
TEST(SceneFilesRead, SelfContainedFilesListOnlyThemselves) {
    const fs::path solar = fs::path(SG_SCENES_DIR) / "simple_solar.json";
    EXPECT_EQ(filesReadBy(solar), std::vector<fs::path>{solar});
    const fs::path pbr = fs::path(SG_GLTF_DATA_DIR) / "pbr_scene.gltf";
    EXPECT_EQ(filesReadBy(pbr), std::vector<fs::path>{pbr});
}

}  // namespace
}  // namespace sg
