// glTF import: hierarchy, matrices, materials, cameras and lights, skins, scenes, containers and
// external files, on files the tests write, against values computed here (geometry:
// import_geometry_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "gltf_test_support.hpp"
#include "sg/io/image.hpp"
#include "support/expect_error.hpp"
#include "support/temp_folder.hpp"

namespace sg::test {
namespace {

using nlohmann::json;

TEST(GltfImport, HierarchyWorldMatricesMatchIndependentProducts) {
    GltfBuilder b;
    const float s = std::sqrt(0.5f);
    const int child = b.addNode({{"name", "B"}, {"translation", {0, 0, 1}}});
    const int a = b.addNode({{"name", "A"},
                             {"translation", {1, 2, 3}},
                             {"rotation", {0, s, 0, s}},
                             {"scale", {2, 2, 2}},
                             {"children", {child}}});
    b.addRoot(a);
    Scene scene = load(b);
    const glm::mat4 worldA = glm::scale(
        glm::rotate(glm::translate(glm::mat4(1), {1, 2, 3}), glm::radians(90.0f), {0, 1, 0}),
        {2, 2, 2});
    const glm::mat4 worldB = worldA * glm::translate(glm::mat4(1), {0, 0, 1});
    EXPECT_TRUE(matricesNear(worldA, scene.find("test/A").localToWorldMatrix()));
    EXPECT_TRUE(matricesNear(worldB, scene.find("test/A/B").localToWorldMatrix()));
    // (0, 0, 1) turned 90 degrees about Y is (1, 0, 0), doubled, plus (1, 2, 3).
    EXPECT_NEAR(scene.find("test/A/B").position().x, 3.0f, 1e-5f);
}

TEST(GltfImport, MatrixNodesAreDecomposedAndShearIsKeptAndWarned) {
    GltfBuilder b;
    b.addRoot(
        b.addNode({{"name", "M"}, {"matrix", {0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1}}}));
    const int child = b.addNode({{"name", "Child"}, {"translation", {0, 1, 0}}});
    b.addRoot(b.addNode({{"name", "Shear"},
                         {"mesh", b.addTriangleMesh()},
                         {"children", {child}},
                         {"matrix", {1, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 4, 0, 0, 1}}}));
    std::vector<std::string> warnings;
    Scene scene = load(b, &warnings);
    const glm::mat4 expected =
        glm::rotate(glm::translate(glm::mat4(1), {5, 6, 7}), glm::radians(90.0f), {0, 0, 1});
    EXPECT_TRUE(matricesNear(expected, scene.find("test/M").localToWorldMatrix()));
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0],
              "test.gltf: /nodes/2/matrix: not a translation-rotation-scale (matrix has shear: "
              "the columns of its 3x3 part are not orthogonal); kept as given, by an extra parent "
              "node 'Shear (matrix)'");
    // The node keeps its name, mesh and children; its world matrix is the file's.
    glm::mat4 shear(1.0f);
    shear[1][0] = 1.0f;  // column 1 is (1, 1, 0)
    shear[3] = {4, 0, 0, 1};
    const Transform node = scene.find("test/Shear (matrix)/Shear");
    ASSERT_TRUE(node);
    EXPECT_TRUE(matricesNear(shear, node.localToWorldMatrix(), 1e-6f));
    EXPECT_TRUE(scene.meshes().find(node.handle()) != nullptr);
    // The child at local (0, 1, 0): sheared to (1, 1, 0), then moved by (4, 0, 0).
    const glm::vec3 at = scene.find("test/Shear (matrix)/Shear/Child").position();
    EXPECT_NEAR(at.x, 5.0f, 1e-6f);
    EXPECT_NEAR(at.y, 1.0f, 1e-6f);
    EXPECT_NEAR(at.z, 0.0f, 1e-6f);
}

