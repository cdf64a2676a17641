// Golden images of glTF content: scenes built in code with Mesh assets and their materials
// (PBR spheres, alpha modes and textures, skinning, morphs, points and lines) and one .gltf file
// written by the import tests' GltfBuilder and loaded through loadScene(), with an animation
// run to a set time. They pin the path from Scene to pixels (flattenScene, the PBR pass) and,
// for the file, from glTF JSON to pixels. Comparison and update as golden_compare.hpp says.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <numbers>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

#include <glm/gtc/matrix_transform.hpp>

#include "gltf_builder.hpp"
#include "golden_compare.hpp"
#include "render/headless.hpp"
#include "render/pbr_scenes.hpp"
#include "sg/geometry/builtin_mesh.hpp"
#include "sg/io/scene_loader.hpp"
#include "sg/math/angle.hpp"
#include "sg/math/look_rotation.hpp"
#include "sg/render/scene_frame.hpp"
#include "sg/scene/simulation.hpp"

namespace {

namespace fs = std::filesystem;
using sg::Scene;
using sg::Transform;

constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr float kPi = std::numbers::pi_v<float>;

void addMesh(Scene& scene, const Transform& node, std::shared_ptr<const sg::Mesh> mesh) {
    sg::MeshComponent component;
    component.asset = std::move(mesh);
    scene.meshes().set(node.handle(), component);
}

Transform addCamera(Scene& scene, const glm::vec3& position, const glm::vec3& target,
                    sg::CameraComponent lens = {}) {
    Transform camera = scene.create("Camera");
    camera.setLocalPositionAndRotation(position,
                                       sg::cameraLookRotation(glm::normalize(target - position)));
    scene.cameras().set(camera.handle(), lens);
    return camera;
}

// A light travels along its node's -Z, as a camera looks: the same turn aims both.
Transform aimed(Scene& scene, const char* name, const glm::vec3& position,
                const glm::vec3& direction) {
    Transform node = scene.create(name);
    node.setLocalPositionAndRotation(position, sg::cameraLookRotation(glm::normalize(direction)));
    return node;
}

// 4 x 3 spheres: metallic 0, 0.5, 1 from the top row down, roughness 0.15 to 1 left to right,
// under a directional sun (3 lux), a warm point light and a blue-grey sky.
Scene sphereGrid() {
    Scene scene;
    scene.background = {0.05f, 0.05f, 0.08f};
    scene.ambient = {0.45f, 0.5f, 0.6f};
    sg::CameraComponent lens;
    lens.verticalFov = sg::radians(40.0f);
    addCamera(scene, {0, 0, 9}, {0, 0, 0}, lens);
    Transform sun = aimed(scene, "Sun", {}, {-0.4f, -0.6f, -0.7f});
    scene.lights().set(sun.handle(), {glm::vec3(1.0f), 3.0f});
    Transform lamp = scene.create("Lamp");
    lamp.setLocalPosition({2.5f, 2.0f, 3.0f});
    sg::PunctualLightComponent point;
    point.color = {1.0f, 0.8f, 0.6f};
    point.intensity = 40.0f;
    scene.punctualLights().set(lamp.handle(), point);

    const sg::MeshData sphere = sg::makeBuiltinMesh(sg::BuiltinMesh::Sphere);
    const float roughness[] = {0.15f, 0.4f, 0.7f, 1.0f};
    const float metallic[] = {0.0f, 0.5f, 1.0f};
    for (int row = 0; row < 3; ++row) {
        for (int column = 0; column < 4; ++column) {
            Transform node = scene.create("Sphere");
            node.setLocalPosition({(column - 1.5f) * 1.25f, (1 - row) * 1.25f, 0.0f});
            node.setLocalScale(glm::vec3(1.1f));
            addMesh(scene, node,
                    sg::test::meshOf(sphere, sg::test::pbr({0.9f, 0.35f, 0.2f, 1.0f}, metallic[row],
                                                           roughness[column])));
        }
    }
    return scene;
}

std::shared_ptr<const sg::Image> checker(int size, int squares, sg::Rgba8 a, sg::Rgba8 b) {
    std::vector<sg::Rgba8> texels(std::size_t(size * size));
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x)
            texels[std::size_t(y * size + x)] =
                ((x * squares / size) + (y * squares / size)) % 2 ? a : b;
    }
    return sg::test::imageOf(size, size, texels);
}

