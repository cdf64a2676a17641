// What the writer refuses because the importer would refuse the file (gltf_writer_test.cpp has the
// depth): world matrices that overflow floats, and files over the importer's size limit.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io/gltf_export_document.hpp"
#include "sg/io/gltf_export.hpp"
#include "sg/io/gltf_import.hpp"
#include "support/expect_error.hpp"

namespace sg {
namespace {

// Each scale is finite, their product is not: the importer refuses the file at the child, so
// the writer does, naming it.
TEST(GltfWriterLimits, RefusesWorldMatricesThatOverflowFloats) {
    Scene scene;
    Transform parent = scene.create("P");
    parent.setLocalScale(glm::vec3(1e30f));
    Transform child = scene.create("C", parent);
    child.setLocalScale(glm::vec3(1e8f));
    const std::vector<std::uint8_t> bytes = encodeGltf(scene, GltfContainer::Binary);
    EXPECT_EQ(importGltfFromMemory(bytes, "big.glb").transforms().size(), 3u);  // 1e38 fits
    child.setLocalScale(glm::vec3(1e30f));
    EXPECT_TRUE(test::throwsError([&] { encodeGltf(scene, GltfContainer::Binary); },
                                  ErrorCode::OutOfRange,
                                  "encodeGltf(): node 'P/C': world matrix overflows 32-bit floats "
                                  "(x axis (inf, 0, 0)): the translations and scales of the node "
                                  "and its ancestors are too large together, and glTF readers "
                                  "(sg's among them) refuse the file"));
}

// The importer reads no file over kMaxGltfFileBytes (a .glb could say 4 GiB), so neither
// container is written past it; checked with a small limit, in place of writing a gibibyte.
TEST(GltfWriterLimits, RefusesFilesOverTheImportersSizeLimit) {
    Scene scene;
    scene.meshes().set(scene.create("Cube").handle(), MeshComponent{});
    const auto encode = [&](GltfContainer container, std::size_t limit) {
        return gltfexport::encodeWithin(scene, container, {}, "encodeGltf()", limit);
    };
    const std::size_t glb = encode(GltfContainer::Binary, kMaxGltfFileBytes).size();
    const std::size_t gltf = encode(GltfContainer::Json, kMaxGltfFileBytes).size();
    EXPECT_EQ(encode(GltfContainer::Binary, glb).size(), glb);
    EXPECT_EQ(encode(GltfContainer::Json, gltf).size(), gltf);
    const auto over = [](std::string size, std::size_t limit) {
        return "encodeGltf(): the file would be " + size + " bytes, more than the " +
               std::to_string(limit) + " that sg reads of a glTF file; split the scene";
    };
    EXPECT_TRUE(test::throwsError([&] { encode(GltfContainer::Binary, glb - 1); },
                                  ErrorCode::Unsupported, over(std::to_string(glb), glb - 1)));
    EXPECT_TRUE(test::throwsError([&] { encode(GltfContainer::Json, gltf - 1); },
                                  ErrorCode::Unsupported, over(std::to_string(gltf), gltf - 1)));
    // The buffer's base64 text alone over the limit: refused before it is made. The cube's 24
    // vertices (POSITION and NORMAL: 576 bytes) and 36 16-bit indices (72) are 648 bytes, 864
    // in base64 after the 37 of "data:application/octet-stream;base64,".
    EXPECT_TRUE(test::throwsError([&] { encode(GltfContainer::Json, 900); }, ErrorCode::Unsupported,
                                  over("at least 901", 900)));
}

}  // namespace
}  // namespace sg
