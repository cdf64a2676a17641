// glTF import of geometry: index types, shared vertices, strips and fans, every attribute and
// component type, normals and colours made valid, sparse accessors.
#include <gtest/gtest.h>

#include "gltf_test_support.hpp"

namespace sg::test {
namespace {

using nlohmann::json;

TEST(GltfImport, IndexTypesAndNonIndexedGeometry) {
    GltfBuilder b;
    const int positions =
        b.addAccessor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, "VEC3");
    const int u8 = b.addAccessor(std::vector<std::uint8_t>{0, 1, 2, 2, 1, 3}, "SCALAR");
    const int u16 = b.addAccessor(std::vector<std::uint16_t>{0, 1, 2, 2, 1, 3}, "SCALAR");
    const int u32 = b.addAccessor(std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3}, "SCALAR");
    int n = 0;
    for (int indices : {u8, u16, u32, -1}) {
        const int mesh = b.addMesh({{"POSITION", positions}, {"NORMAL", positions}}, indices,
                                   indices < 0 ? 0 : 4);
        b.addRoot(b.addNode({{"name", "n" + std::to_string(n++)}, {"mesh", mesh}}));
    }
    Scene scene = load(b);
    const std::vector<std::uint32_t> expected{0, 1, 2, 2, 1, 3};
    for (int i = 0; i < 3; ++i)
        EXPECT_EQ(primitiveGeometry(scene, "test/n" + std::to_string(i)).indices, expected);
    const MeshData& points = primitiveGeometry(scene, "test/n3");
    EXPECT_EQ(points.mode, PrimitiveMode::Points);
    EXPECT_EQ(points.indices, (std::vector<std::uint32_t>{0, 1, 2, 3}));
}

// Exporters that give several primitives one vertex buffer: each primitive keeps the vertices its
// indices use, in their order, with every attribute (morph targets too) and the indices renumbered;
// fewer indices than a quarter of the vertices are sorted to find them (the second primitive),
// more are looked up in a table of all the vertices (the third). A primitive with vertex
// accessors of its own keeps them as they are, used or not.
TEST(GltfImport, PrimitivesSharingVerticesKeepOnlyThoseTheyUse) {
    GltfBuilder b;
    std::vector<float> xyz;
    std::vector<float> uv;
    std::vector<float> offsets;
    std::vector<std::uint16_t> all;
    for (int v = 0; v < 16; ++v) {
        xyz.insert(xyz.end(), {float(v), 0, 0});
        uv.insert(uv.end(), {0, float(v)});
        offsets.insert(offsets.end(), {0, 0, float(v)});
        all.push_back(std::uint16_t(v));
    }
    all.insert(all.end(), {0, 1});  // 18: whole triangles
    const int positions = b.addAccessor(xyz, "VEC3");
    std::vector<float> up;
    for (int v = 0; v < 16; ++v)
        up.insert(up.end(), {0, 1, 0});
    const int normals = b.addAccessor(up, "VEC3");
    const int texcoords = b.addAccessor(uv, "VEC2");
    const int target = b.addAccessor(offsets, "VEC3");
    const int few = b.addAccessor(std::vector<std::uint16_t>{5, 1, 4}, "SCALAR");
    const int more = b.addAccessor(std::vector<std::uint16_t>{9, 3, 12, 12, 3, 7}, "SCALAR");
    const json attributes = {
        {"POSITION", positions}, {"NORMAL", normals}, {"TEXCOORD_0", texcoords}};
    const int mesh = b.addMesh(attributes, b.addAccessor(all, "SCALAR"));
    for (int indices : {few, more})
        b.doc["meshes"][mesh]["primitives"].push_back(
            {{"attributes", attributes}, {"indices", indices}});
    for (json& primitive : b.doc["meshes"][mesh]["primitives"])
        primitive["targets"] = {{{"POSITION", target}}};
    b.addRoot(b.addNode({{"name", "M"}, {"mesh", mesh}}));
    const int own = b.addMesh(
        {{"POSITION", b.addAccessor(xyz, "VEC3")}, {"NORMAL", b.addAccessor(xyz, "VEC3")}}, few);
    b.addRoot(b.addNode({{"name", "Own"}, {"mesh", own}}));
    Scene scene = load(b);

    const auto x = [](std::vector<int> values) {
        std::vector<glm::vec3> out;
        for (int v : values)
            out.emplace_back(float(v), 0, 0);
        return out;
    };
    EXPECT_EQ(primitiveGeometry(scene, "test/Own").positions,
              x({0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15}));
    EXPECT_EQ(primitiveGeometry(scene, "test/Own").indices, (std::vector<std::uint32_t>{5, 1, 4}));
    const MeshData& whole =
        primitiveGeometry(scene, "test/M", 0);  // uses every vertex: as in the file
    EXPECT_EQ(whole.positions.size(), 16u);
    EXPECT_EQ(whole.indices, std::vector<std::uint32_t>(all.begin(), all.end()));
    const MeshData& part = primitiveGeometry(scene, "test/M", 1);  // vertices 1, 4 and 5
    EXPECT_EQ(part.positions, x({1, 4, 5}));
    EXPECT_EQ(part.normals, std::vector<glm::vec3>(3, glm::vec3(0, 1, 0)));
    EXPECT_EQ(part.texcoords0, (std::vector<glm::vec2>{{0, 1}, {0, 4}, {0, 5}}));
    ASSERT_EQ(part.morphTargets.size(), 1u);
    EXPECT_EQ(part.morphTargets[0].positions,
              (std::vector<glm::vec3>{{0, 0, 1}, {0, 0, 4}, {0, 0, 5}}));
    EXPECT_EQ(part.indices, (std::vector<std::uint32_t>{2, 0, 1}));
    const MeshData& other = primitiveGeometry(scene, "test/M", 2);  // vertices 3, 7, 9 and 12
    EXPECT_EQ(other.positions, x({3, 7, 9, 12}));
    EXPECT_EQ(other.morphTargets[0].positions[3], glm::vec3(0, 0, 12));
    EXPECT_EQ(other.indices, (std::vector<std::uint32_t>{2, 0, 3, 3, 0, 1}));
}