// A disc of alpha 1 fading to 0 at the edge, for the mask cutoff.
std::shared_ptr<const sg::Image> disc(int size) {
    std::vector<sg::Rgba8> texels(std::size_t(size * size));
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const float r =
                std::hypot(x + 0.5f - size / 2.0f, y + 0.5f - size / 2.0f) / (size / 2.0f);
            texels[std::size_t(y * size + x)] = {
                255, 255, 255, std::uint8_t(std::clamp(1.0f - r, 0.0f, 1.0f) * 255)};
        }
    }
    return sg::test::imageOf(size, size, texels);
}

// Orthographic, lit by a spot only: a tiled, trilinear-filtered floor (KHR_texture_transform
// scale 3), a masked disc, two blended panes listed front first, an emissive tile, a
// vertex-coloured unlit triangle and a double-sided quad seen from behind.
Scene materials() {
    Scene scene;
    scene.ambient = {0.3f, 0.3f, 0.3f};
    sg::CameraComponent lens;
    lens.projection = sg::CameraComponent::Projection::Orthographic;
    lens.orthoHalfHeight = 2.0f;
    addCamera(scene, {0, 0, 5}, {0, 0, 0}, lens);
    Transform spot = aimed(scene, "Spot", {0.5f, 0.5f, 3.0f}, {0, 0, -1});
    sg::PunctualLightComponent cone;
    cone.type = sg::PunctualLightComponent::Type::Spot;
    cone.intensity = 12.0f;
    cone.innerConeAngle = 0.3f;
    cone.outerConeAngle = 0.7f;
    scene.punctualLights().set(spot.handle(), cone);

    const auto place = [&](const char* name, const glm::vec3& at,
                           std::shared_ptr<const sg::Mesh> m) {
        Transform node = scene.create(name);
        node.setLocalPosition(at);
        addMesh(scene, node, std::move(m));
        return node;
    };
    sg::Material floor = sg::test::pbr(glm::vec4(1), 0.0f, 0.8f);
    floor.baseColorTexture =
        sg::test::slotOf(checker(64, 8, {230, 230, 230, 255}, {90, 110, 140, 255}));
    floor.baseColorTexture.transform.scale = glm::vec2(3.0f);
    place("Floor", {0, 0, -1}, sg::test::meshOf(sg::test::quad(2.6f, 0.0f), floor));

    sg::Material mask = sg::test::pbr({0.2f, 0.8f, 0.3f, 1.0f}, 0.0f, 0.5f);
    mask.baseColorTexture = sg::test::slotOf(disc(32));
    mask.alphaMode = sg::AlphaMode::Mask;
    mask.alphaCutoff = 0.3f;
    place("Mask", {-1.7f, 1.0f, 0}, sg::test::meshOf(sg::test::quad(0.6f), mask));

    sg::Material front = sg::test::pbr({0.1f, 0.2f, 1.0f, 0.5f}, 0.0f, 0.4f);
    sg::Material back = sg::test::pbr({1.0f, 0.1f, 0.1f, 0.6f}, 0.0f, 0.4f);
    front.alphaMode = back.alphaMode = sg::AlphaMode::Blend;
    place("Front", {0.2f, 0.6f, 0.4f}, sg::test::meshOf(sg::test::quad(0.5f), front));
    place("Back", {0.6f, 0.2f, 0.2f}, sg::test::meshOf(sg::test::quad(0.5f), back));

    sg::Material glow = sg::test::pbr({0, 0, 0, 1}, 0.0f, 1.0f);
    glow.emissiveFactor = {1.0f, 0.6f, 0.1f};
    place("Glow", {1.9f, 1.1f, 0}, sg::test::meshOf(sg::test::quad(0.4f), glow));

    sg::MeshData triangle;
    triangle.positions = {{-0.6f, -0.5f, 0}, {0.6f, -0.5f, 0}, {0, 0.5f, 0}};
    triangle.normals.assign(3, glm::vec3(0, 0, 1));
    triangle.colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};
    triangle.indices = {0, 1, 2};
    place("Colours", {-1.5f, -1.1f, 0}, sg::test::meshOf(triangle, sg::test::unlit(glm::vec4(1))));

    sg::Material sheet = sg::test::unlit({1.0f, 0.9f, 0.2f, 1.0f});
    sheet.doubleSided = true;
    Transform turned =
        place("Sheet", {0.8f, -1.1f, 0}, sg::test::meshOf(sg::test::quad(0.4f), sheet));
    turned.setLocalRotation(glm::angleAxis(0.8f * kPi, glm::vec3(0, 1, 0)));
    return scene;
}

