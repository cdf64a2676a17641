// The glTF writer (sg/io/gltf_export.hpp) without a bake: the container, the JSON structure
// glTF requires (accessor counts and bounds, buffer lengths, unit quaternions), what each kind
// of component becomes, determinism, and its errors. The files are read back by hand
// (gltf_file.hpp), not with the engine's importer, so a bug shared by both cannot hide here.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "gltf_export/gltf_file.hpp"
#include "sg/geometry/builtin_mesh.hpp"
#include "sg/io/gltf_export.hpp"
#include "sg/io/gltf_import.hpp"
#include "sg/io/image.hpp"
#include "sg/io/scene_file.hpp"
#include "sg/math/srgb.hpp"
#include "support/expect_error.hpp"
#include "support/folder_entries.hpp"
#include "support/temp_folder.hpp"

namespace sg {
namespace {

using nlohmann::json;
using test::GltfFile;
using test::parseGltfBytes;

constexpr const char* kScene = R"({
  "format": "sg-scene", "version": 1,
  "nodes": [
    {"name": "Main Camera", "position": [0, 1, 10], "camera": {"fov": 60, "near": 0.5, "far": 200}},
    {"name": "Sun", "rotation": {"euler": [-50, 30, 0]}, "light": {"color": [1, 0.5, 0.25], "intensity": 2}},
    {"name": "Car", "position": [1, 2, 3], "rotation": {"euler": [10, 20, 30]},
     "children": [
       {"name": "Body", "scale": [3, 1, 2], "mesh": {"shape": "cube", "color": "red"}},
       {"name": "Roof", "position": [0, 1, 0], "mesh": {"shape": "cube", "color": "red"}},
       {"name": "Wheel", "position": [-1, -0.5, -1], "rotation": {"euler": [0, 0, 90]},
        "mesh": {"shape": "cylinder", "color": [0.15, 0.15, 0.15]}},
       {"name": "Sign", "mesh": {"shape": "cube", "color": "blue", "doubleSided": true}}
     ]}
  ]
})";

Scene loadText(const char* text) {
    return parseSceneFile(text, "test.json", BehaviourRegistry::withBuiltins());
}

GltfFile glbOf(const Scene& scene, const GltfExportOptions& options = {}) {
    return parseGltfBytes(encodeGltf(scene, GltfContainer::Binary, options));
}

const json& nodeNamed(const GltfFile& file, const std::string& name) {
    for (const json& node : file.json.at("nodes")) {
        if (node.value("name", "") == name)
            return node;
    }
    ADD_FAILURE() << "no node " << name;
    static const json none = json::object();
    return none;
}

TEST(GltfWriter, GlbContainerHasJsonThenBinChunkAndOneBuffer) {
    const Scene scene = loadText(kScene);
    const std::vector<std::uint8_t> bytes = encodeGltf(scene, GltfContainer::Binary);
    const GltfFile file = parseGltfBytes(bytes);
    EXPECT_EQ(file.json.at("asset").at("version"), "2.0");
    ASSERT_EQ(file.json.at("buffers").size(), 1u);
    const json& buffer = file.json["buffers"][0];
    EXPECT_FALSE(buffer.contains("uri")) << "a GLB buffer lives in the BIN chunk";
    // glTF allows the chunk to be up to 3 bytes longer than the buffer (padding).
    EXPECT_LE(buffer.at("byteLength").get<std::size_t>(), file.bin.size());
    EXPECT_GE(buffer.at("byteLength").get<std::size_t>() + 3, file.bin.size());
}

