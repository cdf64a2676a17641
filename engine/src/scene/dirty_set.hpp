// Private: TransformTree::DirtySet, the set of dense indices whose world matrix is out of date.
//
// Two levels of 64-bit words: bits_ has one bit per dense index, summary_ one bit per word of
// bits_. take() therefore reads N / 4096 summary words plus one word per member group, and
// hands out members already sorted, which is the order update() needs (parents before children).
#pragma once

#include <bit>
#include <cstdint>
#include <vector>

#include "sg/scene/transform_tree.hpp"

namespace sg {

inline void TransformTree::DirtySet::grow(std::size_t size) {
    const std::size_t words = (size + 63) / 64;
    if (words > bits_.size()) {
        bits_.resize(words, 0);
        summary_.resize((words + 63) / 64, 0);
    }
}

inline bool TransformTree::DirtySet::contains(std::uint32_t index) const {
    return (bits_[index >> 6] >> (index & 63)) & 1u;
}

inline void TransformTree::DirtySet::insert(std::uint32_t index) {
    std::uint64_t& word = bits_[index >> 6];
    const std::uint64_t bit = std::uint64_t(1) << (index & 63);
    if (word & bit)
        return;
    word |= bit;
    summary_[index >> 12] |= std::uint64_t(1) << ((index >> 6) & 63);
    ++count_;
}

// Leaves the summary bit set even if the word empties: take() tolerates empty words.
inline void TransformTree::DirtySet::erase(std::uint32_t index) {
    std::uint64_t& word = bits_[index >> 6];
    const std::uint64_t bit = std::uint64_t(1) << (index & 63);
    if (!(word & bit))
        return;
    word &= ~bit;
    --count_;
}

inline void TransformTree::DirtySet::take(std::vector<std::uint32_t>& members) {
    members.resize(count_ + 4);
    std::uint32_t* out = members.data();
    for (std::size_t s = 0; s < summary_.size(); ++s) {
        std::uint64_t summary = summary_[s];
        summary_[s] = 0;
        while (summary != 0) {
            const std::size_t w = s * 64 + std::size_t(std::countr_zero(summary));
            summary &= summary - 1;
            std::uint64_t word = bits_[w];
            bits_[w] = 0;
            const std::uint32_t base = std::uint32_t(w * 64);
            out[0] = base + std::uint32_t(std::countr_zero(word));
            out += word != 0;
            word &= word - 1;
            while (word != 0) {
                *out++ = base + std::uint32_t(std::countr_zero(word));
                word &= word - 1;
            }
        }
    }
    members.resize(count_);
    count_ = 0;
}

inline void TransformTree::markMoved(std::uint32_t id) {
    dirty_.insert(nodes_[id].dense);
}

inline std::size_t TransformTree::DirtySet::memoryBytes() const {
    return (bits_.capacity() + summary_.capacity()) * sizeof(std::uint64_t);
}

}  // namespace sg