// A strip skinned to two bones, the upper one bent 60 degrees; a triangle with two morph targets
// at weights 0.5 and 0.25; a ring of points and a square of lines.
Scene skinMorphPointsLines() {
    Scene scene;
    addCamera(scene, {0, 0, 6}, {0, 0, 0});
    Transform sun = aimed(scene, "Sun", {}, {-0.3f, -0.4f, -1.0f});
    scene.lights().set(sun.handle(), {glm::vec3(1.0f), 3.0f});

    Transform rig = scene.create("Rig");
    rig.setLocalPosition({-1.2f, -1.0f, 0});
    Transform lower = scene.create("Lower", rig);
    Transform upper = scene.create("Upper", lower);
    upper.setLocalPosition({0, 1.0f, 0});
    upper.setLocalRotation(glm::angleAxis(sg::radians(60.0f), glm::vec3(0, 0, 1)));
    sg::MeshData strip;
    constexpr int kSegments = 10;
    for (int i = 0; i <= kSegments; ++i) {
        const float y = 2.0f * float(i) / kSegments;  // bind pose: 0..2 in the rig's space
        const float w = std::clamp((y - 0.7f) / 0.6f, 0.0f, 1.0f);
        for (float x : {-0.2f, 0.2f}) {
            strip.positions.emplace_back(x, y, 0.0f);
            strip.normals.emplace_back(0, 0, 1);
            strip.joints.push_back({0, 1, 0, 0});
            strip.weights.emplace_back(1.0f - w, w, 0.0f, 0.0f);
        }
        if (i < kSegments) {
            const std::uint32_t v = std::uint32_t(2 * i);
            strip.indices.insert(strip.indices.end(), {v, v + 1, v + 3, v, v + 3, v + 2});
        }
    }
    Transform skinned = scene.create("Skinned", rig);
    addMesh(scene, skinned,
            sg::test::meshOf(strip, sg::test::pbr({0.8f, 0.8f, 0.2f, 1}, 0.0f, 0.5f)));
    // The strip's vertices are given in the rig's space, where the lower bone sits at the
    // origin and the upper one 1 m up at bind time: those are the inverse bind matrices.
    scene.skins().set(skinned.handle(), {{lower.handle(), upper.handle()},
                                         {glm::mat4(1), glm::translate(glm::mat4(1), {0, -1, 0})}});

    sg::MeshData triangle;
    triangle.positions = {{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0, 0.5f, 0}};
    triangle.normals.assign(3, glm::vec3(0, 0, 1));
    triangle.indices = {0, 1, 2};
    triangle.morphTargets.resize(2);
    triangle.morphTargets[0].positions = {{0, 0, 0}, {0, 0, 0}, {0, 0.8f, 0}};
    triangle.morphTargets[1].positions = {{-0.6f, 0, 0}, {0.6f, 0, 0}, {0, 0, 0}};
    auto morph = std::make_shared<sg::Mesh>();
    morph->primitives.push_back({triangle, std::make_shared<const sg::Material>(
                                               sg::test::pbr({0.3f, 0.6f, 0.9f, 1}, 0.0f, 0.4f))});
    morph->defaultWeights = {0.0f, 0.0f};
    Transform morphed = scene.create("Morphed");
    morphed.setLocalPosition({0.9f, 0.6f, 0});
    sg::MeshComponent component;
    component.asset = morph;
    component.morphWeights = {0.5f, 0.25f};
    scene.meshes().set(morphed.handle(), component);

    sg::MeshData points;
    points.mode = sg::PrimitiveMode::Points;
    for (int i = 0; i < 24; ++i) {
        const float a = 2 * kPi * float(i) / 24;
        points.positions.emplace_back(0.6f * std::cos(a), 0.6f * std::sin(a), 0.0f);
        points.normals.emplace_back(0.0f);
    }
    Transform ring = scene.create("Ring");
    ring.setLocalPosition({1.0f, -1.2f, 0});
    addMesh(scene, ring, sg::test::meshOf(points, sg::test::unlit({1, 1, 1, 1})));
    sg::MeshData square;
    square.mode = sg::PrimitiveMode::Lines;
    square.positions = {{-0.4f, -0.4f, 0}, {0.4f, -0.4f, 0}, {0.4f, 0.4f, 0}, {-0.4f, 0.4f, 0}};
    square.normals.assign(4, glm::vec3(0));
    square.indices = {0, 1, 1, 2, 2, 3, 3, 0};
    Transform box = scene.create("Square", ring);
    addMesh(scene, box, sg::test::meshOf(square, sg::test::unlit({1, 0.5f, 0.1f, 1})));
    return scene;
}

