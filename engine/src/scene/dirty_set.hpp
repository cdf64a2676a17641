// Private: TransformTree::DirtySet, the set of dense indices whose world matrix is out of date.
//
// Two levels of 64-bit words: bits_ has one bit per dense index, summary_ one bit per word of
// bits_. Taking the members therefore reads N / 4096 summary words plus one word per member group,
// and hands out members already sorted, which is the order update() needs (parents before
// children).
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <vector>

#include "sg/scene/transform_tree.hpp"

namespace sg {

inline void TransformTree::DirtySet::grow(std::size_t size) {
    const std::size_t words = (size + 63) / 64;
    if (words > bits_.size()) {
        // The summary first: if the bits then cannot grow, a longer summary is harmless.
        summary_.resize((words + 63) / 64, 0);
        bits_.resize(words, 0);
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

// Summary word s's bits for the words in [begin, end).
inline std::uint64_t TransformTree::DirtySet::summaryMask(std::size_t s, std::size_t begin,
                                                          std::size_t end) {
    const std::size_t lo = std::max(begin, s * 64) - s * 64,
                      hi = std::min(end, s * 64 + 64) - s * 64;
    const std::uint64_t below = hi == 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << hi) - 1;
    return below & ~((std::uint64_t(1) << lo) - 1);
}

// Writes the members in words [begin, end) to out (room for them plus one), clears those words
// and returns the end of what it wrote. Summary bits stay: neighbouring ranges share their words.
inline std::uint32_t* TransformTree::DirtySet::takeWords(std::size_t begin, std::size_t end,
                                                         std::uint32_t* out) {
    for (std::size_t s = begin / 64; s * 64 < end; ++s) {
        std::uint64_t summary = summary_[s] & summaryMask(s, begin, end);
        while (summary != 0) {
            const std::size_t w = s * 64 + std::size_t(std::countr_zero(summary));
            summary &= summary - 1;
            std::uint64_t word = bits_[w];
            bits_[w] = 0;
            const std::uint32_t base = std::uint32_t(w * 64);
            out[0] = base + std::uint32_t(std::countr_zero(word));  // an emptied word: overwritten
            out += word != 0;
            word &= word - 1;
            while (word != 0) {
                *out++ = base + std::uint32_t(std::countr_zero(word));
                word &= word - 1;
            }
        }
    }
    return out;
}

inline std::size_t TransformTree::DirtySet::takeWords(std::size_t begin, std::size_t end,
                                                      std::vector<std::uint32_t>& members) {
    const std::size_t room = std::min(count_, (end - begin) * 64) + 1;
    if (members.size() < room)
        members.resize(room);  // kept at its largest: resizing would zero what is overwritten
    return std::size_t(takeWords(begin, end, members.data()) - members.data());
}

inline void TransformTree::DirtySet::endTakes() {
    std::fill(summary_.begin(), summary_.end(), 0);
    count_ = 0;
}

inline std::uint32_t TransformTree::DirtySet::firstInWords(std::size_t begin,
                                                           std::size_t end) const {
    for (std::size_t s = begin / 64; s * 64 < end; ++s) {
        std::uint64_t summary = summary_[s] & summaryMask(s, begin, end);
        for (; summary != 0; summary &= summary - 1) {
            const std::size_t w = s * 64 + std::size_t(std::countr_zero(summary));
            if (bits_[w] != 0)
                return std::uint32_t(w * 64) + std::uint32_t(std::countr_zero(bits_[w]));
        }
    }
    return kNone;
}

inline void TransformTree::DirtySet::splitWords(std::size_t parts,
                                                std::vector<std::size_t>& starts) const {
    std::size_t total = 0;
    for (const std::uint64_t summary : summary_)
        total += std::size_t(std::popcount(summary));
    starts.assign(1, 0);
    std::size_t seen = 0;  // non-empty words before summary word s
    for (std::size_t s = 0; s < summary_.size() && starts.size() < parts; ++s) {
        std::uint64_t summary = summary_[s];
        const std::size_t here = std::size_t(std::popcount(summary));
        std::size_t dropped = 0;  // of summary's bits
        while (starts.size() < parts) {
            // Part t starts at non-empty word number total * t / parts.
            const std::size_t target = total * starts.size() / parts;
            if (target >= seen + here)
                break;
            for (; seen + dropped < target; ++dropped)
                summary &= summary - 1;
            const std::size_t word = s * 64 + std::size_t(std::countr_zero(summary));
            starts.push_back(std::max(starts.back(), word));
        }
        seen += here;
    }
    starts.resize(parts, words());
}

inline void TransformTree::markMoved(std::uint32_t id) {
    dirty_.insert(nodes_[id].dense);
    if (dirty_.size() == threadedMoves_) [[unlikely]]
        expectThreadedUpdate();
}

inline std::size_t TransformTree::DirtySet::memoryBytes() const {
    return (bits_.capacity() + summary_.capacity()) * sizeof(std::uint64_t);
}

}  // namespace sg