TEST(GltfWriter, EveryAccessorFitsItsViewAndEveryViewItsBuffer) {
    const GltfFile file = glbOf(loadText(kScene));
    const std::size_t bufferLength = file.json["buffers"][0]["byteLength"];
    for (const json& view : file.json.at("bufferViews")) {
        const std::size_t offset = view.at("byteOffset"), length = view.at("byteLength");
        EXPECT_EQ(offset % 4, 0u);
        EXPECT_LE(offset + length, bufferLength);
    }
    const auto componentSize = [](int type) { return type == 5123 ? 2u : 4u; };
    const auto components = [](const std::string& type) {
        return type == "SCALAR" ? 1u
               : type == "VEC2" ? 2u
               : type == "VEC3" ? 3u
               : type == "VEC4" ? 4u
                                : 16u;
    };
    for (const json& accessor : file.json.at("accessors")) {
        const json& view = file.json["bufferViews"][accessor.at("bufferView").get<int>()];
        const std::size_t bytes = accessor.at("count").get<std::size_t>() *
                                  components(accessor.at("type")) *
                                  componentSize(accessor.at("componentType"));
        EXPECT_EQ(view.at("byteLength").get<std::size_t>(), bytes) << accessor.dump();
    }
}

TEST(GltfWriter, BuiltinShapesKeepTheirGeometryWithPositionBounds) {
    const GltfFile file = glbOf(loadText(kScene));
    const MeshData cube = makeBuiltinMesh(BuiltinMesh::Cube);
    const json& body = nodeNamed(file, "Body");
    const json& mesh = file.json["meshes"][body.at("mesh").get<int>()];
    EXPECT_EQ(mesh.at("name"), "cube");
    ASSERT_EQ(mesh.at("primitives").size(), 1u);
    const json& primitive = mesh["primitives"][0];
    EXPECT_FALSE(primitive.contains("mode")) << "triangles is glTF's default mode";
    const json& attributes = primitive.at("attributes");
    const json& position = file.json["accessors"][attributes.at("POSITION").get<int>()];
    EXPECT_EQ(position.at("count"), cube.positions.size());
    EXPECT_EQ(position.at("type"), "VEC3");
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const glm::vec3& p : cube.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(position.at("min")[c].get<float>(), lo[c]);
        EXPECT_EQ(position.at("max")[c].get<float>(), hi[c]);
    }
    const std::vector<float> values = test::readFloats(file, attributes.at("POSITION"));
    ASSERT_EQ(values.size(), cube.positions.size() * 3);
    EXPECT_EQ(values[3], cube.positions[1].x);
    EXPECT_EQ(file.json["accessors"][attributes.at("NORMAL").get<int>()].at("count"),
              cube.normals.size());
    const json& indices = file.json["accessors"][primitive.at("indices").get<int>()];
    EXPECT_EQ(indices.at("count"), cube.indices.size());
    EXPECT_EQ(indices.at("componentType"), 5123) << "a small mesh gets 16-bit indices";
}

TEST(GltfWriter, ShapesAreSharedPerShapeAndColourGeometryPerShape) {
    const GltfFile file = glbOf(loadText(kScene));
    const json& body = nodeNamed(file, "Body");
    const json& roof = nodeNamed(file, "Roof");
    const json& sign = nodeNamed(file, "Sign");
    EXPECT_EQ(body.at("mesh"), roof.at("mesh")) << "same shape and colour: one mesh";
    EXPECT_NE(body.at("mesh"), sign.at("mesh"));
    const json& red = file.json["meshes"][body["mesh"].get<int>()]["primitives"][0];
    const json& blue = file.json["meshes"][sign["mesh"].get<int>()]["primitives"][0];
    EXPECT_EQ(red.at("attributes"), blue.at("attributes")) << "one copy of the cube's vertices";
    EXPECT_EQ(file.json.at("meshes").size(), 3u);  // red cube, grey cylinder, blue cube

    const json& redMaterial = file.json["materials"][red.at("material").get<int>()];
    const json& factor = redMaterial.at("pbrMetallicRoughness").at("baseColorFactor");
    EXPECT_EQ(factor, json::array({1.0, 0.0, 0.0, 1.0}));
    EXPECT_FALSE(redMaterial.contains("doubleSided"));
    const json& blueMaterial = file.json["materials"][blue.at("material").get<int>()];
    EXPECT_TRUE(blueMaterial.at("doubleSided").get<bool>());
    const json& wheel = nodeNamed(file, "Wheel");
    const json& grey =
        file.json["materials"]
                 [file.json["meshes"][wheel["mesh"].get<int>()]["primitives"][0]["material"]
                      .get<int>()];
    EXPECT_FLOAT_EQ(grey["pbrMetallicRoughness"]["baseColorFactor"][0].get<float>(),
                    srgbToLinear(0.15f))
        << "scene colours are sRGB, glTF factors linear";
}

