// Private: reading glTF accessors (validated by validateModel) into flat arrays.
//
// Every component type is read, interleaved (byteStride) or packed, with matrix columns padded
// as glTF pads them; normalized integers become floats in [0, 1] or [-1, 1] by glTF's formulas
// (max(c / 127, -1) for bytes); an accessor without a bufferView starts as zeros; sparse values
// are applied last. The sparse indices are checked here, where they are first read: strictly
// increasing and below the accessor's count.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include <tiny_gltf.h>
#include <glm/gtc/type_ptr.hpp>

#include "io/gltf_context.hpp"
#include "io/gltf_validate.hpp"

namespace sg::gltf {

// count * components values, element after element.
std::vector<float> readFloats(const tinygltf::Model& model, int accessor, const Context& context);
// Integer components as they are stored (for indices and joints; validated as integers).
std::vector<std::uint32_t> readUints(const tinygltf::Model& model, int accessor,
                                     const Context& context);

// The accessor's elements into out[e * width ...]: the first min(components, width) floats of
// each; the rest of an element is left as the caller filled it. out holds count * width floats.
void readFloatsInto(const tinygltf::Model& model, int accessor, const Context& context, float* out,
                    std::size_t width);

// One glm float vector per element, written straight into the result (no intermediate array):
// a packed float accessor of the same width is one memcpy. Components the file lacks (COLOR_0
// stored as VEC3 read into vec4) are 1, so RGB colours get alpha 1.
template <typename V>
std::vector<V> readVectors(const tinygltf::Model& model, int accessor, const Context& context) {
    static_assert(sizeof(V) == V::length() * sizeof(float), "read as a flat array of floats");
    const tinygltf::Accessor& source = model.accessors[std::size_t(accessor)];
    const std::size_t width = std::size_t(V::length());
    V fill(0.0f);
    for (std::size_t c = std::min(width, componentCount(source.type)); c < width; ++c)
        fill[typename V::length_type(c)] = 1.0f;
    std::vector<V> out(source.count, fill);
    if (!out.empty())
        readFloatsInto(model, accessor, context, glm::value_ptr(out.front()), width);
    return out;
}

}  // namespace sg::gltf