// The extra parent is a sibling of the file's nodes: it takes no name one of them has, before or
// after it in the file, so every node still has a path of its own.
TEST(GltfImport, AMatrixsExtraParentTakesNoSiblingsName) {
    for (bool extraFirst : {false, true}) {
        GltfBuilder b;
        const nlohmann::json named = {{"name", "X (matrix)"}, {"translation", {1, 0, 0}}};
        const nlohmann::json sheared = {
            {"name", "X"}, {"matrix", {1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}};
        b.addRoot(b.addNode(extraFirst ? sheared : named));
        b.addRoot(b.addNode(extraFirst ? named : sheared));
        std::vector<std::string> warnings;
        Scene scene = load(b, &warnings);
        SCOPED_TRACE(extraFirst ? "the sheared node first" : "the sheared node second");
        EXPECT_EQ(scene.find("test/X (matrix)").localPosition(), glm::vec3(1, 0, 0));
        EXPECT_TRUE(scene.find("test/X (matrix)_1/X"));
        ASSERT_EQ(warnings.size(), 1u);
        EXPECT_NE(warnings[0].find("by an extra parent node 'X (matrix)_1'"), std::string::npos)
            << warnings[0];
    }
}

// Where the two-node form cannot be used, the closest TRS stands in, with its reason.
TEST(GltfImport, AnimatedOrProjectiveMatrixBecomesTheClosestTrs) {
    GltfBuilder b;
    const int animated = b.addNode(
        {{"name", "Animated"}, {"matrix", {1, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}});
    b.addRoot(animated);
    b.addRoot(b.addNode(
        {{"name", "Projective"}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, -1, 0, 0, 0, 1}}}));
    const int times = b.addAccessor(std::vector<float>{0, 1}, "SCALAR");
    const int values = b.addAccessor(std::vector<float>{0, 0, 0, 1, 0, 0}, "VEC3");
    nlohmann::json channel = {{"sampler", 0},
                              {"target", {{"node", animated}, {"path", "translation"}}}};
    nlohmann::json sampler = {{"input", times}, {"output", values}};
    b.doc["animations"] = nlohmann::json::array({{{"samplers", nlohmann::json::array({sampler})},
                                                  {"channels", nlohmann::json::array({channel})}}});
    std::vector<std::string> warnings;
    Scene scene = load(b, &warnings);
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_EQ(warnings[0],
              "test.gltf: /nodes/0/matrix: not a translation-rotation-scale (matrix has shear: "
              "the columns of its 3x3 part are not orthogonal); the node is animated, so "
              "replaced by the closest one");
    EXPECT_EQ(warnings[1],
              "test.gltf: /nodes/1/matrix: not a translation-rotation-scale (matrix is "
              "projective: its last row is not (0, 0, 0, 1)); replaced by the closest one");
    EXPECT_NEAR(scene.find("test/Animated").localScale().y, std::sqrt(2.0f), 1e-5f);
    EXPECT_TRUE(scene.find("test/Projective"));
}

// The closest TRS measures its axes without squaring them: a float axis of length 1e20 (square
// 1e40) is no overflow, and one of 1e-25 (square 1e-50) no zero scale.
TEST(GltfImport, TheClosestTrsKeepsHugeAndTinyAxes) {
    GltfBuilder b;
    b.addRoot(b.addNode({{"name", "Projective"},
                         {"matrix", {0, 1e20, 0, 0, -1e-25, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0.5}}}));
    std::vector<std::string> warnings;
    Scene scene = load(b, &warnings);
    ASSERT_EQ(warnings.size(), 1u);
    const Transform node = scene.find("test/Projective");
    ASSERT_TRUE(node);
    const glm::mat4 world = node.localToWorldMatrix();
    EXPECT_EQ(node.localScale(), glm::vec3(1e20f, 1e-25f, 1.0f));
    EXPECT_NEAR(world[0].y / 1e20f, 1.0f, 1e-6f);
    EXPECT_NEAR(world[1].x / -1e-25f, 1.0f, 1e-6f);
    EXPECT_NEAR(world[2].z, 1.0f, 1e-6f);
}