TEST(GltfWriter, NodesCarryNamesHierarchyAndLocalTrsWithUnitQuaternions) {
    Scene scene = loadText(kScene);
    const GltfFile file = glbOf(scene);
    const json& nodes = file.json.at("nodes");
    ASSERT_EQ(nodes.size(), scene.transforms().size());
    const json& roots = file.json.at("scenes").at(file.json.at("scene").get<int>()).at("nodes");
    ASSERT_EQ(roots.size(), 3u);
    EXPECT_EQ(nodes[roots[2].get<int>()].at("name"), "Car");
    const json& car = nodeNamed(file, "Car");
    ASSERT_EQ(car.at("children").size(), 4u);
    EXPECT_EQ(nodes[car["children"][0].get<int>()].at("name"), "Body");
    EXPECT_EQ(nodes[car["children"][3].get<int>()].at("name"), "Sign");
    EXPECT_EQ(car.at("translation"), json::array({1.0, 2.0, 3.0}));
    const glm::quat r = scene.find("Car").localRotation();
    for (int c = 0; c < 4; ++c)
        EXPECT_EQ(car.at("rotation")[c].get<float>(), r[c]) << "x, y, z, w order";
    EXPECT_EQ(nodeNamed(file, "Body").at("scale"), json::array({3.0, 1.0, 2.0}));
    EXPECT_FALSE(nodeNamed(file, "Body").contains("rotation")) << "identity is left out";
    for (const json& node : nodes) {
        if (!node.contains("rotation"))
            continue;
        double norm = 0.0;
        for (const json& c : node["rotation"])
            norm += c.get<double>() * c.get<double>();
        EXPECT_NEAR(std::sqrt(norm), 1.0, 1e-6) << node.dump();
    }
}

TEST(GltfWriter, CamerasAndLightsAreGltfs) {
    Scene scene = loadText(kScene);
    Transform ortho = scene.create("Ortho");
    CameraComponent camera;
    camera.projection = CameraComponent::Projection::Orthographic;
    camera.orthoHalfHeight = 4.0f;
    camera.aspect = 2.0f;
    scene.cameras().set(ortho.handle(), camera);
    Transform spot = scene.create("Spot");
    PunctualLightComponent light;
    light.type = PunctualLightComponent::Type::Spot;
    light.color = {0.5f, 0.25f, 1.0f};
    light.range = 12.0f;
    scene.punctualLights().set(spot.handle(), light);

    Transform endless = scene.create("Endless");
    CameraComponent infinite;
    infinite.farPlane = std::numeric_limits<float>::infinity();
    scene.cameras().set(endless.handle(), infinite);

    const GltfFile file = glbOf(scene);
    const json& cameras = file.json.at("cameras");
    const json& e = cameras[nodeNamed(file, "Endless").at("camera").get<int>()];
    EXPECT_FALSE(e["perspective"].contains("zfar")) << "glTF's infinite perspective";
    EXPECT_EQ(e["perspective"]["znear"].get<float>(), CameraComponent{}.nearPlane);
    const json& main = cameras[nodeNamed(file, "Main Camera").at("camera").get<int>()];
    EXPECT_EQ(main.at("type"), "perspective");
    EXPECT_FLOAT_EQ(main["perspective"]["yfov"].get<float>(), glm::radians(60.0f));
    EXPECT_EQ(main["perspective"]["znear"], 0.5);
    EXPECT_EQ(main["perspective"]["zfar"], 200.0);
    EXPECT_FALSE(main["perspective"].contains("aspectRatio")) << "aspect 0: the viewer's";
    const json& o = cameras[nodeNamed(file, "Ortho").at("camera").get<int>()];
    EXPECT_EQ(o.at("type"), "orthographic");
    EXPECT_EQ(o["orthographic"]["ymag"], 4.0);
    EXPECT_EQ(o["orthographic"]["xmag"], 8.0);

    EXPECT_EQ(file.json.at("extensionsUsed"), json::array({"KHR_lights_punctual"}));
    const json& lights = file.json.at("extensions").at("KHR_lights_punctual").at("lights");
    const json& sun =
        lights[nodeNamed(file, "Sun")["extensions"]["KHR_lights_punctual"]["light"].get<int>()];
    EXPECT_EQ(sun.at("type"), "directional");
    EXPECT_EQ(sun.at("intensity"), 2.0);
    EXPECT_FLOAT_EQ(sun["color"][1].get<float>(), srgbToLinear(0.5f));
    const json& s =
        lights[nodeNamed(file, "Spot")["extensions"]["KHR_lights_punctual"]["light"].get<int>()];
    EXPECT_EQ(s.at("type"), "spot");
    EXPECT_EQ(s.at("color"), json::array({0.5, 0.25, 1.0}))
        << "punctual colours are linear already";
    EXPECT_EQ(s.at("range"), 12.0);
    EXPECT_FLOAT_EQ(s["spot"]["outerConeAngle"].get<float>(), glm::radians(45.0f));
}