// --- The glTF file ---------------------------------------------------------------------------

// A floor with a nearest-filtered checker texture (KHR_texture_transform scale 2), a blended
// double-sided pane, an unlit vertex-coloured triangle spinning about Y (a LINEAR rotation
// channel over 0..1 s), a perspective camera and a KHR_lights_punctual point light.
std::string gltfScene() {
    sg::test::GltfBuilder b;
    using nlohmann::json;
    const std::vector<float> quadPositions = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
    const std::vector<float> quadNormals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    const std::vector<float> quadUvs = {0, 1, 1, 1, 1, 0, 0, 0};
    const std::vector<std::uint16_t> quadIndices = {0, 1, 2, 0, 2, 3};
    const int position = b.addAccessor(quadPositions, "VEC3");
    b.doc["accessors"][position]["min"] = {-1, -1, 0};
    b.doc["accessors"][position]["max"] = {1, 1, 0};
    const int normal = b.addAccessor(quadNormals, "VEC3");
    const int uv = b.addAccessor(quadUvs, "VEC2");
    const int indices = b.addAccessor(quadIndices, "SCALAR");
    const json quadAttributes = {{"POSITION", position}, {"NORMAL", normal}, {"TEXCOORD_0", uv}};
    const int floorMesh = b.addMesh(quadAttributes, indices);
    const int paneMesh = b.addMesh(quadAttributes, indices);
    b.doc["meshes"][floorMesh]["primitives"][0]["material"] = 0;
    b.doc["meshes"][paneMesh]["primitives"][0]["material"] = 1;

    const std::vector<float> triPositions = {-0.5f, 0, 0, 0.5f, 0, 0, 0, 1, 0};
    const std::vector<float> triColors = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1};
    const int triPosition = b.addAccessor(triPositions, "VEC3");
    b.doc["accessors"][triPosition]["min"] = {-0.5f, 0, 0};
    b.doc["accessors"][triPosition]["max"] = {0.5f, 1, 0};
    const int triColor = b.addAccessor(triColors, "VEC4");
    const int triMesh = b.addMesh({{"POSITION", triPosition}, {"COLOR_0", triColor}});
    b.doc["meshes"][triMesh]["primitives"][0]["material"] = 2;

    std::vector<sg::Rgba8> texels;
    for (int y = 0; y < 4; ++y) {
        for (int x = 0; x < 4; ++x)
            texels.push_back((x + y) % 2 ? sg::Rgba8{240, 240, 240, 255}
                                         : sg::Rgba8{60, 90, 160, 255});
    }
    // In a bufferView (the GLB way, also valid in .gltf): the importer refuses data-URI images
    // for now (tinygltf decodes them and drops the URI before validation sees it).
    const std::vector<std::uint8_t> png = sg::encodePng(*sg::test::imageOf(4, 4, texels));
    const int pngView = b.addView(png.data(), png.size());
    b.doc["images"] = json::array({{{"bufferView", pngView}, {"mimeType", "image/png"}}});
    b.doc["samplers"] = json::array({{{"magFilter", 9728}, {"minFilter", 9728}}});
    b.doc["textures"] = json::array({{{"source", 0}, {"sampler", 0}}});
    b.doc["materials"] = json::array(
        {{{"pbrMetallicRoughness",
           {{"baseColorTexture",
             {{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"scale", {2.0, 2.0}}}}}}}},
            {"metallicFactor", 0.0},
            {"roughnessFactor", 0.6}}}},
         {{"pbrMetallicRoughness",
           {{"baseColorFactor", {1.0, 0.2, 0.1, 0.5}}, {"metallicFactor", 0.0}}},
          {"alphaMode", "BLEND"},
          {"doubleSided", true}},
         {{"pbrMetallicRoughness", json::object()},
          {"extensions", {{"KHR_materials_unlit", json::object()}}}}});
    b.doc["extensionsUsed"] = {"KHR_texture_transform", "KHR_lights_punctual",
                               "KHR_materials_unlit"};
    b.doc["extensions"] = {
        {"KHR_lights_punctual",
         {{"lights",
           json::array({{{"type", "point"}, {"intensity", 40.0}, {"color", {1.0, 0.9, 0.8}}}})}}}};
    b.doc["cameras"] =
        json::array({{{"type", "perspective"},
                      {"perspective", {{"yfov", 0.8}, {"znear", 0.1}, {"zfar", 50.0}}}}});

    const float s = std::sin(-0.25f), c = std::cos(-0.25f);  // -28.6 degrees about X, halved
    b.addRoot(b.addNode({{"name", "Floor"},
                         {"mesh", floorMesh},
                         {"rotation", {std::sin(-kPi / 4), 0.0, 0.0, std::cos(-kPi / 4)}},
                         {"scale", {2.0, 2.0, 2.0}}}));
    b.addRoot(b.addNode({{"name", "Pane"},
                         {"mesh", paneMesh},
                         {"translation", {0.6, 0.5, 0.6}},
                         {"scale", {0.5, 0.5, 0.5}}}));
    const int spinner =
        b.addNode({{"name", "Spinner"}, {"mesh", triMesh}, {"translation", {-0.6, 0.0, 0.3}}});
    b.addRoot(spinner);
    b.addRoot(b.addNode({{"name", "Camera"},
                         {"camera", 0},
                         {"translation", {0.0, 2.2, 4.0}},
                         {"rotation", {s, 0.0, 0.0, c}}}));
    b.addRoot(b.addNode({{"name", "Lamp"},
                         {"translation", {1.0, 2.0, 2.0}},
                         {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}}));

    const std::vector<float> times = {0.0f, 1.0f};
    const float h = std::sqrt(0.5f);
    const std::vector<float> rotations = {0, 0, 0, 1, 0, h, 0, h};  // 0 to 90 degrees about Y
    const int input = b.addAccessor(times, "SCALAR");
    b.doc["accessors"][input]["min"] = {0.0};
    b.doc["accessors"][input]["max"] = {1.0};
    const int output = b.addAccessor(rotations, "VEC4");
    b.doc["animations"] = json::array(
        {{{"samplers",
           json::array({{{"input", input}, {"output", output}, {"interpolation", "LINEAR"}}})},
          {"channels", json::array({{{"sampler", 0},
                                     {"target", {{"node", spinner}, {"path", "rotation"}}}}})}}});
    return b.gltf();
}