// The closest TRS finds a mirror from the determinant's sign in double: in float, axes of 1e-25
// multiply to -1e-75, which rounds to -0 (the mirror was lost, the z axis turned half round), and
// turned axes of 1e20 to inf - inf, a NaN. Each matrix is a mirror times `length`, made
// projective (w = 0.5) so that it is neither a TRS nor two.
TEST(GltfImport, TheClosestTrsKeepsTheMirrorOfTinyAndHugeAxes) {
    glm::mat3 turned = glm::mat3_cast(glm::normalize(glm::quat(4, 1, 2, 3)));
    turned[0] = -turned[0];
    struct Row {
        const char* name;
        double length;
        glm::mat3 mirror;
    };
    const std::vector<Row> rows = {
        {"TinyMirror", 1e-25,
         glm::mat3(glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1))},
        {"TinyTurnedMirror", 1e-25, turned},
        {"HugeTurnedMirror", 1e20, turned},
    };
    for (const Row& row : rows) {
        SCOPED_TRACE(row.name);
        std::vector<double> matrix(16, 0.0);
        for (int c = 0; c < 3; ++c) {
            for (int r = 0; r < 3; ++r)
                matrix[std::size_t(c * 4 + r)] = row.length * row.mirror[c][r];
        }
        matrix[15] = 0.5;
        GltfBuilder b;
        b.addRoot(b.addNode({{"name", "Projective"}, {"matrix", matrix}}));
        std::vector<std::string> warnings;
        Scene scene = load(b, &warnings);
        ASSERT_EQ(warnings.size(), 1u);
        const glm::mat4 world = scene.find("test/Projective").localToWorldMatrix();
        for (int c = 0; c < 3; ++c) {
            for (int r = 0; r < 3; ++r) {
                EXPECT_NEAR(double(world[c][r]) / row.length, row.mirror[c][r], 1e-6)
                    << "[" << c << "][" << r << "]";
            }
        }
    }
}

TEST(GltfImport, SceneExtrasThatAreNotColoursAreIgnoredWithAWarning) {
    GltfBuilder b;
    b.addRoot(b.addNode({{"name", "N"}}));
    b.doc["scenes"][0]["extras"] = {{"sg", {{"ambient", {0.5, 2, 0}}, {"background", {0, 0, 1}}}}};
    std::vector<std::string> warnings;
    const Scene scene = load(b, &warnings);
    EXPECT_EQ(scene.ambient, Scene().ambient);
    EXPECT_EQ(scene.background, glm::vec3(0, 0, 1));
    EXPECT_EQ(warnings, std::vector<std::string>{
                            "test.gltf: /scenes/0/extras/sg/ambient: not an sRGB colour of three "
                            "numbers in 0..1; ignored"});
}

TEST(GltfImport, MaterialsTexturesAndSamplers) {
    GltfBuilder b;
    const std::vector<std::uint8_t> png = encodePng(makeImage(2, 3, {10, 20, 30, 255}));
    const int view = b.addView(png.data(), png.size());
    b.doc["images"] = {{{"bufferView", view}, {"mimeType", "image/png"}}};
    b.doc["samplers"] = {
        {{"magFilter", 9728}, {"minFilter", 9986}, {"wrapS", 33071}, {"wrapT", 33648}}};
    b.doc["textures"] = {{{"source", 0}, {"sampler", 0}}};
    b.doc["extensionsUsed"] = {"KHR_texture_transform", "KHR_materials_unlit"};
    b.doc["materials"] = {
        {{"name", "Red"},
         {"pbrMetallicRoughness",
          {{"baseColorFactor", {1, 0, 0, 0.5}},
           {"metallicFactor", 0.25},
           {"baseColorTexture",
            {{"index", 0},
             {"texCoord", 1},
             {"extensions",
              {{"KHR_texture_transform",
                {{"offset", {0.5, 0}}, {"rotation", 1.5}, {"scale", {2, 3}}}}}}}}}},
         {"normalTexture", {{"index", 0}, {"scale", 0.5}}},
         {"occlusionTexture", {{"index", 0}, {"strength", 0.75}}},
         {"emissiveTexture", {{"index", 0}}},
         {"emissiveFactor", {0.1, 0.2, 0.3}},
         {"alphaMode", "MASK"},
         {"alphaCutoff", 0.3},
         {"doubleSided", true},
         {"extensions", {{"KHR_materials_unlit", json::object()}}}}};
    const int mesh = b.addTriangleMesh();
    b.doc["meshes"][mesh]["primitives"][0]["material"] = 0;
    b.addRoot(b.addNode({{"name", "M"}, {"mesh", mesh}}));
    Scene scene = load(b);
    const Material& m =
        *scene.meshes().find(scene.find("test/M").handle())->asset->primitives[0].material;
    EXPECT_EQ(m.name, "Red");
    EXPECT_EQ(m.baseColorFactor, glm::vec4(1, 0, 0, 0.5));
    EXPECT_EQ(m.metallicFactor, 0.25f);
    EXPECT_EQ(m.emissiveFactor, glm::vec3(0.1f, 0.2f, 0.3f));
    ASSERT_TRUE(m.baseColorTexture);
    EXPECT_EQ(m.baseColorTexture.texCoord, 1);
    EXPECT_EQ(m.baseColorTexture.transform.offset, glm::vec2(0.5f, 0.0f));
    EXPECT_EQ(m.baseColorTexture.transform.rotation, 1.5f);
    EXPECT_EQ(m.baseColorTexture.transform.scale, glm::vec2(2, 3));
    const Texture& t = *m.baseColorTexture.texture;
    EXPECT_EQ(t.image->width, 2);
    EXPECT_EQ(t.image->pixel(1, 2), (Rgba8{10, 20, 30, 255}));
    EXPECT_EQ(t.sampler.magFilter, TextureFilter::Nearest);
    EXPECT_EQ(t.sampler.minFilter, TextureFilter::NearestMipmapLinear);
    EXPECT_EQ(t.sampler.wrapS, TextureWrap::ClampToEdge);
    EXPECT_EQ(t.sampler.wrapT, TextureWrap::MirroredRepeat);
    EXPECT_EQ(m.normalTexture.scale, 0.5f);
    EXPECT_EQ(m.occlusionTexture.scale, 0.75f);
    EXPECT_TRUE(m.emissiveTexture);
    // One image, one texture, shared by every slot.
    EXPECT_EQ(m.normalTexture.texture, m.baseColorTexture.texture);
    EXPECT_EQ(m.alphaMode, AlphaMode::Mask);
    EXPECT_EQ(m.alphaCutoff, 0.3f);
    EXPECT_TRUE(m.doubleSided);
    EXPECT_TRUE(m.unlit);
}