// A mesh of our own: every attribute, a textured material, and enough vertices for u32 indices.
std::shared_ptr<const Mesh> bigTexturedMesh() {
    MeshData data;
    const std::size_t n = 70000;
    for (std::size_t i = 0; i < n; ++i) {
        const float x = float(i % 300), y = float(i / 300);
        data.positions.push_back({x, y, 0.0f});
        data.normals.push_back({0.0f, 0.0f, 1.0f});
        data.texcoords0.push_back({x / 300.0f, y / 300.0f});
        data.colors.push_back({1.0f, 0.5f, 0.25f, 1.0f});
    }
    for (std::uint32_t i = 0; i + 2 < n; i += 3)
        data.indices.insert(data.indices.end(), {i, i + 1, i + 2});
    auto image = std::make_shared<Image>(makeImage(2, 2, {10, 20, 30, 255}));
    image->setPixel(1, 0, {200, 100, 50, 128});
    auto texture = std::make_shared<Texture>();
    texture->image = image;
    texture->sampler.magFilter = TextureFilter::Nearest;
    texture->sampler.wrapS = TextureWrap::ClampToEdge;
    auto material = std::make_shared<Material>();
    material->name = "Painted";
    material->baseColorFactor = {0.5f, 0.5f, 0.5f, 1.0f};
    material->baseColorTexture.texture = texture;
    material->alphaMode = AlphaMode::Mask;
    material->alphaCutoff = 0.25f;
    auto mesh = std::make_shared<Mesh>();
    mesh->name = "Sheet";
    mesh->primitives.push_back({std::move(data), material});
    return mesh;
}

