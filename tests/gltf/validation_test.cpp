// glTF validation: one malformed file per rule, each refused with its exact message. Every case
// starts from the same valid document (base()) and breaks one thing.
#include <gtest/gtest.h>

#include <functional>
#include <limits>

#include "gltf_test_support.hpp"
#include "sg/io/image.hpp"

namespace sg::test {
namespace {

using nlohmann::json;

// Nodes: 0 "Root" (children 1) with the mesh and the skin, 1 "Child"; mesh 0 one indexed
// triangle (accessors 0 positions, 1 u16 indices, 2 inverse bind matrices), an animation with
// sampler input accessor 3 and output accessor 4, a camera, a PNG image, a light.
GltfBuilder base() {
    GltfBuilder b;
    const int positions = b.addAccessor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    const int indices = b.addAccessor(std::vector<std::uint16_t>{0, 1, 2}, "SCALAR");
    std::vector<float> identity(16, 0.0f);
    identity[0] = identity[5] = identity[10] = identity[15] = 1.0f;
    const int ibm = b.addAccessor(identity, "MAT4");
    const int times = b.addAccessor(std::vector<float>{0, 1}, "SCALAR");
    const int values = b.addAccessor(std::vector<float>{0, 0, 0, 1, 0, 0}, "VEC3");
    const int mesh = b.addMesh({{"POSITION", positions}}, indices);
    const int child = b.addNode({{"name", "Child"}});
    const int root =
        b.addNode({{"name", "Root"}, {"mesh", mesh}, {"skin", 0}, {"children", {child}}});
    b.doc["nodes"][0]["translation"] = {0, 1, 0};
    b.addRoot(root);
    b.doc["skins"] = {{{"joints", {child}}, {"inverseBindMatrices", ibm}}};
    b.doc["animations"] = {
        {{"samplers", {{{"input", times}, {"output", values}}}},
         {"channels", {{{"sampler", 0}, {"target", {{"node", child}, {"path", "translation"}}}}}}}};
    b.doc["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 1}, {"znear", 0.1}}}}};
    const std::vector<std::uint8_t> png = encodePng(makeImage(1, 1, {1, 2, 3, 255}));
    b.doc["images"] = {
        {{"bufferView", b.addView(png.data(), png.size())}, {"mimeType", "image/png"}}};
    b.doc["textures"] = {{{"source", 0}}};
    b.doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
    b.doc["meshes"][0]["primitives"][0]["material"] = 0;
    b.doc["extensionsUsed"] = {"KHR_lights_punctual"};
    b.doc["extensions"] = {{"KHR_lights_punctual", {{"lights", {{{"type", "point"}}}}}}};
    b.doc["nodes"][1]["extensions"] = {{"KHR_lights_punctual", {{"light", 0}}}};
    return b;
}

// Overwrites bytes of the binary buffer at a bufferView's start.
void poke(GltfBuilder& b, int view, std::vector<std::uint8_t> bytes) {
    const std::size_t at = b.doc["bufferViews"][view]["byteOffset"].get<std::size_t>();
    std::copy(bytes.begin(), bytes.end(), b.bin.begin() + std::ptrdiff_t(at));
}

// Gives accessor 0 (the triangle's POSITION, 3 vec3s) a sparse part: two u8 indices and
// `valueFloats` floats of values, each in a bufferView of its own.
void addSparse(GltfBuilder& b, std::vector<std::uint8_t> indices, std::size_t valueFloats) {
    const std::vector<float> values(valueFloats, 1.0f);
    const int iv = b.addView(indices.data(), indices.size());
    const int vv = b.addView(values.data(), values.size() * sizeof(float));
    b.doc["accessors"][0]["sparse"] = {{"count", 2},
                                       {"indices", {{"bufferView", iv}, {"componentType", 5121}}},
                                       {"values", {{"bufferView", vv}}}};
}

void setFloat(GltfBuilder& b, int view, std::size_t index, float value) {
    const std::size_t at = b.doc["bufferViews"][view]["byteOffset"].get<std::size_t>();
    std::memcpy(b.bin.data() + at + 4 * index, &value, 4);
}

struct Case {
    const char* name;
    std::function<void(GltfBuilder&)> mutate;
    const char* message;  // after "test.gltf: "
};

const Case kCases[] = {
    // Object indices.
    {"MeshIndex", [](GltfBuilder& b) { b.doc["nodes"][1]["mesh"] = 3; },
     "/nodes/1/mesh: mesh 3 does not exist (there are 1)"},
    {"ChildIndex", [](GltfBuilder& b) { b.doc["nodes"][1]["children"] = {9}; },
     "/nodes/1/children/0: node 9 does not exist (there are 2)"},
    {"AccessorIndex",
     [](GltfBuilder& b) { b.doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 40; },
     "/meshes/0/primitives/0/attributes/NORMAL: accessor 40 does not exist (there are 5)"},
    {"BufferViewIndex", [](GltfBuilder& b) { b.doc["accessors"][0]["bufferView"] = 17; },
     "/accessors/0/bufferView: bufferView 17 does not exist (there are 6)"},
    {"MaterialIndex", [](GltfBuilder& b) { b.doc["meshes"][0]["primitives"][0]["material"] = 2; },
     "/meshes/0/primitives/0/material: material 2 does not exist (there are 1)"},
    {"TextureIndex",
     [](GltfBuilder& b) {
         b.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"] = 4;
     },
     "/materials/0/pbrMetallicRoughness/baseColorTexture/index: texture 4 does not exist (there "
     "are 1)"},
    {"ImageIndex", [](GltfBuilder& b) { b.doc["textures"][0]["source"] = 5; },
     "/textures/0/source: image 5 does not exist (there are 1)"},
    {"CameraIndex", [](GltfBuilder& b) { b.doc["nodes"][1]["camera"] = 1; },
     "/nodes/1/camera: camera 1 does not exist (there are 1)"},
    {"SkinIndex", [](GltfBuilder& b) { b.doc["nodes"][0]["skin"] = 1; },
     "/nodes/0/skin: skin 1 does not exist (there are 1)"},
    {"LightIndex",
     [](GltfBuilder& b) { b.doc["nodes"][1]["extensions"]["KHR_lights_punctual"]["light"] = 2; },
     "/nodes/1/extensions/KHR_lights_punctual/light: light 2 does not exist (there are 1)"},
    {"SceneIndex", [](GltfBuilder& b) { b.doc["scene"] = 3; },
     "/scene: scene 3 does not exist (there are 1)"},
    {"AnimationSamplerIndex",
     [](GltfBuilder& b) { b.doc["animations"][0]["channels"][0]["sampler"] = 1; },
     "/animations/0/channels/0/sampler: sampler 1 does not exist (there are 1)"},
    {"AnimationTargetIndex",
     [](GltfBuilder& b) { b.doc["animations"][0]["channels"][0]["target"]["node"] = 8; },
     "/animations/0/channels/0/target/node: node 8 does not exist (there are 2)"},
    {"SkinJointIndex", [](GltfBuilder& b) { b.doc["skins"][0]["joints"] = {6}; },
     "/skins/0/joints/0: node 6 does not exist (there are 2)"},
    // Spans and strides.
    {"AccessorPastView", [](GltfBuilder& b) { b.doc["accessors"][0]["count"] = 4; },
     "/accessors/0/count: 4 elements of 12 bytes (stride 12) at offset 0 do not fit in bufferView "
     "0 (36 bytes)"},
    {"AccessorOffsetPastView", [](GltfBuilder& b) { b.doc["accessors"][0]["byteOffset"] = 4; },
     "/accessors/0/count: 3 elements of 12 bytes (stride 12) at offset 4 do not fit in bufferView "
     "0 (36 bytes)"},
    {"AccessorHugeCount",
     [](GltfBuilder& b) {
         b.doc["accessors"][0]["count"] = std::numeric_limits<std::uint64_t>::max() / 2;
     },
     "/accessors/0/count: 9223372036854775807 elements of 12 bytes (stride 12) at offset 0 do not "
     "fit in bufferView 0 (36 bytes)"},
    {"AccessorMisaligned", [](GltfBuilder& b) { b.doc["accessors"][0]["byteOffset"] = 2; },
     "/accessors/0/byteOffset: byteOffset 2 is not aligned to the component size 4"},
    {"ViewPastBuffer", [](GltfBuilder& b) { b.doc["bufferViews"][0]["byteLength"] = 100000; },
     "/bufferViews/0/byteLength: bytes 0 + 100000 run past the end of buffer 0 (210 bytes)"},
    {"ViewOffsetOverflow",
     [](GltfBuilder& b) {
         b.doc["bufferViews"][0]["byteOffset"] = std::numeric_limits<std::uint64_t>::max() - 8;
     },
     "/bufferViews/0/byteLength: bytes 18446744073709551607 + 36 run past the end of buffer 0 (210 "
     "bytes)"},
    {"StrideNotMultipleOf4", [](GltfBuilder& b) { b.doc["bufferViews"][0]["byteStride"] = 14; },
     "/bufferViews/0/byteStride: byteStride 14 is not a multiple of 4 in 4..252"},
    {"StrideTooLarge", [](GltfBuilder& b) { b.doc["bufferViews"][0]["byteStride"] = 256; },
     "/bufferViews/0/byteStride: byteStride 256 is not a multiple of 4 in 4..252"},
    {"StrideBelowElement", [](GltfBuilder& b) { b.doc["bufferViews"][0]["byteStride"] = 8; },
     "/accessors/0/bufferView: byteStride 8 of bufferView 0 is less than the 12-byte element"},
    {"UnbackedCountCap",
     [](GltfBuilder& b) {
         b.doc["accessors"].push_back(
             {{"componentType", 5126}, {"count", 1 << 25}, {"type", "VEC3"}});
     },
     "/accessors/5/count: count 33554432 without a bufferView is more than 16777216"},
    // Index values, sparse storage.
    {"IndexValue",
     [](GltfBuilder& b) {
         poke(b, 1, {3, 0});
     },
     "/meshes/0/primitives/0/indices: index 3 (number 0) is not below the vertex count 3"},
    {"IndexValue32",  // packed u32 indices: copied and checked in one pass
     [](GltfBuilder& b) {
         b.doc["meshes"][0]["primitives"][0]["indices"] =
             b.addAccessor(std::vector<std::uint32_t>{0, 1, 2, 2, 1, 0, 1, 0, 7}, "SCALAR");
     },
     "/meshes/0/primitives/0/indices: index 7 (number 8) is not below the vertex count 3"},
    {"SparseIndexRange",
     [](GltfBuilder& b) {
         addSparse(b, {0, 5}, 6);
     },
     "/accessors/0/sparse/indices: sparse index 5 (number 1) is not below the count 3"},
    {"SparseIndexOrder",
     [](GltfBuilder& b) {
         addSparse(b, {2, 1}, 6);
     },
     "/accessors/0/sparse/indices: sparse index 1 (number 1) does not increase (previous 2)"},
    {"SparseValuesPastView",
     [](GltfBuilder& b) {
         addSparse(b, {0, 1}, 3);
     },
     "/accessors/0/sparse/values: 2 sparse elements of 12 bytes at offset 0 do not fit in "
     "bufferView 7 (12 bytes)"},
    {"SparseCount",
     [](GltfBuilder& b) {
         b.doc["accessors"][0]["sparse"] = {
             {"count", 4},
             {"indices", {{"bufferView", 0}, {"componentType", 5121}}},
             {"values", {{"bufferView", 0}}}};
     },
     "/accessors/0/sparse/count: sparse count 4 is not in 1..count (3)"},
    // The node graph.
    {"TwoParents",
     [](GltfBuilder& b) {
         b.addNode({{"name", "Other"}, {"children", {0}}});
     },
     "/nodes/2/children/0: node 0 already has parent 1"},
    {"Cycle",
     [](GltfBuilder& b) {
         b.doc["nodes"][0]["children"] = {1};
         b.doc["scenes"][0]["nodes"] = json::array();
     },
     "/nodes/1/children/0: node 0 is its own ancestor (the children form a cycle)"},
    {"OwnChild", [](GltfBuilder& b) { b.doc["nodes"][1]["children"] = {1}; },
     "/nodes/1/children/0: node 1 is its own child"},
    {"RootIsChild", [](GltfBuilder& b) { b.doc["scenes"][0]["nodes"].push_back(0); },
     "/scenes/0/nodes/1: node 0 is a child of node 1, so it cannot be a scene root"},
    {"RootTwice", [](GltfBuilder& b) { b.doc["scenes"][0]["nodes"].push_back(1); },
     "/scenes/0/nodes/1: node 1 is listed twice"},
    // Numbers in transforms and animations.
    {"HugeTranslation", [](GltfBuilder& b) { b.doc["nodes"][0]["translation"][1] = 1e300; },
     "/nodes/0/translation/1: number is not finite as a float"},
    {"ZeroRotation",
     [](GltfBuilder& b) {
         b.doc["nodes"][0]["rotation"] = {0, 0, 0, 0};
     },
     "/nodes/0/rotation: rotation is a zero quaternion"},
    {"MatrixAndTrs",
     [](GltfBuilder& b) {
         b.doc["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
     },
     "/nodes/0/matrix: matrix excludes translation, rotation and scale"},
    {"ShortScale",
     [](GltfBuilder& b) {
         b.doc["nodes"][0]["scale"] = {1, 2};
     },
     "/nodes/0/scale: expected 3 numbers, got 2"},
    {"NaNAnimationValue",
     [](GltfBuilder& b) { setFloat(b, 4, 4, std::numeric_limits<float>::quiet_NaN()); },
     "/animations/0/samplers/0/output: value 4 is NaN or infinite"},
    {"InfiniteTime",
     [](GltfBuilder& b) { setFloat(b, 3, 1, std::numeric_limits<float>::infinity()); },
     "/animations/0/samplers/0/input: time inf (key 1) is not a finite number >= 0"},
    {"TimesNotIncreasing", [](GltfBuilder& b) { setFloat(b, 3, 1, 0.0f); },
     "/animations/0/samplers/0/input: time 0.000000 (key 1) is not after the previous key's "
     "0.000000"},
    {"OutputCount",
     [](GltfBuilder& b) { b.doc["animations"][0]["samplers"][0]["interpolation"] = "CUBICSPLINE"; },
     "/animations/0/samplers/0/output: 2 values where 2 keyframes need 6"},
    {"Interpolation",
     [](GltfBuilder& b) { b.doc["animations"][0]["samplers"][0]["interpolation"] = "SMOOTH"; },
     "/animations/0/samplers/0/interpolation: interpolation 'SMOOTH' is not LINEAR, STEP or "
     "CUBICSPLINE"},
    {"AnimationPath",
     [](GltfBuilder& b) { b.doc["animations"][0]["channels"][0]["target"]["path"] = "color"; },
     "/animations/0/channels/0/target/path: path 'color' is not translation, rotation, scale or "
     "weights"},
    {"WeightsWithoutTargets",
     [](GltfBuilder& b) { b.doc["animations"][0]["channels"][0]["target"]["path"] = "weights"; },
     "/animations/0/channels/0/target/node: node 0 has no mesh with morph targets"},
    // Skins.
    {"TooFewInverseBindMatrices",
     [](GltfBuilder& b) {
         b.doc["skins"][0]["joints"] = {1, 0};
     },
     "/skins/0/inverseBindMatrices: 1 inverse bind matrices for 2 joints"},
    {"JointListedTwice",
     [](GltfBuilder& b) {
         b.doc["skins"][0]["joints"] = {1, 1};
     },
     "/skins/0/joints/1: node 1 is listed twice"},
    {"SkinWithoutMesh", [](GltfBuilder& b) { b.doc["nodes"][0]["skin"] = 0; },
     "/nodes/0/skin: a skin needs a mesh on the same node"},
    {"NaNInverseBindMatrix",
     [](GltfBuilder& b) { setFloat(b, 2, 3, std::numeric_limits<float>::quiet_NaN()); },
     "/skins/0/inverseBindMatrices: matrix 0 has a NaN or infinite entry"},
    // Meshes.
    {"NoPosition",
     [](GltfBuilder& b) {
         b.doc["meshes"][0]["primitives"][0]["attributes"] = {{"NORMAL", 0}};
     },
     "/meshes/0/primitives/0/attributes/POSITION: missing (required)"},
    {"AttributeCount",
     [](GltfBuilder& b) { b.doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 3; },
     "/meshes/0/primitives/0/attributes/TEXCOORD_0: accessor 3 has the wrong type for TEXCOORD_0"},
    {"PartialTriangle", [](GltfBuilder& b) { b.doc["accessors"][1]["count"] = 2; },
     "/meshes/0/primitives/0/indices: 2 indices do not make whole primitives of mode 4"},
    {"Mode", [](GltfBuilder& b) { b.doc["meshes"][0]["primitives"][0]["mode"] = 7; },
     "/meshes/0/primitives/0/mode: mode 7 is not 0..6"},
    // Images.
    {"ImageNotPngOrJpeg",
     [](GltfBuilder& b) {
         poke(b, 5, {'G', 'I', 'F', '8'});
     },
     "/images/0: image is neither PNG nor JPEG (by its first bytes)"},
    {"ImageTooLarge",
     [](GltfBuilder& b) {
         // The IHDR width (big-endian, bytes 16..19) set to 20000.
         poke(b, 5, {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n', 0,    0,
                     0,    13,  'I', 'H', 'D',  'R',  0,    0,    0x4E, 0x20});
     },
     "/images/0: image of 20000x1 pixels exceeds the cap (16384 a side, 67108864 pixels)"},
    // Files.
    {"AbsoluteUri",
     [](GltfBuilder& b) {
         b.doc["images"][0] = {{"uri", "/etc/passwd"}};
     },
     "/images/0/uri: '/etc/passwd': absolute paths are not allowed"},
    {"DotDotUri",
     [](GltfBuilder& b) {
         b.doc["images"][0] = {{"uri", "textures/../../secret.png"}};
     },
     "/images/0/uri: 'textures/../../secret.png': '..' is not allowed: files must stay inside the "
     "model's folder"},
    {"RemoteUri",
     [](GltfBuilder& b) {
         b.doc["images"][0] = {{"uri", "http://example.com/a.png"}};
     },
     "/images/0/uri: 'http://example.com/a.png': only data: URIs and relative file paths are "
     "allowed"},
    // JSON.
    {"Depth",
     [](GltfBuilder& b) {
         json deep = json::array();
         for (int i = 0; i < 70; ++i)
             deep = json::array({deep});
         b.doc["extras"] = deep;
     },
     "/extras/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/"
     "0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0: nested more than 64 levels deep"},
    {"Version", [](GltfBuilder& b) { b.doc["asset"]["version"] = "1.0"; },
     "/asset/version: version '1.0' is not 2.x"},
    // Materials, cameras, lights.
    {"AlphaMode", [](GltfBuilder& b) { b.doc["materials"][0]["alphaMode"] = "CLEAR"; },
     "/materials/0/alphaMode: alphaMode 'CLEAR' is not OPAQUE, MASK or BLEND"},
    {"MetallicFactor",
     [](GltfBuilder& b) { b.doc["materials"][0]["pbrMetallicRoughness"]["metallicFactor"] = 2; },
     "/materials/0/pbrMetallicRoughness/metallicFactor: 2 is not in [0, 1]"},
    {"CameraYfov", [](GltfBuilder& b) { b.doc["cameras"][0]["perspective"]["yfov"] = 0; },
     "/cameras/0/perspective/yfov: 0 is not in [1e-06, 3.14159165]"},
    {"CameraType", [](GltfBuilder& b) { b.doc["cameras"][0]["type"] = "fisheye"; },
     "/cameras/0/type: type \"fisheye\": expected \"perspective\" or \"orthographic\""},
    {"LightType",
     [](GltfBuilder& b) {
         b.doc["extensions"]["KHR_lights_punctual"]["lights"][0]["type"] = "area";
     },
     "/extensions/KHR_lights_punctual/lights/0/type: type 'area' is not directional, point or "
     "spot"},
    {"SamplerFilter",
     [](GltfBuilder& b) {
         b.doc["samplers"] = {{{"magFilter", 9984}}};
         b.doc["textures"][0]["sampler"] = 0;
     },
     "/samplers/0/magFilter: magFilter 9984 is not 9728 or 9729"},
    {"RequiredExtension",
     [](GltfBuilder& b) { b.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"}; },
     "/extensionsRequired/0: required extension 'KHR_draco_mesh_compression' is not supported"},
};

class GltfValidation : public ::testing::TestWithParam<Case> {};

TEST_P(GltfValidation, RefusesWithItsMessage) {
    GltfBuilder b = base();
    GetParam().mutate(b);
    EXPECT_EQ(loadError(b.gltf()), std::string("test.gltf: ") + GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(Rules, GltfValidation, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(GltfValidation, TheBaseDocumentLoads) {
    GltfBuilder b = base();
    EXPECT_EQ(loadError(b.gltf()), "");
}

// GLB container rules, on the raw bytes.
std::string glbError(std::vector<std::uint8_t> bytes) {
    try {
        importGltfFromMemory(bytes, "test.glb");
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

void setU32(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint32_t value) {
    for (int i = 0; i < 4; ++i)
        bytes[at + std::size_t(i)] = std::uint8_t(value >> (8 * i));
}

TEST(GltfValidation, GlbHeaderAndChunks) {
    const std::vector<std::uint8_t> good = base().glb();
    EXPECT_EQ(glbError(good), "");
    std::vector<std::uint8_t> bytes = good;
    setU32(bytes, 4, 1);
    EXPECT_EQ(glbError(bytes), "test.glb: (root): GLB: version 1 is not 2");
    bytes = good;
    setU32(bytes, 8, std::uint32_t(good.size() + 4));
    EXPECT_EQ(glbError(bytes), "test.glb: (root): GLB: header length " +
                                   std::to_string(good.size() + 4) +
                                   " does not match the file size " + std::to_string(good.size()));
    bytes = good;
    setU32(bytes, 12, 0xFFFFFFF0u);
    EXPECT_EQ(glbError(bytes),
              "test.glb: (root): GLB: chunk 0 at byte 12: length 4294967280 runs "
              "past the end of the file (" +
                  std::to_string(good.size() - 20) + " bytes left)");
    bytes = good;
    setU32(bytes, 16, 0x004E4942);
    EXPECT_EQ(glbError(bytes),
              "test.glb: (root): GLB: chunk 0 at byte 12: the first chunk must be a non-empty JSON "
              "chunk");
    bytes = {good.begin(), good.begin() + 8};
    EXPECT_EQ(glbError(bytes),
              "test.glb: (root): GLB: file of 8 bytes is shorter than the 12-byte header");
    bytes = good;
    bytes.resize(bytes.size() - 4);
    setU32(bytes, 8, std::uint32_t(bytes.size()));
    EXPECT_NE(glbError(bytes).find("test.glb: (root): GLB: chunk 1 at byte"), std::string::npos);
}

// Buffer 0 of a GLB is its BIN chunk, read in place: the rules tinygltf would otherwise apply
// without naming the buffer.
TEST(GltfValidation, GlbBufferWithoutUriIsTheBinChunk) {
    GltfBuilder b = base();
    const std::size_t chunk = (b.bin.size() + 3) / 4 * 4;
    b.doc["buffers"] = {{{"byteLength", b.bin.size()}}, {{"byteLength", 4}}};
    EXPECT_EQ(glbError(b.glb()),
              "test.glb: /buffers/1: only the first buffer of a GLB may leave "
              "out uri (it is the BIN chunk)");
    b.doc["buffers"] = {{{"byteLength", chunk + 4}}};
    EXPECT_EQ(glbError(b.glb()), "test.glb: /buffers/0/byteLength: byteLength " +
                                     std::to_string(chunk + 4) + " is more than the BIN chunk's " +
                                     std::to_string(chunk) + " bytes");
    b.doc["buffers"] = {{{"byteLength", 0}}};
    EXPECT_EQ(glbError(b.glb()), "test.glb: /buffers/0/byteLength: byteLength must be at least 1");
    b.doc["buffers"] = {{{"byteLength", chunk}}};  // the padding may be part of the buffer
    EXPECT_EQ(glbError(b.glb()), "");

    GltfBuilder empty;
    empty.doc["buffers"] = {{{"byteLength", 4}}};
    EXPECT_EQ(glbError(empty.glb()), "test.glb: /buffers/0: no uri, and the GLB has no BIN chunk");
}

TEST(GltfValidation, UnsupportedOptionalThingsAreWarnings) {
    GltfBuilder b = base();
    b.doc["extensionsUsed"].push_back("EXT_unknown");
    b.doc["meshes"][0]["primitives"][0]["attributes"]["_CUSTOM"] = 0;
    std::vector<std::string> warnings;
    load(b, &warnings);
    EXPECT_EQ(warnings,
              (std::vector<std::string>{
                  "test.gltf: /extensionsUsed/1: extension 'EXT_unknown' is not supported; ignored",
                  "test.gltf: /meshes/0/primitives/0/attributes/_CUSTOM: attribute _CUSTOM is not "
                  "supported; ignored"}));
}

}  // namespace
}  // namespace sg::test