// --- Cases -----------------------------------------------------------------------------------

struct GltfGoldenCase {
    const char* name;
    std::function<Scene()> build;  // null: the glTF file
    double time;
    // Pixels allowed beyond the tolerance (golden_compare.hpp's 0.05% unless said): see each.
    double maxFraction;
};

void PrintTo(const GltfGoldenCase& c, std::ostream* out) {
    *out << c.name;
}

// Tolerance and fraction only, without the lecture suite's cap and mean limit: those were set
// from the solar scene's edges, and here whole highlights and lines flip by design.
const GltfGoldenCase kGltfCases[] = {
    // Twelve sphere outlines (about 2,000 edge pixels) and steep GGX highlights at roughness
    // 0.15, where a one-ulp change of n.h moves a highlight pixel by more than 3 levels:
    // 0.1% (77 pixels) lets a few dozen of those flip; a wrong BRDF term or light changes
    // thousands.
    {"gltf_pbr_spheres", sphereGrid, 0.0, 0.001},
    // Flat, axis-aligned shapes under an orthographic camera: edges fall on fixed pixels, so the
    // lecture suite's 0.05% holds.
    {"gltf_materials", materials, 0.0, sg::test::kGoldenMaxFraction},
    // Thin lines and 1-pixel points: each is all edge, and a rounding difference may move one
    // by a pixel. 0.1% is 77 pixels: a few points and a line end; a lost ring or strip fails.
    {"gltf_skin_morph_points_lines", skinMorphPointsLines, 0.0, 0.001},
    // A file through loadScene, half-way through its animation (the triangle turned 45 degrees).
    {"gltf_file_0.5s", nullptr, 0.5, sg::test::kGoldenMaxFraction},
};