TEST(GltfWriter, AssetMeshesKeepAttributesMaterialsAndTextures) {
    Scene scene;
    MeshComponent component;
    component.asset = bigTexturedMesh();
    scene.meshes().set(scene.create("A").handle(), component);
    scene.meshes().set(scene.create("B").handle(), component);  // shares the mesh
    const GltfFile file = glbOf(scene);
    ASSERT_EQ(file.json.at("meshes").size(), 1u);
    const json& primitive = file.json["meshes"][0]["primitives"][0];
    EXPECT_EQ(file.json["meshes"][0]["name"], "Sheet");
    for (const char* attribute : {"POSITION", "NORMAL", "TEXCOORD_0", "COLOR_0"})
        EXPECT_EQ(file.json["accessors"][primitive["attributes"][attribute].get<int>()]["count"],
                  70000);
    EXPECT_EQ(file.json["accessors"][primitive["indices"].get<int>()]["componentType"], 5125)
        << "70000 vertices need 32-bit indices";

    const json& material = file.json["materials"][primitive["material"].get<int>()];
    EXPECT_EQ(material["name"], "Painted");
    EXPECT_EQ(material["alphaMode"], "MASK");
    EXPECT_EQ(material["alphaCutoff"], 0.25);
    const json& texture =
        file.json["textures"]
                 [material["pbrMetallicRoughness"]["baseColorTexture"]["index"].get<int>()];
    const json& sampler = file.json["samplers"][texture["sampler"].get<int>()];
    EXPECT_EQ(sampler["magFilter"], 9728);
    EXPECT_EQ(sampler["minFilter"], 9987);
    EXPECT_EQ(sampler["wrapS"], 33071);
    EXPECT_EQ(sampler["wrapT"], 10497);
    const json& image = file.json["images"][texture["source"].get<int>()];
    EXPECT_EQ(image["mimeType"], "image/png");
    const json& view = file.json["bufferViews"][image["bufferView"].get<int>()];
    const std::size_t offset = view["byteOffset"], length = view["byteLength"];
    const Image decoded =
        decodePng(std::span<const std::uint8_t>(file.bin.data() + offset, length));
    EXPECT_EQ(decoded.pixels,
              component.asset->primitives[0].material->baseColorTexture.texture->image->pixels);
}

TEST(GltfWriter, SkinsAndMorphTargetsKeepTheirCounts) {
    Scene scene;
    Transform skinned = scene.create("Skinned");
    Transform hip = scene.create("Hip");
    Transform knee = scene.create("Knee", hip);
    MeshData data = makeBuiltinMesh(BuiltinMesh::Quad);
    data.joints.assign(data.vertexCount(), glm::u16vec4(0, 1, 0, 0));
    data.weights.assign(data.vertexCount(), glm::vec4(0.75f, 0.25f, 0.0f, 0.0f));
    data.morphTargets.push_back(
        {std::vector<glm::vec3>(data.vertexCount(), glm::vec3(0, 1, 0)), {}, {}});
    data.morphTargets.push_back({});  // moves nothing: still needs one attribute in glTF
    auto mesh = std::make_shared<Mesh>();
    mesh->primitives.push_back({std::move(data), nullptr});
    mesh->defaultWeights = {0.5f, 0.0f};
    MeshComponent component;
    component.asset = mesh;
    component.morphWeights = {0.25f, 1.0f};
    scene.meshes().set(skinned.handle(), component);
    scene.skins().set(skinned.handle(),
                      {{hip.handle(), knee.handle()}, {glm::mat4(1.0f), glm::mat4(2.0f)}});

    const GltfFile file = glbOf(scene);
    const json& node = nodeNamed(file, "Skinned");
    EXPECT_EQ(node.at("weights"), json::array({0.25, 1.0}));
    const json& skin = file.json.at("skins").at(node.at("skin").get<int>());
    EXPECT_EQ(skin.at("joints"), json::array({1, 2}));
    const json& matrices = file.json["accessors"][skin.at("inverseBindMatrices").get<int>()];
    EXPECT_EQ(matrices.at("type"), "MAT4");
    EXPECT_EQ(matrices.at("count"), 2);
    EXPECT_EQ(test::readFloats(file, skin["inverseBindMatrices"])[16], 2.0f);
    const json& gltfMesh = file.json["meshes"][node.at("mesh").get<int>()];
    EXPECT_EQ(gltfMesh.at("weights"), json::array({0.5, 0.0}));
    const json& primitive = gltfMesh["primitives"][0];
    const json& joints = file.json["accessors"][primitive["attributes"]["JOINTS_0"].get<int>()];
    EXPECT_EQ(joints.at("componentType"), 5123);
    EXPECT_EQ(joints.at("type"), "VEC4");
    ASSERT_EQ(primitive.at("targets").size(), 2u);
    for (const json& target : primitive["targets"]) {
        const json& position = file.json["accessors"][target.at("POSITION").get<int>()];
        EXPECT_EQ(position.at("count"), 4);
        EXPECT_TRUE(position.contains("min")) << "glTF requires bounds on morph POSITION";
    }
}

