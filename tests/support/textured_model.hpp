// Test support: a glTF model that reads files of its own, for the checks that no output replaces
// a file a scene reads: textured.gltf (one textured triangle) with its buffer in tri.bin and its
// image in tex.png, and textured_scene.json, a scene file that places it.
#pragma once

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace sg::test {

// Writes the four files into `dir`; tex.png is a copy of `png`, any PNG.
inline void writeTexturedModel(const std::filesystem::path& dir, const std::filesystem::path& png) {
    const float floats[] = {0, 0, 0, 1, 0, 0, 0, 1, 0,  // POSITION
                            0, 0, 1, 0, 0, 1};          // TEXCOORD_0
    std::string bin(sizeof floats, '\0');
    std::memcpy(bin.data(), floats, sizeof floats);
    std::ofstream(dir / "tri.bin", std::ios::binary) << bin;
    std::filesystem::copy_file(png, dir / "tex.png",
                               std::filesystem::copy_options::overwrite_existing);
    std::ofstream(dir / "textured.gltf")
        << R"({"asset":{"version":"2.0"},"scene":0,)"
           R"("scenes":[{"nodes":[0]}],"nodes":[{"name":"Tri","mesh":0}],)"
           R"("meshes":[{"primitives":[{"attributes":{"POSITION":0,"TEXCOORD_0":1},"material":0}]}],)"
           R"("materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],)"
           R"("textures":[{"source":0}],"images":[{"uri":"tex.png"}],)"
           R"("buffers":[{"uri":"tri.bin","byteLength":60}],)"
           R"("bufferViews":[{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":24}],)"
           R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",)"
           R"("min":[0,0,0],"max":[1,1,0]},{"bufferView":1,"componentType":5126,"count":3,"type":"VEC2"}]})";
    std::ofstream(dir / "textured_scene.json")
        << R"({"format":"sg-scene","version":1,"nodes":[{"name":"M","model":"textured.gltf"}]})";
}

}  // namespace sg::test