TEST(GltfImport, CamerasAndPunctualLights) {
    GltfBuilder b;
    b.doc["cameras"] = {
        {{"type", "perspective"},
         {"perspective", {{"yfov", 0.8}, {"znear", 0.1}, {"zfar", 50}, {"aspectRatio", 1.5}}}},
        {{"type", "orthographic"},
         {"orthographic", {{"xmag", 4}, {"ymag", 2}, {"znear", 0}, {"zfar", 10}}}},
        {{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}}};
    b.doc["extensionsUsed"] = {"KHR_lights_punctual"};
    b.doc["extensions"] = {
        {"KHR_lights_punctual",
         {{"lights",
           {{{"type", "spot"},
             {"color", {1, 0.5, 0}},
             {"intensity", 3},
             {"range", 9},
             {"spot", {{"innerConeAngle", 0.1}, {"outerConeAngle", 0.5}}}},
            {{"type", "directional"}, {"color", {1, 1, 1}}, {"intensity", 2}}}}}}};
    b.addRoot(b.addNode({{"name", "P"}, {"camera", 0}}));
    b.addRoot(b.addNode({{"name", "O"}, {"camera", 1}}));
    b.addRoot(b.addNode({{"name", "I"}, {"camera", 2}}));
    b.addRoot(
        b.addNode({{"name", "S"}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}}));
    b.addRoot(
        b.addNode({{"name", "D"}, {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}}));
    Scene scene = load(b);
    const CameraComponent& p = *scene.cameras().find(scene.find("test/P").handle());
    EXPECT_EQ(p.projection, CameraComponent::Projection::Perspective);
    EXPECT_EQ(p.verticalFov, 0.8f);
    EXPECT_EQ(p.aspect, 1.5f);
    EXPECT_EQ(p.nearPlane, 0.1f);
    EXPECT_EQ(p.farPlane, 50.0f);
    const CameraComponent& o = *scene.cameras().find(scene.find("test/O").handle());
    EXPECT_EQ(o.projection, CameraComponent::Projection::Orthographic);
    EXPECT_EQ(o.orthoHalfHeight, 2.0f);
    EXPECT_EQ(o.aspect, 2.0f);
    EXPECT_EQ(scene.cameras().find(scene.find("test/I").handle())->farPlane,
              std::numeric_limits<float>::infinity())
        << "no zfar: an infinite perspective";
    const PunctualLightComponent& s = *scene.punctualLights().find(scene.find("test/S").handle());
    EXPECT_EQ(s.type, PunctualLightComponent::Type::Spot);
    EXPECT_EQ(s.color, glm::vec3(1, 0.5f, 0));
    EXPECT_EQ(s.intensity, 3.0f);
    EXPECT_EQ(s.range, 9.0f);
    EXPECT_EQ(s.outerConeAngle, 0.5f);
    const DirectionalLightComponent& d = *scene.lights().find(scene.find("test/D").handle());
    EXPECT_EQ(d.intensity, 2.0f);
    EXPECT_EQ(d.color, glm::vec3(1.0f));
}