TEST(GltfWriter, SameSceneGivesSameBytesInBothContainers) {
    const Scene a = loadText(kScene);
    const Scene b = loadText(kScene);
    EXPECT_EQ(encodeGltf(a, GltfContainer::Binary), encodeGltf(b, GltfContainer::Binary));
    EXPECT_EQ(encodeGltf(a, GltfContainer::Json), encodeGltf(b, GltfContainer::Json));
    EXPECT_EQ(encodeGltf(a, GltfContainer::Binary), encodeGltf(a, GltfContainer::Binary));
}

TEST(GltfWriter, GltfTextEmbedsTheSameBufferAsADataUri) {
    const Scene scene = loadText(kScene);
    const GltfFile text = parseGltfBytes(encodeGltf(scene, GltfContainer::Json));
    const GltfFile binary = glbOf(scene);
    ASSERT_FALSE(text.bin.empty());
    EXPECT_EQ(text.bin.size(), text.json["buffers"][0]["byteLength"].get<std::size_t>());
    EXPECT_EQ(text.bin,
              std::vector<std::uint8_t>(binary.bin.begin(),
                                        binary.bin.begin() + std::ptrdiff_t(text.bin.size())));
    json withoutBuffers = text.json;
    withoutBuffers.erase("buffers");
    json binaryWithout = binary.json;
    binaryWithout.erase("buffers");
    EXPECT_EQ(withoutBuffers, binaryWithout);
}

TEST(GltfWriter, EmptySceneHasNoBuffer) {
    Scene scene;
    scene.create("Lonely");
    const GltfFile file = glbOf(scene);
    EXPECT_FALSE(file.json.contains("buffers"));
    EXPECT_TRUE(file.bin.empty());
    EXPECT_EQ(file.json["nodes"][0]["name"], "Lonely");
}