std::string gltfTestName(const ::testing::TestParamInfo<GltfGoldenCase>& info) {
    std::string name(info.param.name);
    for (char& ch : name) {
        if (ch == '.')
            ch = '_';
    }
    return name;
}

// The file is committed (tests/data/gltf/pbr_scene.gltf) so that `sg render` tests can draw it
// too; CommittedFileIsWhatTheBuilderWrites keeps it in step with gltfScene().
const fs::path kGltfFile = fs::path(SG_SOURCE_DIR) / "tests/data/gltf/pbr_scene.gltf";

// Replaces `path` by `text` in one step: written beside it, then renamed over it. With
// SG_UPDATE_GOLDENS=1 under ctest -j, other tests read the committed file while it is being
// rewritten, and a plain ofstream let them see it truncated or half written.
void replaceFile(const fs::path& path, const std::string& text) {
    const fs::path temporary = path.string() + ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(temporary, std::ios::binary);
        out << text;
        out.close();
        ASSERT_TRUE(out) << "replaceFile(): cannot write " << temporary;
    }
    std::error_code error;
    fs::rename(temporary, path, error);
    ASSERT_FALSE(error) << "replaceFile(): cannot rename " << temporary << " to " << path << ": "
                        << error.message();
}

// The committed file, except when updating: then CommittedFileIsWhatTheBuilderWrites may be
// rewriting it in another process at this moment, or not have run yet, so the image is drawn
// from what the builder writes now, through a private copy (loadScene reads files).
Scene loadGltfCase() {
    fs::path file = kGltfFile;
    if (sg::test::updatingGoldens()) {
        file = fs::path(SG_GOLDEN_OUTPUT_DIR) / kGltfFile.filename();
        fs::create_directories(file.parent_path());
        replaceFile(file, gltfScene());
    }
    return sg::loadScene(file, sg::BehaviourRegistry::withBuiltins());
}

TEST(GltfGoldenFile, CommittedFileIsWhatTheBuilderWrites) {
    const std::string written = gltfScene();
    if (sg::test::updatingGoldens()) {
        replaceFile(kGltfFile, written);
        return;
    }
    std::ifstream file(kGltfFile, std::ios::binary);
    ASSERT_TRUE(file) << kGltfFile << " is missing; SG_UPDATE_GOLDENS=1 writes it";
    const std::string committed((std::istreambuf_iterator<char>(file)),
                                std::istreambuf_iterator<char>());
    EXPECT_TRUE(committed == written) << kGltfFile << " is stale: SG_UPDATE_GOLDENS=1 rewrites it";
}

class GltfGolden : public ::testing::TestWithParam<GltfGoldenCase> {};

TEST_P(GltfGolden, MatchesTheCommittedImage) {
    const GltfGoldenCase& c = GetParam();
    sg::test::Headless headless(kWidth, kHeight);
    RecordProperty("gl_renderer", headless.renderer.glRenderer());
    RecordProperty("gl_version", headless.renderer.glVersion());
    Scene scene = c.build ? c.build() : loadGltfCase();
    sg::simulate(scene, c.time);
    const sg::render::SceneFrame frame = sg::render::flattenScene(scene, {"", kWidth, kHeight});
    const sg::Image actual = headless.renderer.renderToImage(frame.frame);
    sg::test::expectMatchesGolden(c.name, actual, headless.renderer,
                                  {sg::test::kGoldenTolerance, c.maxFraction});
}

INSTANTIATE_TEST_SUITE_P(Gltf, GltfGolden, ::testing::ValuesIn(kGltfCases), gltfTestName);

}  // namespace
