// Private: the vertex accessors of a model's primitives, decoded as the primitives ask for them.
//
// Exporters often give several primitives one vertex buffer and each primitive a range of its
// indices. An accessor that several primitives (or attributes) name is decoded and checked once,
// kept until its last use, and each use takes only the vertices its indices need, so such a
// model holds about one copy of its vertices rather than one per primitive. An accessor used once
// is decoded and handed over (moved). gltf_budget.cpp counts on all of this.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "io/gltf_accessor.hpp"
#include "io/gltf_validate.hpp"

namespace sg::gltf {

// Every component finite (the renderer draws nothing of a NaN vertex, the exporter refuses it),
// and for weights not negative (glTF 2.0 §3.7.3.3): checked in one branch-free pass, the first
// bad element looked for only when there is one.
template <typename V>
void checkVertexValues(const std::vector<V>& values, int accessor, std::string_view semantic,
                       const Context& context) {
    const bool weights = semantic == "WEIGHTS_0";
    const auto bad = [&](const V& v) {
        bool out = false;
        for (typename V::length_type c = 0; c < V::length(); ++c)
            out |= !std::isfinite(v[c]) || (weights && v[c] < 0.0f);
        return out;
    };
    bool any = false;
    for (const V& v : values)
        any |= bad(v);
    if (!any)
        return;
    const std::size_t e =
        std::size_t(std::find_if(values.begin(), values.end(), bad) - values.begin());
    bool allFinite = true;
    for (typename V::length_type c = 0; c < V::length(); ++c)
        allFinite = allFinite && std::isfinite(values[e][c]);
    context.fail(ptr("accessors", accessor),
                 std::string(semantic) + " element " + str(e) +
                     (allFinite ? " has a negative weight" : " is not finite"));
}

// The elements of `values` at `from`, in that order.
template <typename V>
std::vector<V> gathered(const std::vector<V>& values, const std::vector<std::uint32_t>& from) {
    std::vector<V> out;
    out.reserve(from.size());
    for (std::uint32_t i : from)
        out.push_back(values[i]);
    return out;
}

class VertexAccessors {
  public:
    VertexAccessors(const ParsedGltf& parsed, const SameGeometry& same, const Context& context)
        : parsed_(parsed),
          context_(context),
          uses_(vertexAccessorUses(parsed.model, same)),
          left_(uses_) {}

    // Whether the primitive shares a vertex accessor (then it keeps only the vertices it uses).
    bool shared(const tinygltf::Primitive& primitive) const {
        return sharesVertexAccessors(primitive, uses_);
    }

    // The accessor's elements as V (glm::vec2, vec3, vec4, or u16vec4 for joints), checked as
    // `semantic` (a message's name for them), all of them or those at `keep`. Each call is one
    // of the uses vertexAccessorUses() counted.
    template <typename V>
    std::vector<V> read(int accessor, std::string_view semantic,
                        const std::vector<std::uint32_t>* keep) {
        auto& decoded = std::get<std::map<int, std::vector<V>>>(decoded_);
        auto [found, first] = decoded.try_emplace(accessor);
        try {
            if (first)
                found->second = decode<V>(accessor);
            // Checked at its first use, and once more as weights if it was first something else
            // (a colour), since weights must not be negative either.
            if constexpr (!std::is_same_v<V, glm::u16vec4>) {
                const bool weights = semantic == "WEIGHTS_0";
                if (first || (weights && !checkedAsWeights_[std::size_t(accessor)])) {
                    checkVertexValues(found->second, accessor, semantic, context_);
                    checkedAsWeights_[std::size_t(accessor)] = weights;
                }
            }
        } catch (...) {
            decoded.erase(found);  // collecting, the next use decodes and reports it again
            throw;
        }
        const bool last = --left_[std::size_t(accessor)] <= 0;
        std::vector<V> out = keep != nullptr ? gathered(found->second, *keep)
                             : last          ? std::move(found->second)
                                             : found->second;
        if (last)
            decoded.erase(found);
        return out;
    }

  private:
    template <typename V>
    std::vector<V> decode(int accessor) const {
        if constexpr (std::is_same_v<V, glm::u16vec4>) {
            const std::vector<std::uint32_t> flat = readUints(parsed_, accessor, context_);
            std::vector<V> out(flat.size() / 4);
            for (std::size_t i = 0; i < out.size(); ++i)
                out[i] = V(flat[4 * i], flat[4 * i + 1], flat[4 * i + 2], flat[4 * i + 3]);
            return out;
        } else {
            return readVectors<V>(parsed_, accessor, context_);
        }
    }

    const ParsedGltf& parsed_;
    const Context& context_;
    const std::vector<int> uses_;  // per accessor: the reads in all
    std::vector<int> left_;        // and those still to come
    std::vector<bool> checkedAsWeights_ = std::vector<bool>(uses_.size(), false);
    std::tuple<std::map<int, std::vector<glm::vec2>>, std::map<int, std::vector<glm::vec3>>,
               std::map<int, std::vector<glm::vec4>>, std::map<int, std::vector<glm::u16vec4>>>
        decoded_;
};

}  // namespace sg::gltf