TEST(GltfWriter, RefusesWhatGltfCannotHold) {
    Scene scene;
    MeshComponent broken;
    auto mesh = std::make_shared<Mesh>();
    mesh->name = "Broken";
    MeshData data = makeBuiltinMesh(BuiltinMesh::Quad);
    data.normals.pop_back();
    mesh->primitives.push_back({data, nullptr});
    broken.asset = mesh;
    scene.meshes().set(scene.create("N").handle(), broken);
    EXPECT_TRUE(test::throwsError(
        [&] { encodeGltf(scene, GltfContainer::Binary); }, ErrorCode::InvalidArgument,
        "encodeGltf(): mesh 'Broken' (on node 'N') primitive 0: normals: 3 values for 4 vertices"));

    // MeshPrimitive's constructor refuses a null geometry, but the member can still be cleared.
    Scene hollow;
    auto hollowMesh = std::make_shared<Mesh>();
    hollowMesh->name = "Hollow";
    hollowMesh->primitives.push_back({makeBuiltinMesh(BuiltinMesh::Quad), nullptr});
    hollowMesh->primitives.push_back({makeBuiltinMesh(BuiltinMesh::Quad), nullptr});
    hollowMesh->primitives[1].geometry = nullptr;
    MeshComponent hollowComponent;
    hollowComponent.asset = hollowMesh;
    hollow.meshes().set(hollow.create("H").handle(), hollowComponent);
    EXPECT_TRUE(test::throwsError(
        [&] { encodeGltf(hollow, GltfContainer::Binary); }, ErrorCode::InvalidArgument,
        "encodeGltf(): mesh 'Hollow' (on node 'H'): primitive 1 has no geometry"));

    Scene nan;
    auto nanMesh = std::make_shared<Mesh>();
    nanMesh->name = "Nan";
    MeshData nanData = makeBuiltinMesh(BuiltinMesh::Quad);
    nanData.positions[0].x = std::numeric_limits<float>::quiet_NaN();
    nanMesh->primitives.push_back({nanData, nullptr});
    MeshComponent nanComponent;
    nanComponent.asset = nanMesh;
    nan.meshes().set(nan.create("M").handle(), nanComponent);
    EXPECT_TRUE(test::throwsError([&] { encodeGltf(nan, GltfContainer::Binary); },
                                  ErrorCode::NonFinite,
                                  "encodeGltf(): mesh 'Nan' (on node 'M') primitive 0: POSITION "
                                  "has a NaN or infinite value"));

    // glTF does not allow a morph target an attribute the primitive lacks.
    Scene morphed;
    auto morphedMesh = std::make_shared<Mesh>();
    morphedMesh->name = "Morphed";
    MeshData morphedData = makeBuiltinMesh(BuiltinMesh::Quad);
    ASSERT_TRUE(morphedData.tangents.empty());
    morphedData.morphTargets.push_back(
        {{}, {}, std::vector<glm::vec3>(morphedData.vertexCount(), glm::vec3(0, 1, 0))});
    morphedMesh->primitives.push_back({morphedData, nullptr});
    MeshComponent morphedComponent;
    morphedComponent.asset = morphedMesh;
    morphed.meshes().set(morphed.create("M").handle(), morphedComponent);
    EXPECT_TRUE(test::throwsError([&] { encodeGltf(morphed, GltfContainer::Binary); },
                                  ErrorCode::InvalidArgument,
                                  "encodeGltf(): mesh 'Morphed' (on node 'M') primitive 0 morph "
                                  "target 0: tangents, but the primitive has none for them to "
                                  "displace (glTF allows a morph target only the primitive's "
                                  "attributes)"));

    Scene bright;
    bright.lights().set(bright.create("Sun").handle(), {{1.5f, 1.0f, 1.0f}, 1.0f});
    EXPECT_TRUE(test::throwsError([&] { encodeGltf(bright, GltfContainer::Binary); },
                                  ErrorCode::InvalidArgument,
                                  "encodeGltf(): node 'Sun': light's colour (sRGB) 1.5 is outside "
                                  "glTF's range (0 to 1)"));

    Scene both;
    Transform node = both.create("Lamp");
    both.lights().set(node.handle(), {});
    both.punctualLights().set(node.handle(), {});
    EXPECT_TRUE(test::throwsError([&] { encodeGltf(both, GltfContainer::Binary); },
                                  ErrorCode::InvalidArgument,
                                  "encodeGltf(): node 'Lamp': has a directional and a punctual "
                                  "light; a glTF node holds one light"));

    // Only a perspective camera can do without a far plane.
    Scene endless;
    CameraComponent ortho;
    ortho.projection = CameraComponent::Projection::Orthographic;
    ortho.farPlane = std::numeric_limits<float>::infinity();
    endless.cameras().set(endless.create("Ortho").handle(), ortho);
    EXPECT_TRUE(test::throwsError(
        [&] { encodeGltf(endless, GltfContainer::Binary); }, ErrorCode::NonFinite,
        "encodeGltf(): node 'Ortho': orthographic camera has an infinite far plane, and glTF "
        "needs a finite zfar for one (only a perspective camera may leave it out)"));

    // Numbers beyond glTF's ranges as sg's validator reads them: the file would not load.
    const struct {
        const char* name;
        void (*change)(CameraComponent&, PunctualLightComponent&);
        const char* message;
    } outOfRange[] = {
        {"narrow", [](CameraComponent& c, PunctualLightComponent&) { c.verticalFov = 1e-30f; },
         "encodeGltf(): node 'N': camera's field of view (radians) 1e-30 is outside glTF's range "
         "(1e-06 to 3.14159165)"},
        {"far", [](CameraComponent& c, PunctualLightComponent&) { c.farPlane = 3e38f; },
         "encodeGltf(): node 'N': camera's far plane 3.00000001e+38 is outside glTF's range "
         "(0.300000312 to 1e+30)"},
        {"near", [](CameraComponent& c, PunctualLightComponent&) { c.nearPlane = 1e-31f; },
         "encodeGltf(): node 'N': camera's near plane 9.9999998e-32 is outside glTF's range (1e-30 "
         "to 1e+30)"},
        {"intensity", [](CameraComponent&, PunctualLightComponent& l) { l.intensity = 3e38f; },
         "encodeGltf(): node 'N': light's intensity 3.00000001e+38 is outside glTF's range (0 to "
         "1e+30)"},
        {"colour", [](CameraComponent&, PunctualLightComponent& l) { l.color.g = 2.0f; },
         "encodeGltf(): node 'N': light's colour (linear) 2 is outside glTF's range (0 to 1)"},
        {"outer cone",
         [](CameraComponent&, PunctualLightComponent& l) {
             l.type = PunctualLightComponent::Type::Spot;
             l.outerConeAngle = 2.0f;
         },
         "encodeGltf(): node 'N': spot light's outer cone angle 2 is outside glTF's range (1e-06 "
         "to 1.57079733)"},
        {"inner cone",
         [](CameraComponent&, PunctualLightComponent& l) {
             l.type = PunctualLightComponent::Type::Spot;
             l.innerConeAngle = l.outerConeAngle = 0.5f;
         },
         "encodeGltf(): node 'N': spot light's inner cone angle 0.5 is outside glTF's range (0 to "
         "0.4999995)"},
    };
    for (const auto& row : outOfRange) {
        Scene out;
        const Transform n = out.create("N");
        CameraComponent camera;
        PunctualLightComponent light;
        row.change(camera, light);
        out.cameras().set(n.handle(), camera);
        out.punctualLights().set(n.handle(), light);
        EXPECT_TRUE(test::throwsError([&] { encodeGltf(out, GltfContainer::Binary); },
                                      ErrorCode::InvalidArgument, row.message))
            << row.name;
    }
}

