// What a small file could otherwise make the importer do without bound (the decoding budget, the
// images' pixel budget, the hierarchy's depth), vertex data glTF forbids (non-finite values,
// negative weights), sibling names made unique, huge rotations normalized, and the exporter's
// last guard against non-finite numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "gltf_test_support.hpp"
#include "sg/io/gltf_export.hpp"
#include "support/expect_error.hpp"

namespace sg::test {
namespace {

using nlohmann::json;

GltfReport validateText(const std::string& text) {
    return validateGltfFromMemory({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()},
                                  "test.gltf");
}

// The first error of both an import and a report (which must agree).
std::string firstError(const std::string& text) {
    const std::string imported = loadError(text);
    const GltfReport report = validateText(text);
    EXPECT_EQ(report.errors.empty() ? "" : report.errors.front(), imported);
    return imported;
}

// One accessor of 2^24 - 1 VEC3s with no bufferView (no byte in the file), used by two
// primitives without normals (triangles and points: of one mode, they would share their
// geometry): the accessor is decoded once (201 MB), but each primitive expands its vertices to
// one per corner (940 MB).
TEST(GltfLimits, DecodingBudgetIsCheckedBeforeDecoding) {
    json doc = {{"asset", {{"version", "2.0"}}},
                {"scenes", {{{"nodes", {0}}}}},
                {"nodes", {{{"mesh", 0}}}},
                {"accessors", {{{"componentType", 5126}, {"count", 16777215}, {"type", "VEC3"}}}}};
    doc["meshes"] = {{{"primitives", json::array()}}};
    for (int mode : {4, 0})
        doc["meshes"][0]["primitives"].push_back(
            {{"attributes", {{"POSITION", 0}}}, {"mode", mode}});
    EXPECT_EQ(firstError(doc.dump()),
              "test.gltf: /meshes/0/primitives/0: decoding the model up to here takes 1140850620 "
              "bytes, which exceeds the model's budget of 1073741824 bytes");
}

// Primitives that index 3 vertices of one accessor of `count` VEC3s without a bufferView (zeros:
// no byte in the file), as POSITION and NORMAL, each through indices of its own (with the same
// ones they would share their geometry).
std::string sharedVertices(int primitives, int count) {
    GltfBuilder b;
    b.doc["accessors"].push_back({{"componentType", 5126}, {"count", count}, {"type", "VEC3"}});
    const int vertices = int(b.doc["accessors"].size()) - 1;
    const json attributes = {{"POSITION", vertices}, {"NORMAL", vertices}};
    const int mesh =
        b.addMesh(attributes, b.addAccessor(std::vector<std::uint16_t>{0, 1, 2}, "SCALAR"));
    for (int p = 1; p < primitives; ++p) {
        b.doc["meshes"][mesh]["primitives"].push_back(
            {{"attributes", attributes},
             {"indices", b.addAccessor(std::vector<std::uint16_t>{0, 1, 2}, "SCALAR")}});
    }
    b.addRoot(b.addNode({{"mesh", mesh}}));
    return b.gltf();
}

// A shared accessor is decoded once and each primitive keeps only the vertices its indices use,
// so 48 primitives over 2^20 vertices fit the budget, which a copy of them all each (1.2 GB)
// would not...
TEST(GltfLimits, SharedVerticesAreDecodedOnce) {
    EXPECT_EQ(firstError(sharedVertices(48, 1 << 20)), "");
}

// ...but while a primitive picks out its vertices it also holds a 4-byte new index per vertex
// and one accessor of its own whole. Two primitives share 2^24 vertices' POSITION (12 bytes),
// TEXCOORD_0 (8), COLOR_0 and TANGENT (16 each), 872 MB decoded once; the first keeps 3
// vertices of 64 bytes and 6 indices (216 bytes) but holds 67 MB of new indices and its own
// NORMAL (201 MB) meanwhile.
TEST(GltfLimits, PickingOutVerticesCountsWhatItHolds) {
    GltfBuilder b;
    const int indices = b.addAccessor(std::vector<std::uint16_t>{0, 1, 2}, "SCALAR");
    const auto unbacked = [&](const char* type) {
        b.doc["accessors"].push_back({{"componentType", 5126}, {"count", 1 << 24}, {"type", type}});
        return int(b.doc["accessors"].size()) - 1;
    };
    const json shared = {{"POSITION", unbacked("VEC3")},
                         {"TEXCOORD_0", unbacked("VEC2")},
                         {"COLOR_0", unbacked("VEC4")},
                         {"TANGENT", unbacked("VEC4")}};
    json own = shared;
    own["NORMAL"] = unbacked("VEC3");
    const int mesh = b.addMesh(own, indices);
    b.doc["meshes"][mesh]["primitives"].push_back({{"attributes", shared}, {"indices", indices}});
    b.addRoot(b.addNode({{"mesh", mesh}}));
    EXPECT_EQ(firstError(b.gltf()),
              "test.gltf: /meshes/0/primitives/0: decoding the model up to here takes 1140850904 "
              "bytes, which exceeds the model's budget of 1073741824 bytes");
}

// Primitives of two meshes with the same accessors (sg export's one shape in two colours) are
// decoded once, and counted once: 999 vertices' POSITION and NORMAL (one accessor without a
// bufferView, 11,988 bytes decoded) and 31,968 for the primitive. A third mesh, 2^24 points of
// POSITION and COLOR_0 without normals (1.48 GB), then goes past the budget on top of those
// 43,956 bytes, not 75,924.
TEST(GltfLimits, SharedGeometryCountsOnce) {
    GltfBuilder b;
    const auto unbacked = [&](int count, const char* type) {
        b.doc["accessors"].push_back({{"componentType", 5126}, {"count", count}, {"type", type}});
        return int(b.doc["accessors"].size()) - 1;
    };
    const int small = unbacked(999, "VEC3");
    for (int copy = 0; copy < 2; ++copy)
        b.addRoot(b.addNode({{"mesh", b.addMesh({{"POSITION", small}, {"NORMAL", small}})}}));
    const int big = b.addMesh(
        {{"POSITION", unbacked(1 << 24, "VEC3")}, {"COLOR_0", unbacked(1 << 24, "VEC4")}}, -1, 0);
    b.addRoot(b.addNode({{"mesh", big}}));
    EXPECT_EQ(firstError(b.gltf()),
              "test.gltf: /meshes/2/primitives/0: decoding the model up to here takes 1476438964 "
              "bytes, which exceeds the model's budget of 1073741824 bytes");
}

TEST(GltfLimits, AnimationKeysCountTowardsTheBudget) {
    GltfBuilder b = base();
    b.doc["accessors"].push_back({{"componentType", 5126}, {"count", 16777216}, {"type", "VEC3"}});
    const int big = int(b.doc["accessors"].size()) - 1;
    for (int s = 0; s < 6; ++s)
        b.doc["animations"][0]["samplers"].push_back({{"input", 3}, {"output", big}});
    // 168 bytes of the triangle, 32 of the base's sampler, then 201326600 bytes a sampler.
    const std::string text = b.gltf();
    const GltfReport report = validateText(text);
    ASSERT_FALSE(report.errors.empty());
    EXPECT_EQ(report.errors.front(),
              "test.gltf: /animations/0/samplers/6: decoding the model up to here takes "
              "1207959800 bytes, which exceeds the model's budget of 1073741824 bytes");
}

// A skin's matrices (64 bytes a joint) are filled from its accessor read whole into a flat
// array, and both are held at once: 2^24 matrices without a bufferView (a gibibyte of zeros)
// for one joint take the budget and 64 bytes.
TEST(GltfLimits, ASkinHoldsItsMatricesAndTheArrayTheyAreReadFrom) {
    const json doc = {
        {"asset", {{"version", "2.0"}}},
        {"scenes", {{{"nodes", {0}}}}},
        {"nodes", {json::object()}},
        {"skins", {{{"joints", {0}}, {"inverseBindMatrices", 0}}}},
        {"accessors", {{{"componentType", 5126}, {"count", 1 << 24}, {"type", "MAT4"}}}}};
    EXPECT_EQ(firstError(doc.dump()),
              "test.gltf: /skins/0: decoding the model up to here takes 1073741888 bytes, which "
              "exceeds the model's budget of 1073741824 bytes");
}

// A PNG's signature and IHDR chunk only: enough for the header check (stb_image reads no CRC).
std::vector<std::uint8_t> pngHeader(std::uint32_t width, std::uint32_t height) {
    std::vector<std::uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n',
                                     0,    0,   0,   13,  'I',  'H',  'D',  'R'};
    for (std::uint32_t v : {width, height}) {
        for (int shift = 24; shift >= 0; shift -= 8)
            out.push_back(std::uint8_t(v >> shift));
    }
    out.insert(out.end(), {8, 6, 0, 0, 0, 0, 0, 0, 0});  // RGBA8, then a CRC
    return out;
}

TEST(GltfLimits, ImagePixelBudgetIsCheckedFromTheHeaders) {
    GltfBuilder b = base();
    const std::vector<std::uint8_t> png = pngHeader(8192, 8192);
    const int view = b.addView(png.data(), png.size());
    b.doc["images"] = json::array();
    b.doc["textures"] = json::array();
    for (int i = 0; i < 5; ++i) {
        b.doc["images"].push_back({{"bufferView", view}, {"mimeType", "image/png"}});
        b.doc["textures"].push_back({{"source", i}});
    }
    b.doc["materials"][0] = {
        {"pbrMetallicRoughness",
         {{"baseColorTexture", {{"index", 0}}}, {"metallicRoughnessTexture", {{"index", 1}}}}},
        {"normalTexture", {{"index", 2}}},
        {"occlusionTexture", {{"index", 3}}},
        {"emissiveTexture", {{"index", 4}}}};
    EXPECT_EQ(firstError(b.gltf()),
              "test.gltf: /images/4: the images the materials use come to 335544320 pixels with "
              "this one, which exceeds the model's budget of 268435456 pixels");
}

// A chain of `n` nodes under one root, each the single child of the one before.
GltfBuilder chain(int n) {
    GltfBuilder b;
    for (int i = 0; i < n; ++i)
        b.addNode(i + 1 < n ? json{{"children", {i + 1}}} : json::object());
    b.addRoot(0);
    return b;
}

const char* const kTooDeep =
    "test.gltf: /nodes/255/children/0: node 256 is at depth 257, deeper than the 256 levels a "
    "model may have";

// A chain of nodes deeper than kMaxGltfNodeDepth: refused at the link that goes too deep, once,
// and quickly (no path of every node is built). The chain at the limit loads.
TEST(GltfLimits, HierarchyDepthIsCapped) {
    const std::string text = chain(int(kMaxGltfNodeDepth) + 200).gltf();
    EXPECT_EQ(firstError(text), kTooDeep);
    EXPECT_EQ(validateText(text).errors.size(), 1u);

    const std::string atTheLimit = chain(int(kMaxGltfNodeDepth)).gltf();
    EXPECT_EQ(loadError(atTheLimit), "");
    EXPECT_EQ(validateText(atTheLimit).errors, std::vector<std::string>{});
    // Below the limit by branches as well: two chains of 255 under one root.
    GltfBuilder branches = chain(int(kMaxGltfNodeDepth));
    const int second = int(kMaxGltfNodeDepth);
    for (int i = 0; i + 1 < int(kMaxGltfNodeDepth); ++i)
        branches.addNode(i + 2 < int(kMaxGltfNodeDepth) ? json{{"children", {second + i + 1}}}
                                                        : json::object());
    branches.doc["nodes"][0]["children"].push_back(second);
    EXPECT_EQ(validateText(branches.gltf()).errors, std::vector<std::string>{});
}

// The depth is checked before tinygltf parses the file (a million nested nodes are refused in
// the time the JSON takes to read): so it is reported with the other checks made before
// tinygltf, and the validator's, past tinygltf, are not reached.
TEST(GltfLimits, HierarchyDepthIsCheckedBeforeTinygltf) {
    GltfBuilder b = chain(int(kMaxGltfNodeDepth) + 1);
    b.doc["nodes"][3]["mesh"] = 5;  // a validator error: not reached
    EXPECT_EQ(firstError(b.gltf()), kTooDeep);
    EXPECT_EQ(validateText(b.gltf()).errors, std::vector<std::string>{kTooDeep});
    b.doc["nodes"][3]["mesh"] = "5";  // an error before tinygltf: reported first, then the depth
    EXPECT_EQ(validateText(b.gltf()).errors,
              (std::vector<std::string>{
                  "test.gltf: /nodes/3/mesh: expected an index (a whole number), got a string",
                  kTooDeep}));
    // A child written 101.0 is node 101, as tinygltf is given it: still checked before tinygltf.
    b.doc["nodes"][3]["mesh"] = 5;
    b.doc["nodes"][100]["children"] = {101.0};
    EXPECT_EQ(validateText(b.gltf()).errors, std::vector<std::string>{kTooDeep});
}

// A hierarchy whose links are not sound is the validator's to report, as it always has been:
// the bad link or the cycle first (after each node's own checks), then the depth of what the
// links that passed make. Every other message is the validator's own, unchanged.
TEST(GltfLimits, HierarchyDepthComesAfterTheLinks) {
    const int n = int(kMaxGltfNodeDepth) + 44;
    GltfBuilder missing = chain(n);
    missing.doc["nodes"][10]["children"].push_back(n);
    missing.doc["nodes"][2]["mesh"] = 5;
    EXPECT_EQ(
        validateText(missing.gltf()).errors,
        (std::vector<std::string>{
            "test.gltf: /nodes/2/mesh: mesh 5 does not exist (there are 0)",
            "test.gltf: /nodes/10/children/1: node 300 does not exist (there are 300)", kTooDeep}));
    EXPECT_EQ(loadError(missing.gltf()), validateText(missing.gltf()).errors.front());

    // Node 5 is node 299's first parent, so the link from node 298 is the one refused.
    GltfBuilder twoParents = chain(n);
    twoParents.doc["nodes"][5]["children"].push_back(n - 1);
    EXPECT_EQ(validateText(twoParents.gltf()).errors,
              (std::vector<std::string>{
                  "test.gltf: /nodes/298/children/0: node 299 already has parent 5", kTooDeep}));

    GltfBuilder ownChild = chain(n);
    ownChild.doc["nodes"][0]["children"].push_back(0);
    EXPECT_EQ(firstError(ownChild.gltf()),
              "test.gltf: /nodes/0/children/1: node 0 is its own child");

    // The last node's child is the first: one cycle of every node, and no root.
    GltfBuilder cycle = chain(n);
    cycle.doc["nodes"][n - 1]["children"] = {0};
    EXPECT_EQ(firstError(cycle.gltf()),
              "test.gltf: /nodes/299/children/0: node 0 is its own ancestor (the children form a "
              "cycle)");
    // A chain too deep below a cycle (nodes 300 and 301, 300 the chain's parent): the cycle.
    GltfBuilder below = chain(n);
    below.addNode({{"children", {n + 1, 0}}});
    below.addNode({{"children", {n}}});
    EXPECT_EQ(firstError(below.gltf()),
              "test.gltf: /nodes/301/children/0: node 300 is its own ancestor (the children form "
              "a cycle)");
}

struct VertexCase {
    const char* name;
    const char* semantic;
    float value;
    const char* message;  // after "test.gltf: /accessors/<n>: "
};

const VertexCase kVertexCases[] = {
    {"PositionNaN", "POSITION", std::numeric_limits<float>::quiet_NaN(),
     "POSITION element 1 is not finite"},
    {"NormalInfinite", "NORMAL", std::numeric_limits<float>::infinity(),
     "NORMAL element 1 is not finite"},
    {"TexcoordNaN", "TEXCOORD_0", std::numeric_limits<float>::quiet_NaN(),
     "TEXCOORD_0 element 1 is not finite"},
    {"WeightsInfinite", "WEIGHTS_0", -std::numeric_limits<float>::infinity(),
     "WEIGHTS_0 element 1 is not finite"},
    {"WeightsNegative", "WEIGHTS_0", -0.5f, "WEIGHTS_0 element 1 has a negative weight"},
};

class GltfVertexData : public ::testing::TestWithParam<VertexCase> {};

// A triangle whose attribute `semantic` has `value` in element 1 (weights with joints).
TEST_P(GltfVertexData, IsRefusedAtItsAccessor) {
    const VertexCase& c = GetParam();
    GltfBuilder b = base();
    const std::string semantic = c.semantic;
    const int width = semantic == "WEIGHTS_0" ? 4 : semantic == "TEXCOORD_0" ? 2 : 3;
    std::vector<float> values(std::size_t(3 * width), 0.0f);
    if (semantic == "WEIGHTS_0") {
        for (int e = 0; e < 3; ++e)
            values[std::size_t(e * 4)] = 1.0f;
        const int joints = b.addAccessor(std::vector<std::uint8_t>(12, 0), "VEC4");
        b.doc["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"] = joints;
    }
    if (semantic == "NORMAL") {
        for (int e = 0; e < 3; ++e)
            values[std::size_t(e * 3 + 2)] = 1.0f;
    }
    values[std::size_t(width)] = c.value;
    const int accessor = b.addAccessor(values, width == 4 ? "VEC4" : width == 2 ? "VEC2" : "VEC3");
    b.doc["meshes"][0]["primitives"][0]["attributes"][semantic] = accessor;
    EXPECT_EQ(firstError(b.gltf()),
              "test.gltf: /accessors/" + std::to_string(accessor) + ": " + c.message);
}

INSTANTIATE_TEST_SUITE_P(Values, GltfVertexData, ::testing::ValuesIn(kVertexCases),
                         [](const auto& info) { return std::string(info.param.name); });

// An accessor decoded once for two primitives is checked as weights where the second uses it as
// WEIGHTS_0, though the first used it as a colour, where a negative value is allowed.
TEST(GltfLimits, SharedWeightsAreCheckedAsWeights) {
    GltfBuilder b = base();
    const int values =
        b.addAccessor(std::vector<float>{1, 0, 0, 0, -0.5f, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
    const int joints = b.addAccessor(std::vector<std::uint8_t>(12, 0), "VEC4");
    json& primitives = b.doc["meshes"][0]["primitives"];
    primitives[0]["attributes"]["COLOR_0"] = values;
    primitives.push_back(primitives[0]);
    primitives[1]["attributes"].erase("COLOR_0");
    primitives[1]["attributes"]["WEIGHTS_0"] = values;
    primitives[1]["attributes"]["JOINTS_0"] = joints;
    EXPECT_EQ(firstError(b.gltf()), "test.gltf: /accessors/" + std::to_string(values) +
                                        ": WEIGHTS_0 element 1 has a negative weight");
}

// Siblings with one name (glTF allows it) get "_1", "_2", ... in file order, with a warning, so
// that a path names one node; a suffix that another sibling has as its own name is skipped, so
// that sibling keeps it, and so is a name made for a node (an unnamed one's "node<i>", '_' for
// '/'), whichever comes first; names under different parents stay as they are.
TEST(GltfLimits, SiblingNamesAreMadeUnique) {
    GltfBuilder b;
    const int leaf = b.addNode({{"name", "A"}});
    for (const json& node :
         {json{{"name", "A"}, {"children", {leaf}}}, json{{"name", "A"}}, json{{"name", "A_1"}},
          json::object(), json{{"name", "node4"}, {"translation", {0, 5, 0}}},
          json{{"name", "a/b"}}, json{{"name", "a_b"}, {"translation", {0, 7, 0}}}})
        b.addRoot(b.addNode(node));
    std::vector<std::string> warnings;
    Scene scene = load(b, &warnings);
    for (const char* path : {"test/A", "test/A/A", "test/A_1", "test/A_2", "test/node4",
                             "test/node4_1", "test/a_b", "test/a_b_1"})
        EXPECT_TRUE(scene.find(path)) << path;
    EXPECT_EQ(scene.find("test/A_2").childCount(), 0u);  // the second A, not the first
    EXPECT_EQ(scene.find("test").child(2).name(), "A_1") << "the file's own A_1";
    EXPECT_EQ(scene.find("test/node4").localPosition().y, 5.0f) << "the file's own node4";
    EXPECT_EQ(scene.find("test/a_b").localPosition().y, 7.0f) << "the file's own a_b";
    EXPECT_EQ(warnings, (std::vector<std::string>{
                            "test.gltf: /nodes/2: another node under the same parent is named "
                            "'A'; imported as 'A_2'",
                            "test.gltf: /nodes/4: another node under the same parent is named "
                            "'node4' (the name made for this unnamed node); imported as 'node4_1'",
                            "test.gltf: /nodes/6: another node under the same parent is named "
                            "'a_b' (this node's 'a/b' with '_' for '/'); imported as 'a_b_1'"}));
    EXPECT_EQ(validateText(b.gltf()).warnings, warnings);
}

// The names in that warning are quoted as other names are: a control character escaped.
TEST(GltfLimits, RenamedSiblingWarningEscapesTheNames) {
    GltfBuilder b;
    for (const char* name : {"A\x1b", "A\x1b", "a\n/b", "a\n_b"})
        b.addRoot(b.addNode({{"name", name}}));
    std::vector<std::string> warnings;
    load(b, &warnings);
    EXPECT_EQ(warnings, (std::vector<std::string>{
                            "test.gltf: /nodes/1: another node under the same parent is named "
                            "'A\\x1b'; imported as 'A\\x1b_1'",
                            "test.gltf: /nodes/2: another node under the same parent is named "
                            "'a\\x0a_b' (this node's 'a\\x0a/b' with '_' for '/'); imported as "
                            "'a\\x0a_b_1'"}));
}

// Components near the float limit: normalized without overflow (not a zero quaternion).
TEST(GltfLimits, HugeRotationsAreNormalized) {
    for (const double big : {1e30, 3e38}) {
        GltfBuilder b;
        b.addRoot(b.addNode({{"name", "R"}, {"rotation", {big, big, 0, 0}}}));
        Scene scene = load(b);
        const glm::quat q = scene.find("test/R").localRotation();
        EXPECT_NEAR(q.x, std::sqrt(0.5f), 1e-6f) << big;
        EXPECT_NEAR(q.y, std::sqrt(0.5f), 1e-6f) << big;
        EXPECT_EQ(q.z, 0.0f);
        EXPECT_EQ(q.w, 0.0f);
    }
}

// However a NaN got into a scene (here its ambient colour, which no other check looks at), the
// exporter writes no null in its place.
TEST(GltfLimits, ExportRefusesNonFiniteNumbersAnywhere) {
    Scene scene;
    scene.create("Moon");
    scene.ambient = glm::vec3(std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f);
    EXPECT_TRUE(throwsError([&] { encodeGltf(scene, GltfContainer::Json); }, ErrorCode::NonFinite,
                            "encodeGltf(): /scenes/0/extras/sg/ambient/0: NaN or infinite, which "
                            "glTF cannot hold"));
}

}  // namespace
}  // namespace sg::test