// Primitives with the same accessors and mode (sg export writes a shape's vertices once for all
// its colours) share one MeshData, whatever their material and mesh; one that differs in a
// single accessor, or in its mode, has its own.
TEST(GltfImport, PrimitivesWithTheSameAccessorsShareTheirGeometry) {
    GltfBuilder b;
    const int positions = b.addAccessor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    const int normals = b.addAccessor(std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
    const int indices = b.addAccessor(std::vector<std::uint16_t>{0, 1, 2}, "SCALAR");
    const int otherIndices = b.addAccessor(std::vector<std::uint16_t>{0, 1, 2}, "SCALAR");
    const json attributes = {{"POSITION", positions}, {"NORMAL", normals}};
    b.doc["materials"] = json::array({json::object(), json::object()});
    const struct {
        const char* name;
        int indices;
        int mode;
        int material;
    } nodes[] = {{"Red", indices, 4, 0},
                 {"Green", indices, 4, 1},
                 {"Reindexed", otherIndices, 4, 0},
                 {"Points", indices, 0, 0}};
    for (const auto& n : nodes) {
        const int mesh = b.addMesh(attributes, n.indices, n.mode);
        b.doc["meshes"][mesh]["primitives"][0]["material"] = n.material;
        b.addRoot(b.addNode({{"name", n.name}, {"mesh", mesh}}));
    }
    Scene scene = load(b);
    const auto primitive = [&](const char* name) -> const MeshPrimitive& {
        return scene.meshes()
            .find(scene.find(std::string("test/") + name).handle())
            ->asset->primitives.at(0);
    };
    EXPECT_EQ(primitive("Red").geometry, primitive("Green").geometry);
    EXPECT_NE(primitive("Red").material, primitive("Green").material);
    EXPECT_NE(primitive("Red").geometry, primitive("Reindexed").geometry);
    EXPECT_NE(primitive("Red").geometry, primitive("Points").geometry);
    EXPECT_EQ(primitive("Green").geometry->indices, (std::vector<std::uint32_t>{0, 1, 2}));
    EXPECT_EQ(primitive("Reindexed").geometry->indices, (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST(GltfImport, StripsLoopsAndFansBecomeLists) {
    GltfBuilder b;
    const int positions =
        b.addAccessor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 2, 1, 0}, "VEC3");
    const int mode[] = {5, 6, 2, 3};
    for (int i = 0; i < 4; ++i) {
        const int mesh = b.addMesh({{"POSITION", positions}, {"NORMAL", positions}}, -1, mode[i]);
        b.addRoot(b.addNode({{"name", "m" + std::to_string(mode[i])}, {"mesh", mesh}}));
    }
    Scene scene = load(b);
    EXPECT_EQ(primitiveGeometry(scene, "test/m5").indices,
              (std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4}));  // odd ones flipped
    EXPECT_EQ(primitiveGeometry(scene, "test/m6").indices,
              (std::vector<std::uint32_t>{1, 2, 0, 2, 3, 0, 3, 4, 0}));
    EXPECT_EQ(primitiveGeometry(scene, "test/m2").indices,
              (std::vector<std::uint32_t>{0, 1, 1, 2, 2, 3, 3, 4, 4, 0}));
    EXPECT_EQ(primitiveGeometry(scene, "test/m3").indices,
              (std::vector<std::uint32_t>{0, 1, 1, 2, 2, 3, 3, 4}));
    EXPECT_EQ(primitiveGeometry(scene, "test/m3").mode, PrimitiveMode::Lines);
}

TEST(GltfImport, EveryAttributeAndComponentType) {
    GltfBuilder b;
    b.doc["extensionsUsed"] = b.doc["extensionsRequired"] = {"KHR_mesh_quantization"};
    // Positions as normalized shorts (KHR_mesh_quantization), padded to a 12-byte stride.
    const int positions = b.addAccessor(
        std::vector<std::int16_t>{0, 0, 0, 32767, 0, 0, 0, -32767, 0}, "VEC3", true, 12);
    const int uv = b.addAccessor(std::vector<std::uint8_t>{0, 255, 255, 0, 51, 102}, "VEC2", true);
    const int uv1 = b.addAccessor(std::vector<float>{1, 2, 3, 4, 5, 6}, "VEC2");
    const int color = b.addAccessor(std::vector<float>{1, 0, 0, 0, 1, 0, 0, 0, 1}, "VEC3");
    const int tangent =
        b.addAccessor(std::vector<float>{1, 0, 0, 1, 1, 0, 0, -1, 1, 0, 0, 1}, "VEC4");
    // Normals as normalized bytes (KHR_mesh_quantization): tangents count only with normals.
    const int normal = b.addAccessor(std::vector<std::int8_t>{0, 0, -127, 0, 0, -127, 0, 0, -127},
                                     "VEC3", true, 4);
    const int joints =
        b.addAccessor(std::vector<std::uint16_t>{0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0}, "VEC4");
    const int weights = b.addAccessor(
        std::vector<std::uint8_t>{255, 0, 0, 0, 128, 127, 0, 0, 255, 0, 0, 0}, "VEC4", true);
    const int mesh = b.addMesh({{"POSITION", positions},
                                {"TEXCOORD_0", uv},
                                {"TEXCOORD_1", uv1},
                                {"COLOR_0", color},
                                {"TANGENT", tangent},
                                {"NORMAL", normal},
                                {"JOINTS_0", joints},
                                {"WEIGHTS_0", weights}});
    b.addRoot(b.addNode({{"name", "M"}, {"mesh", mesh}}));
    Scene scene = load(b);
    const MeshData& m = primitiveGeometry(scene, "test/M");
    EXPECT_EQ(m.positions[1], glm::vec3(1, 0, 0));
    EXPECT_EQ(m.positions[2], glm::vec3(0, -1, 0));
    EXPECT_EQ(m.texcoords0[0], glm::vec2(0, 1));
    EXPECT_NEAR(m.texcoords0[2].y, 0.4f, 1e-6f);
    EXPECT_EQ(m.texcoords1[2], glm::vec2(5, 6));
    EXPECT_EQ(m.colors[1], glm::vec4(0, 1, 0, 1));  // COLOR_0 vec3: alpha 1
    EXPECT_EQ(m.tangents[1], glm::vec4(1, 0, 0, -1));
    EXPECT_EQ(m.joints[0], glm::u16vec4(0, 1, 0, 0));
    EXPECT_NEAR(m.weights[1].x, 128.0f / 255.0f, 1e-6f);
    EXPECT_EQ(m.normals[2], glm::vec3(0, 0, -1));
}

TEST(GltfImport, WithoutNormalsTheNormalsAreFlatAndTheTangentsIgnored) {
    // glTF: "When normals are not specified, client implementations MUST calculate flat normals
    // and the provided tangents (if present) MUST be ignored."
    GltfBuilder b;
    const int positions = b.addAccessor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, -1, 0}, "VEC3");
    const int tangent =
        b.addAccessor(std::vector<float>{1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1}, "VEC4");
    const int mesh = b.addMesh({{"POSITION", positions}, {"TANGENT", tangent}});
    b.addRoot(b.addNode({{"name", "M"}, {"mesh", mesh}}));
    std::vector<std::string> warnings;
    Scene scene = load(b, &warnings);
    const MeshData& m = primitiveGeometry(scene, "test/M");
    EXPECT_TRUE(m.tangents.empty());
    // The flat normals of the triangle (0,0,0), (1,0,0), (0,-1,0), which faces -Z.
    ASSERT_EQ(m.normals.size(), 3u);
    EXPECT_EQ(m.normals[0], glm::vec3(0, 0, -1));
    EXPECT_EQ(warnings, std::vector<std::string>{
                            "test.gltf: /meshes/0/primitives/0/attributes/TANGENT: ignored: "
                            "without NORMAL the normals are flat, and glTF says the tangents "
                            "given are then ignored"});
}