TEST(GltfImport, SkinsAndMorphWeights) {
    GltfBuilder b;
    const int positions = b.addAccessor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    const int joints = b.addAccessor(std::vector<std::uint8_t>(12, 1), "VEC4");
    const int weights =
        b.addAccessor(std::vector<float>{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
    const int offsets = b.addAccessor(std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
    std::vector<float> ibm(32, 0.0f);
    for (int j = 0; j < 2; ++j)
        for (int d = 0; d < 4; ++d)
            ibm[16 * j + 5 * d] = 1.0f;
    ibm[16 + 12] = -2.0f;  // joint 1: translation (-2, 0, 0)
    const int matrices = b.addAccessor(ibm, "MAT4");
    const int mesh =
        b.addMesh({{"POSITION", positions}, {"JOINTS_0", joints}, {"WEIGHTS_0", weights}});
    b.doc["meshes"][mesh]["primitives"][0]["targets"] = {{{"POSITION", offsets}}};
    b.doc["meshes"][mesh]["weights"] = {0.25};
    const int j0 = b.addNode({{"name", "J0"}});
    const int j1 = b.addNode({{"name", "J1"}, {"translation", {2, 0, 0}}});
    b.doc["nodes"][j0]["children"] = {j1};
    b.doc["skins"] = {{{"joints", {j0, j1}}, {"inverseBindMatrices", matrices}}};
    b.addRoot(j0);
    b.addRoot(b.addNode({{"name", "Skinned"}, {"mesh", mesh}, {"skin", 0}, {"weights", {0.75}}}));
    b.addRoot(b.addNode({{"name", "Default"}, {"mesh", mesh}}));
    Scene scene = load(b);
    const SkinComponent& skin = *scene.skins().find(scene.find("test/Skinned").handle());
    ASSERT_EQ(skin.joints.size(), 2u);
    EXPECT_EQ(skin.joints[1], scene.find("test/J0/J1").handle());
    EXPECT_EQ(skin.inverseBindMatrices[1][3], glm::vec4(-2, 0, 0, 1));
    const MeshComponent& skinned = *scene.meshes().find(scene.find("test/Skinned").handle());
    EXPECT_EQ(skinned.morphWeights, std::vector<float>{0.75f});
    EXPECT_EQ(skinned.asset->defaultWeights, std::vector<float>{0.25f});
    EXPECT_EQ(skinned.asset->primitives[0].geometry->morphTargets[0].positions[2],
              glm::vec3(0, 0, 1));
    EXPECT_TRUE(scene.meshes().find(scene.find("test/Default").handle())->morphWeights.empty());
}

TEST(GltfImport, SceneChoiceByDefaultIndexAndName) {
    GltfBuilder b;
    b.doc["scenes"] = {{{"name", "First"}, {"nodes", {0}}}, {{"name", "Second"}, {"nodes", {1}}}};
    b.doc["scene"] = 1;
    b.addNode({{"name", "A"}});
    b.addNode({{"name", "B"}});
    EXPECT_TRUE(load(b).find("test/B"));
    EXPECT_TRUE(load(b, nullptr, std::size_t(0)).find("test/A"));
    EXPECT_TRUE(load(b, nullptr, std::string("First")).find("test/A"));
    EXPECT_FALSE(load(b, nullptr, std::string("First")).find("test/B"));
    EXPECT_TRUE(throwsError([&] { load(b, nullptr, std::size_t(2)); }, ErrorCode::NotFound,
                            "test.gltf: /scenes: no scene 2 (there are 2)"));
    EXPECT_TRUE(
        throwsError([&] { load(b, nullptr, std::string("Third")); }, ErrorCode::NotFound,
                    "test.gltf: /scenes: no scene named 'Third' (scenes: 0 'First', 1 'Second')"));
    b.doc.erase("scene");
    EXPECT_TRUE(load(b).find("test/A"));  // no default: scene 0
}

// The file's scene names and the name asked for are quoted as other names are: a control
// character escaped, not written into the message.
TEST(GltfImport, SceneNamesInMessagesAreEscaped) {
    GltfBuilder b;
    b.doc["scenes"] = {{{"name", "Fir\nst"}, {"nodes", {0}}}};
    b.addNode({{"name", "A"}});
    EXPECT_TRUE(throwsError([&] { load(b, nullptr, std::string("Th\x1bird")); },
                            ErrorCode::NotFound,
                            "test.gltf: /scenes: no scene named 'Th\\x1bird' (scenes: 0 "
                            "'Fir\\x0ast')"));
}

TEST(GltfImport, GlbLoadsLikeTheText) {
    GltfBuilder b;
    b.addRoot(
        b.addNode({{"name", "T"}, {"mesh", b.addTriangleMesh()}, {"translation", {1, 2, 3}}}));
    const std::vector<std::uint8_t> glb = b.glb();
    Scene scene = importGltfFromMemory(glb, "model.glb");
    EXPECT_EQ(scene.find("model/T").position(), glm::vec3(1, 2, 3));
    EXPECT_EQ(primitiveGeometry(scene, "model/T").positions.size(), 3u);
}

// The BIN chunk is read in place; at an address not aligned for floats it is copied value by
// value instead, with the same result.
TEST(GltfImport, GlbAtAnyAddressLoadsTheSame) {
    GltfBuilder b;
    const int positions =
        b.addAccessor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, "VEC3");
    const int normals = b.addAccessor(std::vector<float>(12, 0.5f), "VEC3");
    const int uvs = b.addAccessor(std::vector<float>{0, 0, 1, 0, 0, 1, 1, 1}, "VEC2");
    const int indices = b.addAccessor(std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3}, "SCALAR");
    const int mesh =
        b.addMesh({{"POSITION", positions}, {"NORMAL", normals}, {"TEXCOORD_0", uvs}}, indices);
    b.addRoot(b.addNode({{"name", "T"}, {"mesh", mesh}}));
    const std::vector<std::uint8_t> glb = b.glb();
    std::vector<std::uint8_t> shifted(glb.size() + 1);
    std::copy(glb.begin(), glb.end(), shifted.begin() + 1);
    Scene aligned = importGltfFromMemory(glb, "model.glb");
    Scene unaligned = importGltfFromMemory(std::span(shifted).subspan(1), "model.glb");
    EXPECT_EQ(primitiveGeometry(aligned, "model/T").indices,
              (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3}));
    EXPECT_EQ(primitiveGeometry(aligned, "model/T").texcoords0[3], glm::vec2(1, 1));
    EXPECT_EQ(primitiveGeometry(unaligned, "model/T").positions,
              primitiveGeometry(aligned, "model/T").positions);
    EXPECT_EQ(primitiveGeometry(unaligned, "model/T").indices,
              primitiveGeometry(aligned, "model/T").indices);
    EXPECT_EQ(primitiveGeometry(unaligned, "model/T").normals,
              primitiveGeometry(aligned, "model/T").normals);
    EXPECT_EQ(primitiveGeometry(unaligned, "model/T").texcoords0,
              primitiveGeometry(aligned, "model/T").texcoords0);
}

