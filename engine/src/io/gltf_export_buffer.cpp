#include "io/gltf_export_buffer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <string>

namespace sg::gltfexport {

double jsonNumber(float value) {
    char text[32];
    const auto written = std::to_chars(text, text + sizeof text, value);
    double out = 0.0;
    std::from_chars(text, written.ptr, out);
    return out;
}

Json jsonNumbers(std::span<const float> values) {
    Json out = Json::array();
    for (float v : values)
        out.push_back(jsonNumber(v));
    return out;
}

glm::quat unitQuaternion(const glm::quat& q) {
    const glm::dquat d(q);
    const double norm = std::sqrt(glm::dot(d, d));
    if (std::abs(norm - 1.0) <= 1e-6)
        return q;
    const glm::dquat u = d / norm;
    return glm::quat(float(u.w), float(u.x), float(u.y), float(u.z));
}

int BufferBuilder::addView(std::span<const std::uint8_t> bytes, int target) {
    bytes_.resize((bytes_.size() + 3) & ~std::size_t(3), 0);
    const std::size_t offset = bytes_.size();
    bytes_.insert(bytes_.end(), bytes.begin(), bytes.end());
    Json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes.size()}};
    if (target != 0)
        view["target"] = target;
    bufferViews_.push_back(std::move(view));
    return int(bufferViews_.size() - 1);
}

int BufferBuilder::addAccessor(int view, int componentType, std::size_t count,
                               std::string_view type) {
    accessors_.push_back({{"bufferView", view},
                          {"componentType", componentType},
                          {"count", count},
                          {"type", std::string(type)}});
    return int(accessors_.size() - 1);
}

int BufferBuilder::addFloats(std::span<const float> values, std::size_t components,
                             std::string_view type, int target, bool withBounds) {
    const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(values.data()),
                                              values.size_bytes());
    const int accessor =
        addAccessor(addView(bytes, target), kFloat, values.size() / components, type);
    if (withBounds && !values.empty()) {
        std::vector<float> lo(values.begin(), values.begin() + std::ptrdiff_t(components));
        std::vector<float> hi = lo;
        for (std::size_t i = components; i < values.size(); i += components) {
            for (std::size_t c = 0; c < components; ++c) {
                lo[c] = std::min(lo[c], values[i + c]);
                hi[c] = std::max(hi[c], values[i + c]);
            }
        }
        accessors_.back()["min"] = jsonNumbers(lo);
        accessors_.back()["max"] = jsonNumbers(hi);
    }
    return accessor;
}

int BufferBuilder::addIndices(std::span<const std::uint32_t> indices, std::size_t vertexCount) {
    if (vertexCount <= std::numeric_limits<std::uint16_t>::max()) {
        std::vector<std::uint16_t> narrow(indices.begin(), indices.end());
        const std::span<const std::uint8_t> bytes(
            reinterpret_cast<const std::uint8_t*>(narrow.data()), narrow.size() * 2);
        return addAccessor(addView(bytes, kElementArrayBuffer), kUnsignedShort, indices.size(),
                           "SCALAR");
    }
    const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(indices.data()),
                                              indices.size_bytes());
    return addAccessor(addView(bytes, kElementArrayBuffer), kUnsignedInt, indices.size(), "SCALAR");
}

int BufferBuilder::addUnsignedShort4(std::span<const std::uint16_t> values) {
    const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(values.data()),
                                              values.size_bytes());
    return addAccessor(addView(bytes, kArrayBuffer), kUnsignedShort, values.size() / 4, "VEC4");
}

}  // namespace sg::gltfexport