TEST(GltfImport, NormalsAreMadeUnitAndColoursClamped) {
    GltfBuilder b;
    const int positions = b.addAccessor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    // Within the Khronos validator's 5e-4 of unit length: kept; 2 and 0: made unit (0: +Z).
    const int normals = b.addAccessor(std::vector<float>{0, 0, 1.0004f, 0, 2, 0, 0, 0, 0}, "VEC3");
    const int colours =
        b.addAccessor(std::vector<float>{1, 0, 0, 1, 1.5f, 0, -0.5f, 1, 0, 0, 1, 2}, "VEC4");
    b.addRoot(b.addNode(
        {{"name", "M"},
         {"mesh",
          b.addMesh({{"POSITION", positions}, {"NORMAL", normals}, {"COLOR_0", colours}})}}));
    std::vector<std::string> warnings;
    Scene scene = load(b, &warnings);
    const MeshData& m = primitiveGeometry(scene, "test/M");
    EXPECT_EQ(m.normals, (std::vector<glm::vec3>{{0, 0, 1.0004f}, {0, 1, 0}, {0, 0, 1}}));
    EXPECT_EQ(m.colors, (std::vector<glm::vec4>{{1, 0, 0, 1}, {1, 0, 0, 1}, {0, 0, 1, 1}}));
    EXPECT_EQ(warnings,
              (std::vector<std::string>{
                  "test.gltf: /meshes/0/primitives/0/attributes/NORMAL: 2 of 3 vectors are not "
                  "unit length (the first, number 1, has length 2); normalized (zero ones: +Z)",
                  "test.gltf: /meshes/0/primitives/0/attributes/COLOR_0: 2 of 3 colours have "
                  "components outside [0, 1]; clamped"}));
}

