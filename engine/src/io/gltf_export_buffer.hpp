// Private: the glTF writer's binary buffer, with its bufferViews and accessors.
//
// Every bufferView starts on a 4-byte boundary (glTF requires accessor offsets to be multiples of
// their component size, and 4 covers every type written here) and holds one accessor, tightly
// packed, so no byteStride is needed. Accessors carry min and max when glTF requires them
// (POSITION, animation inputs) and when asked.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

namespace sg::gltfexport {

using Json = nlohmann::ordered_json;

// glTF's enums.
inline constexpr int kFloat = 5126;
inline constexpr int kUnsignedShort = 5123;
inline constexpr int kUnsignedInt = 5125;
inline constexpr int kArrayBuffer = 34962;
inline constexpr int kElementArrayBuffer = 34963;

// The float as the shortest decimal that reads back as the same float, held as the double of
// that decimal: nlohmann prints doubles in their shortest form, so 0.1f prints as 0.1, not as
// 0.10000000149011612, and still parses back to exactly 0.1f.
double jsonNumber(float value);
Json jsonNumbers(std::span<const float> values);

// glTF wants a unit quaternion (validators allow about 1e-5 of slack). Transforms store theirs
// normalized in float, and those are written as stored, so an importer reads back the very
// numbers; only one further from unit than float rounding explains (a hand-made BakedTrack) is
// normalized, in double.
glm::quat unitQuaternion(const glm::quat& q);

class BufferBuilder {
  public:
    // Appends the bytes as a new bufferView (padded to 4 bytes first); target 0 means none.
    int addView(std::span<const std::uint8_t> bytes, int target = 0);

    // An accessor over `count` elements of `components` floats each (type "SCALAR", "VEC2",
    // "VEC3", "VEC4" or "MAT4"), values.size() == count * components. With withBounds, min and
    // max per component.
    int addFloats(std::span<const float> values, std::size_t components, std::string_view type,
                  int target, bool withBounds);
    // Indices as unsigned short when every index fits below 65535 (glTF reserves the maximum
    // value of the type for primitive restart), else unsigned int.
    int addIndices(std::span<const std::uint32_t> indices, std::size_t vertexCount);
    // Four unsigned shorts per element (JOINTS_0).
    int addUnsignedShort4(std::span<const std::uint16_t> values);

    bool empty() const { return bytes_.empty(); }
    const std::vector<std::uint8_t>& bytes() const { return bytes_; }
    Json takeBufferViews() { return std::move(bufferViews_); }
    Json takeAccessors() { return std::move(accessors_); }

  private:
    int addAccessor(int view, int componentType, std::size_t count, std::string_view type);

    std::vector<std::uint8_t> bytes_;
    Json bufferViews_ = Json::array();
    Json accessors_ = Json::array();
};

// The float values of a vector of glm vectors (or matrices), without a copy.
template <typename V>
std::span<const float> floatsOf(const std::vector<V>& values) {
    static_assert(sizeof(V) % sizeof(float) == 0);
    return {reinterpret_cast<const float*>(values.data()),
            values.size() * (sizeof(V) / sizeof(float))};
}

}  // namespace sg::gltfexport