// The importer reads at most kMaxGltfNodeDepth levels, so the writer writes no deeper file: a
// 256-level model imported as a scene sits under its file's name, at 257.
TEST(GltfWriter, RefusesDepthsTheImporterWouldRefuse) {
    Scene scene;
    Transform last;
    for (std::size_t level = 0; level < kMaxGltfNodeDepth; ++level)
        last = scene.create("L", last);
    const std::vector<std::uint8_t> bytes = encodeGltf(scene, GltfContainer::Binary);
    EXPECT_EQ(importGltfFromMemory(bytes, "deep.glb").transforms().size(), kMaxGltfNodeDepth + 1);
    scene.create("L", last);
    std::string path = "L";
    for (std::size_t level = 0; level < kMaxGltfNodeDepth; ++level)
        path += "/L";
    EXPECT_TRUE(test::throwsError([&] { encodeGltf(scene, GltfContainer::Binary); },
                                  ErrorCode::OutOfRange,
                                  "encodeGltf(): node '" + path +
                                      "': is at depth 257, deeper than the 256 levels sg reads "
                                      "from glTF"));
}

TEST(GltfWriter, ExportGltfPicksTheContainerByExtensionAndReportsFileErrors) {
    const Scene scene = loadText(kScene);
    const test::TempFolder dir;
    exportGltf(scene, dir / "sub" / "car.GLB");
    std::ifstream in(dir / "sub" / "car.GLB", std::ios::binary);
    const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), {}};
    EXPECT_EQ(bytes, encodeGltf(scene, GltfContainer::Binary));
    EXPECT_EQ(test::folderEntries(dir / "sub"), std::vector<std::string>{"car.GLB"});

    EXPECT_TRUE(test::throwsError([&] { exportGltf(scene, dir / "car.obj"); },
                                  ErrorCode::Unsupported,
                                  "exportGltf(): '" + (dir / "car.obj").string() +
                                      "': unknown extension '.obj' (expected .gltf or .glb)"));
    EXPECT_TRUE(test::throwsError([&] { exportGltf(scene, "/proc/no/such/car.gltf"); },
                                  ErrorCode::IoError,
                                  "exportGltf(): '/proc/no/such/car.gltf': cannot create the "
                                  "folder '/proc/no/such': No such file or directory"));
}

}  // namespace
}  // namespace sg
