// tests/gltf/gltf_builder.hpp: glTF files written by the tests themselves.
//
// A GltfBuilder holds the document as JSON (tests edit `doc` freely, also to break it) and one
// binary buffer that grows as accessors are added. gltf() writes the buffer as a base64 data URI
// (a self-contained .gltf text), glb() the binary container. Accessors are added from typed
// values, tightly packed unless a stride is given (then each element is padded to it, which is
// how interleaved-looking data is made without a second attribute).
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace sg::test {

class GltfBuilder {
  public:
    GltfBuilder();

    nlohmann::json doc;
    std::vector<std::uint8_t> bin;

    // Appends bytes (4-aligned) as a new bufferView; returns its index.
    int addView(const void* data, std::size_t bytes, std::size_t stride = 0);
    // An accessor over `values` (count = values.size() / components), component type by T unless
    // `componentType` is given.
    template <typename T>
    int addAccessor(const std::vector<T>& values, const std::string& type, bool normalized = false,
                    std::size_t stride = 0);
    int addNode(nlohmann::json node);  // appended to "nodes"; not a scene root by itself
    void addRoot(int node, int scene = 0);
    // A mesh of one primitive with these attributes (semantic -> accessor), optional indices.
    int addMesh(nlohmann::json attributes, int indices = -1, int mode = 4);
    // A triangle at z = 0: POSITION (0,0,0), (1,0,0), (0,1,0); returns the mesh index.
    int addTriangleMesh();

    std::string gltf() const;
    std::vector<std::uint8_t> glb() const;
};

std::string base64(const std::uint8_t* data, std::size_t size);

template <typename T>
int componentTypeOf() {
    if constexpr (std::is_same_v<T, float>)
        return 5126;
    else if constexpr (std::is_same_v<T, std::uint32_t>)
        return 5125;
    else if constexpr (std::is_same_v<T, std::uint16_t>)
        return 5123;
    else if constexpr (std::is_same_v<T, std::int16_t>)
        return 5122;
    else if constexpr (std::is_same_v<T, std::uint8_t>)
        return 5121;
    else
        return 5120;
}

inline int componentsOf(const std::string& type) {
    if (type == "SCALAR")
        return 1;
    if (type == "VEC2")
        return 2;
    if (type == "VEC3")
        return 3;
    if (type == "VEC4" || type == "MAT2")
        return 4;
    if (type == "MAT3")
        return 9;
    return 16;
}

template <typename T>
int GltfBuilder::addAccessor(const std::vector<T>& values, const std::string& type, bool normalized,
                             std::size_t stride) {
    const std::size_t n = std::size_t(componentsOf(type));
    const std::size_t element = n * sizeof(T);
    std::vector<std::uint8_t> bytes;
    const std::size_t step = stride != 0 ? stride : element;
    const std::size_t count = values.size() / n;
    bytes.resize(count == 0 ? 0 : (count - 1) * step + element, 0xEE);
    for (std::size_t e = 0; e < count; ++e)
        std::memcpy(bytes.data() + e * step, values.data() + e * n, element);
    const int view = addView(bytes.data(), bytes.size(), stride);
    nlohmann::json accessor = {{"bufferView", view},
                               {"componentType", componentTypeOf<T>()},
                               {"count", count},
                               {"type", type}};
    if (normalized)
        accessor["normalized"] = true;
    doc["accessors"].push_back(accessor);
    return int(doc["accessors"].size()) - 1;
}

}  // namespace sg::test