TEST(GltfImport, ExtensionsRequiredAndUsed) {
    GltfBuilder b;
    b.doc["extensionsUsed"] = {"KHR_materials_unlit", "EXT_fancy"};
    std::vector<std::string> warnings;
    load(b, &warnings);
    EXPECT_EQ(warnings,
              std::vector<std::string>{"test.gltf: /extensionsUsed/1: extension 'EXT_fancy' is not "
                                       "supported; ignored"});
    b.doc["extensionsRequired"] = {"EXT_fancy"};
    EXPECT_TRUE(throwsError([&] { load(b); }, ErrorCode::Unsupported,
                            "test.gltf: /extensionsRequired/0: required extension 'EXT_fancy' "
                            "is not supported"));
}

// KHR_mesh_quantization says a file using it must require it (the Khronos validator's
// NON_REQUIRED_EXTENSION). Using none of its types, the file loads as glTF alone, with a warning
// that names the fix; requiring it, without one.
TEST(GltfImport, MeshQuantizationUsedButNotRequiredIsWarned) {
    GltfBuilder b = base();
    b.doc["extensionsUsed"].push_back("KHR_mesh_quantization");
    std::vector<std::string> warnings;
    Scene scene = load(b, &warnings);
    EXPECT_EQ(primitiveGeometry(scene, "test/Root").positions.size(), 3u);
    EXPECT_EQ(warnings,
              std::vector<std::string>{
                  "test.gltf: /extensionsUsed/1: extension 'KHR_mesh_quantization' is not in "
                  "extensionsRequired, where a file that uses it must list it (it is not "
                  "optional); read as glTF alone, without the attribute types it adds: add it to "
                  "extensionsRequired, or remove it from extensionsUsed"});
    b.doc["extensionsRequired"] = {"KHR_mesh_quantization"};
    warnings.clear();
    load(b, &warnings);
    EXPECT_EQ(warnings, std::vector<std::string>{});
}

