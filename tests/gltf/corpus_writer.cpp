// Writes the glTF fuzzer's seed corpus (tests/fuzz/corpus): small valid files, text and GLB, that
// between them use every feature the importer reads, so the fuzzer starts from deep paths.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "gltf_builder.hpp"
#include "sg/io/image.hpp"

using sg::test::GltfBuilder;

namespace {

void save(const std::filesystem::path& dir, const std::string& name, const GltfBuilder& b) {
    std::ofstream(dir / (name + ".gltf"), std::ios::binary) << b.gltf();
    const std::vector<std::uint8_t> glb = b.glb();
    std::ofstream(dir / (name + ".glb"), std::ios::binary)
        .write(reinterpret_cast<const char*>(glb.data()), std::streamsize(glb.size()));
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: gltf_corpus_writer DIRECTORY\n");
        return 2;
    }
    const std::filesystem::path dir = argv[1];
    std::filesystem::create_directories(dir);
    {
        GltfBuilder b;
        const int positions =
            b.addAccessor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, "VEC3");
        const int indices = b.addAccessor(std::vector<std::uint16_t>{0, 1, 2, 2, 1, 3}, "SCALAR");
        const int uv =
            b.addAccessor(std::vector<std::uint8_t>{0, 0, 255, 0, 0, 255, 255, 255}, "VEC2", true);
        const int mesh = b.addMesh({{"POSITION", positions}, {"TEXCOORD_0", uv}}, indices);
        const std::vector<std::uint8_t> png =
            sg::encodePng(sg::makeImage(2, 2, {200, 10, 10, 255}));
        b.doc["images"] = {
            {{"bufferView", b.addView(png.data(), png.size())}, {"mimeType", "image/png"}}};
        b.doc["samplers"] = {{{"magFilter", 9728}, {"wrapS", 33071}}};
        b.doc["textures"] = {{{"source", 0}, {"sampler", 0}}};
        b.doc["materials"] = {
            {{"pbrMetallicRoughness",
              {{"baseColorTexture",
                {{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"scale", {2, 2}}}}}}}}}},
             {"alphaMode", "MASK"},
             {"extensions", {{"KHR_materials_unlit", nlohmann::json::object()}}}}};
        b.doc["meshes"][mesh]["primitives"][0]["material"] = 0;
        b.doc["extensionsUsed"] = {"KHR_texture_transform", "KHR_materials_unlit"};
        const int child = b.addNode({{"name", "Quad"},
                                     {"mesh", mesh},
                                     {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1}}});
        b.addRoot(
            b.addNode({{"name", "Root"}, {"children", {child}}, {"rotation", {0, 0, 0.6, 0.8}}}));
        save(dir, "textured_quad", b);
    }
    {
        GltfBuilder b;
        const int positions = b.addAccessor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
        const int joints = b.addAccessor(std::vector<std::uint8_t>(12, 0), "VEC4");
        const int weights =
            b.addAccessor(std::vector<float>{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
        const int offsets = b.addAccessor(std::vector<float>(9, 0.5f), "VEC3");
        std::vector<float> ibm(16, 0.0f);
        ibm[0] = ibm[5] = ibm[10] = ibm[15] = 1.0f;
        const int matrices = b.addAccessor(ibm, "MAT4");
        const int mesh = b.addMesh(
            {{"POSITION", positions}, {"JOINTS_0", joints}, {"WEIGHTS_0", weights}}, -1, 5);
        b.doc["meshes"][mesh]["primitives"][0]["targets"] = {{{"POSITION", offsets}}};
        const int times = b.addAccessor(std::vector<float>{0, 0.5, 1}, "SCALAR");
        const int moves = b.addAccessor(std::vector<float>(27, 0.25f), "VEC3");
        const int turns =
            b.addAccessor(std::vector<float>{0, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0}, "VEC4");
        const int w = b.addAccessor(std::vector<float>{0, 1, 0}, "SCALAR");
        const int joint = b.addNode({{"name", "Joint"}});
        b.addRoot(joint);
        b.addRoot(b.addNode({{"name", "Skinned"}, {"mesh", mesh}, {"skin", 0}}));
        b.doc["skins"] = {{{"joints", {joint}}, {"inverseBindMatrices", matrices}}};
        b.doc["animations"] = {
            {{"samplers",
              {{{"input", times}, {"output", moves}, {"interpolation", "CUBICSPLINE"}},
               {{"input", times}, {"output", turns}, {"interpolation", "STEP"}},
               {{"input", times}, {"output", w}}}},
             {"channels",
              {{{"sampler", 0}, {"target", {{"node", joint}, {"path", "translation"}}}},
               {{"sampler", 1}, {"target", {{"node", joint}, {"path", "rotation"}}}},
               {{"sampler", 2}, {"target", {{"node", 1}, {"path", "weights"}}}}}}}};
        b.doc["cameras"] = {
            {{"type", "orthographic"},
             {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 0}, {"zfar", 5}}}}};
        b.doc["nodes"][joint]["camera"] = 0;
        b.doc["extensionsUsed"] = {"KHR_lights_punctual"};
        b.doc["extensions"] = {
            {"KHR_lights_punctual",
             {{"lights", {{{"type", "spot"}, {"spot", {{"outerConeAngle", 0.5}}}}}}}}};
        b.doc["nodes"][joint]["extensions"] = {{"KHR_lights_punctual", {{"light", 0}}}};
        save(dir, "skinned_animated", b);
    }
    {
        GltfBuilder b;
        const int positions = b.addAccessor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
        const std::vector<std::uint8_t> idx{1};
        const std::vector<float> val{3, 3, 3};
        const int iv = b.addView(idx.data(), 1);
        const int vv = b.addView(val.data(), 12);
        b.doc["accessors"][positions]["sparse"] = {
            {"count", 1},
            {"indices", {{"bufferView", iv}, {"componentType", 5121}}},
            {"values", {{"bufferView", vv}}}};
        b.addRoot(
            b.addNode({{"name", "Sparse"}, {"mesh", b.addMesh({{"POSITION", positions}}, -1, 6)}}));
        save(dir, "sparse_fan", b);
    }
    {
        // Two primitives sharing one vertex buffer, each indexing part of it (gltf_mesh.cpp picks
        // out the vertices each uses), with a morph target and joints shared too.
        GltfBuilder b;
        const int positions = b.addAccessor(
            std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 2, 0, 0, 2, 1, 0}, "VEC3");
        const int normals = b.addAccessor(std::vector<float>(18, 0.0f), "VEC3");
        const int joints = b.addAccessor(std::vector<std::uint8_t>(24, 0), "VEC4");
        const int weights = b.addAccessor(std::vector<float>(24, 0.25f), "VEC4");
        const int offsets = b.addAccessor(std::vector<float>(18, 0.5f), "VEC3");
        const int left = b.addAccessor(std::vector<std::uint8_t>{0, 1, 2, 2, 1, 3}, "SCALAR");
        const int right = b.addAccessor(std::vector<std::uint16_t>{4, 5, 3}, "SCALAR");
        const nlohmann::json attributes = {{"POSITION", positions},
                                           {"NORMAL", normals},
                                           {"JOINTS_0", joints},
                                           {"WEIGHTS_0", weights}};
        const int mesh = b.addMesh(attributes, left);
        b.doc["meshes"][mesh]["primitives"].push_back(
            {{"attributes", attributes}, {"indices", right}});
        for (auto& primitive : b.doc["meshes"][mesh]["primitives"])
            primitive["targets"] = {{{"POSITION", offsets}}};
        const int joint = b.addNode({{"name", "Joint"}});
        b.addRoot(joint);
        b.addRoot(b.addNode({{"name", "Shared"}, {"mesh", mesh}, {"skin", 0}}));
        b.doc["skins"] = {{{"joints", {joint}}}};
        save(dir, "shared_vertices", b);
    }
    return 0;
}