TEST(GltfImport, SparseAccessorsOverrideTheBase) {
    GltfBuilder b;
    const int positions = b.addAccessor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    const std::vector<std::uint16_t> indices{1, 2};
    const std::vector<float> values{5, 5, 5, 7, 7, 7};
    const int iv = b.addView(indices.data(), 4);
    const int vv = b.addView(values.data(), 24);
    b.doc["accessors"][positions]["sparse"] = {
        {"count", 2},
        {"indices", {{"bufferView", iv}, {"componentType", 5123}}},
        {"values", {{"bufferView", vv}}}};
    // And one with no bufferView at all: zeros plus the sparse values.
    b.doc["accessors"].push_back({{"componentType", 5126},
                                  {"count", 3},
                                  {"type", "VEC3"},
                                  {"sparse", b.doc["accessors"][positions]["sparse"]}});
    const int zeros = int(b.doc["accessors"].size()) - 1;
    b.addRoot(b.addNode({{"name", "S"}, {"mesh", b.addMesh({{"POSITION", positions}})}}));
    b.addRoot(b.addNode({{"name", "Z"}, {"mesh", b.addMesh({{"POSITION", zeros}})}}));
    Scene scene = load(b);
    EXPECT_EQ(primitiveGeometry(scene, "test/S").positions,
              (std::vector<glm::vec3>{{0, 0, 0}, {5, 5, 5}, {7, 7, 7}}));
    EXPECT_EQ(primitiveGeometry(scene, "test/Z").positions,
              (std::vector<glm::vec3>{{0, 0, 0}, {5, 5, 5}, {7, 7, 7}}));
}

}  // namespace
}  // namespace sg::test