TEST(GltfImport, FailedImportIntoLeavesTheSceneUntouched) {
    const TempFolder dir;
    GltfBuilder b;
    b.addRoot(b.addNode({{"name", "A"}, {"mesh", b.addTriangleMesh()}}));
    b.addRoot(b.addNode({{"name", "B"}, {"mesh", 7}}));
    { std::ofstream(dir / "bad.gltf") << b.gltf(); }
    Scene scene;
    const Transform holder = scene.create("Holder");
    EXPECT_TRUE(throwsError(
        [&] { importGltfInto(scene, holder, dir / "bad.gltf"); }, ErrorCode::ParseError,
        (dir / "bad.gltf").string() + ": /nodes/1/mesh: mesh 7 does not exist (there are 1)"));
    EXPECT_EQ(scene.transforms().size(), 1u);
    EXPECT_EQ(scene.meshes().size(), 0u);
    b.doc["nodes"][1].erase("mesh");
    { std::ofstream(dir / "good.gltf") << b.gltf(); }
    importGltfInto(scene, holder, dir / "good.gltf");
    EXPECT_TRUE(scene.find("Holder/A"));
    EXPECT_EQ(scene.meshes().size(), 1u);
}

TEST(GltfImport, ExternalFilesInsideTheFolder) {
    const TempFolder dir;
    std::filesystem::create_directories(dir / "sub");
    GltfBuilder b;
    b.addRoot(b.addNode({{"name", "T"}, {"mesh", b.addTriangleMesh()}}));
    {
        std::ofstream bin(dir / "sub" / "data.bin", std::ios::binary);
        bin.write(reinterpret_cast<const char*>(b.bin.data()), std::streamsize(b.bin.size()));
    }
    b.doc["buffers"] = {{{"byteLength", b.bin.size()}, {"uri", "sub/data.bin"}}};
    { std::ofstream(dir / "ext.gltf") << b.gltf(); }
    Scene scene = importGltf(dir / "ext.gltf");
    EXPECT_EQ(primitiveGeometry(scene, "ext/T").positions[1], glm::vec3(1, 0, 0));
    // The same text from memory has no folder to read from.
    const std::string text = b.gltf();
    EXPECT_EQ(loadError(text),
              "test.gltf: /buffers/0/uri: 'sub/data.bin': external files "
              "cannot be loaded from memory");
}

