// isLoadableSceneFile (sg/io/scene_loader.hpp): the extensions loadScene() takes, ".json",
// ".gltf" and ".glb" in any case, by the name alone (nothing is opened).
#include <gtest/gtest.h>

#include "sg/io/scene_loader.hpp"

namespace sg {
namespace {

struct LoadableNameRow {
    const char* path;
    bool loadable;
};

constexpr LoadableNameRow kLoadableNames[] = {
    {"scene.json", true},
    {"model.gltf", true},
    {"model.glb", true},
    {"SCENE.JSON", true},
    {"Model.GlTf", true},
    {"model.GLB", true},
    {"some/folder/scene.json", true},
    {"a.b/model.glb", true},
    {"archive.tar.json", true},  // the last extension counts
    {"scene.json.bak", false},
    {"scene.jsonl", false},
    {"model.gltf2", false},
    {"model.obj", false},
    {"picture.png", false},
    {"json", false},   // a name, no extension
    {".json", false},  // a hidden file's name, no extension
    {"scene.", false},
    {"scene", false},
    {"", false},
    {"folder.json/", false},  // a folder's path: no file name
};

TEST(SceneLoader, IsLoadableSceneFileByExtensionInAnyCase) {
    for (const LoadableNameRow& row : kLoadableNames)
        EXPECT_EQ(isLoadableSceneFile(row.path), row.loadable) << "'" << row.path << "'";
}

}  // namespace
}  // namespace sg
