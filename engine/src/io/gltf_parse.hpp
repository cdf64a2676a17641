// Private: the first stage of the glTF import: bytes to a tinygltf::Model, with the checks that
// must happen before tinygltf sees the bytes (GLB header and chunks, JSON nesting depth, where
// external files may come from and how large they may be).
//
// Images are not decoded here: tinygltf hands us the encoded bytes of URI images (kept in
// `imageBytes`) and the bytes of bufferView images are taken only after the validator has checked
// the view, because tinygltf would pass an unchecked pointer into the buffer.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "io/gltf_context.hpp"

namespace sg::gltf {

struct ParsedGltf {
    tinygltf::Model model;
    std::vector<std::vector<std::uint8_t>> imageBytes;  // per image (empty for bufferView ones)
};

// IoError "<function>(): cannot open '<path>': <reason>" or a size over kMaxGltfFileBytes.
std::vector<std::uint8_t> readWholeFile(const std::filesystem::path& path, const char* function);

ParsedGltf parseGltf(std::span<const std::uint8_t> bytes, const Context& context);

}  // namespace sg::gltf