// glTF lets a buffer's file be longer than its byteLength (the Khronos sample SimpleMaterial's
// triangle.bin is 80 bytes for a byteLength of 44), and only those bytes are the buffer; tinygltf
// wants exactly byteLength bytes. A shorter file is refused, and so are two URIs of one file that
// read different lengths of it (tinygltf asks for a file by its name alone).
TEST(GltfImport, ABuffersFileMayBeLongerThanItsByteLength) {
    const TempFolder dir;
    GltfBuilder b;
    b.addRoot(b.addNode({{"name", "T"}, {"mesh", b.addTriangleMesh()}}));
    std::vector<std::uint8_t> longer = b.bin;
    longer.resize(b.bin.size() + 36, 0xFF);
    std::ofstream(dir / "data.bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(longer.data()), std::streamsize(longer.size()));
    const auto import = [&](const json& buffers) {
        b.doc["buffers"] = buffers;
        { std::ofstream(dir / "long.gltf") << b.gltf(); }
        return importGltf(dir / "long.gltf");
    };
    const json buffer = {{"byteLength", b.bin.size()}, {"uri", "data.bin"}};
    Scene scene = import(json::array({buffer}));
    EXPECT_EQ(primitiveGeometry(scene, "long/T").positions[1], glm::vec3(1, 0, 0));
    const std::string file = (dir / "long.gltf").string();
    EXPECT_TRUE(throwsError(
        [&] {
            import({buffer, { {"byteLength", 40}, { "uri", "data.bin" } }});
        },
        ErrorCode::ParseError,
        file + ": /buffers/1/uri: 'data.bin': another URI names the same file "
               "and reads 36 bytes of it, this one 40 (its byteLength); "
               "tinygltf reads a file by its name alone, so give the buffers "
               "the same byteLength"));
    EXPECT_TRUE(throwsError(
        [&] {
            import({{ {"byteLength", 73}, { "uri", "data.bin" } }});
        },
        ErrorCode::ParseError,
        file + ": /buffers/0/byteLength: byteLength 73 is more than the 72 "
               "bytes of 'data.bin'"));
    EXPECT_TRUE(throwsError(
        [&] {
            import({{ {"byteLength", 0}, { "uri", "data.bin" } }});
        },
        ErrorCode::ParseError, file + ": /buffers/0/byteLength: byteLength must be at least 1"));
}

// glTF URIs are RFC 3986: "a%20b.bin" names "a b.bin", and "a+b.bin" names "a+b.bin" (tinygltf
// alone would read that as "a b.bin", and look in the current folder too).
TEST(GltfImport, PercentEncodedUrisNameTheDecodedFile) {
    const TempFolder dir;
    GltfBuilder b;
    b.addRoot(b.addNode({{"name", "T"}, {"mesh", b.addTriangleMesh()}}));
    const auto write = [&](const std::string& name, std::vector<std::uint8_t> bytes) {
        std::ofstream out(dir / name, std::ios::binary);
        out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    };
    std::vector<std::uint8_t> decoy = b.bin;
    decoy[4] = 0x7F;  // another x for vertex 0: read the wrong file and the test sees it
    write("with space.bin", b.bin);
    write("a+b.bin", b.bin);
    write("a b.bin", decoy);
    for (const std::string uri : {"with%20space.bin", "a+b.bin", "a%2Bb.bin"}) {
        b.doc["buffers"] = {{{"byteLength", b.bin.size()}, {"uri", uri}}};
        { std::ofstream(dir / "enc.gltf") << b.gltf(); }
        Scene scene = importGltf(dir / "enc.gltf");
        EXPECT_EQ(primitiveGeometry(scene, "enc/T").positions[0], glm::vec3(0, 0, 0)) << uri;
    }
    b.doc["buffers"] = {{{"byteLength", b.bin.size()}, {"uri", "a%20b.bin"}}};
    { std::ofstream(dir / "enc.gltf") << b.gltf(); }
    Scene scene = importGltf(dir / "enc.gltf");
    EXPECT_NE(primitiveGeometry(scene, "enc/T").positions[0], glm::vec3(0, 0, 0)) << "the decoy";
}

// tinygltf hands over a data URI's decoded bytes without keeping the uri: the image must still
// count as given, and its pixels arrive.
TEST(GltfImport, ImageFromDataUri) {
    GltfBuilder b;
    const std::vector<std::uint8_t> png = encodePng(makeImage(2, 2, {200, 100, 50, 255}));
    b.doc["images"] = {{{"uri", "data:image/png;base64," + base64(png.data(), png.size())}}};
    b.doc["textures"] = {{{"source", 0}}};
    b.doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
    const int mesh = b.addTriangleMesh();
    b.doc["meshes"][mesh]["primitives"][0]["material"] = 0;
    b.addRoot(b.addNode({{"name", "M"}, {"mesh", mesh}}));
    Scene scene = load(b);
    const Material& m =
        *scene.meshes().find(scene.find("test/M").handle())->asset->primitives[0].material;
    ASSERT_TRUE(m.baseColorTexture);
    EXPECT_EQ(m.baseColorTexture.texture->image->pixel(1, 1), (Rgba8{200, 100, 50, 255}));
}

}  // namespace
}  // namespace sg::test
