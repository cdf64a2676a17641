// TransformTree: world matrices. Recording moves, the update pass, and world reads in between.
//
// The invariant: for every live node with no moved node at or above it, world_[d] equals
// multiply(world_[preorder_[d].parent], compose(local TRS)) exactly. A move only records the node's
// dense index in dirty_; update() visits the recorded indices in preorder and recomputes each
// one's subtree range once (a range already covered by an earlier one is skipped), so the work is
// the size of the moved subtrees.
//
// Threads: in preorder, the only nodes at or after a split index s whose parents lie before s are
// the ancestors of s. So computing the ancestors of each split point first makes the parts between
// split points independent: any thread may run any part (UpdateWorkers hands them out), with no
// barrier and no shared writes, and the result is the same bits as on one thread.

#include <algorithm>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "scene/affine.hpp"
#include "scene/dirty_set.hpp"
#include "scene/update_workers.hpp"
#include "sg/core/error.hpp"
#include "sg/scene/transform_tree.hpp"

namespace sg {

bool TransformTree::pendingAt(std::uint32_t id) const {
    if (dirty_.empty())
        return false;
    for (std::uint32_t x = id; x != kRootId; x = nodes_[x].parent) {
        if (dirty_.contains(nodes_[x].dense))
            return true;
    }
    return false;
}

// With nothing pending at or above id, the cached matrix. Otherwise the chain is composed from
// the topmost moved ancestor down, with update()'s arithmetic, so the result is bit-identical to
// what update() will cache.
affine::Affine TransformTree::worldOf(std::uint32_t id) const {
    if (dirty_.empty())
        return world_[nodes_[id].dense];
    std::uint32_t top = kNone;
    std::size_t length = 0;
    for (std::uint32_t x = id, depth = 1; x != kRootId; x = nodes_[x].parent, ++depth) {
        if (dirty_.contains(nodes_[x].dense)) {
            top = x;
            length = depth;
        }
    }
    if (top == kNone)
        return world_[nodes_[id].dense];

    std::vector<std::uint32_t> chain(length);  // dense indices, id first
    std::uint32_t x = id;
    for (std::size_t i = 0; i < length; ++i, x = nodes_[x].parent)
        chain[i] = nodes_[x].dense;
    affine::Affine world = world_[nodes_[x].dense];  // x: the parent of top, up to date
    for (std::size_t i = length; i-- > 0;) {
        const std::uint32_t d = chain[i];
        world = affine::multiply(
            world, affine::compose(local_[d].position, local_[d].rotation, local_[d].scale));
    }
    return world;
}

// Unity's world rotation: the product of the local rotations up the chain. O(depth).
glm::quat TransformTree::worldRotationOf(std::uint32_t id) const {
    glm::quat rotation = local_[nodes_[id].dense].rotation;
    for (std::uint32_t x = nodes_[id].parent; x != kRootId; x = nodes_[x].parent) {
        rotation = local_[nodes_[x].dense].rotation * rotation;
    }
    return glm::normalize(rotation);
}

affine::Affine TransformTree::inverseWorldOf(std::uint32_t id, const char* where) const {
    affine::Affine inverse;
    if (!affine::invert(worldOf(id), inverse)) {
        throw Error(ErrorCode::InvalidArgument, std::string(where) + ": the world matrix of " +
                                                    describe(id) +
                                                    " is singular (a zero scale at or above it)");
    }
    return inverse;
}

glm::vec3 TransformTree::localPositionFor(std::uint32_t id, const glm::vec3& world,
                                          const char* where) const {
    const std::uint32_t parent = nodes_[id].parent;
    if (parent == kRootId)
        return world;
    return affine::transformPoint(inverseWorldOf(parent, where), world);
}

glm::quat TransformTree::localRotationFor(std::uint32_t id, const glm::quat& world) const {
    const std::uint32_t parent = nodes_[id].parent;
    if (parent == kRootId)
        return world;
    return glm::normalize(glm::inverse(worldRotationOf(parent)) * world);
}

namespace {

// Both cache lines of a record that may straddle two (40 and 48 bytes at 8- and 16-byte steps).
template <int Write, typename T>
void prefetchRecord(const T* record) {
    static_assert(sizeof(T) <= 64);
    __builtin_prefetch(record, Write);
    __builtin_prefetch(reinterpret_cast<const char*>(record) + sizeof(T) - 1, Write);
}

}  // namespace

// The hot loop, over `count` [begin, end) pairs. Each node's parent comes earlier in its span or
// lies before it, already current. Long spans stream and the hardware prefetches them; short
// ones (a dirty frame: scattered single nodes) are independent cache misses that no prefetcher
// can guess, so their lines are requested ahead: the Preorder entry, which names the parent,
// 2 * kAhead spans ahead, then the local TRS, the world matrix and the parent's world matrix
// kAhead spans ahead.
void TransformTree::computeSpans(const std::uint32_t* bounds, std::size_t count) {
    const LocalTrs* __restrict local = local_.data();
    const Preorder* __restrict preorder = preorder_.data();
    affine::Affine* world = world_.data();
    constexpr std::size_t kAhead = 8;
    for (std::size_t s = 0; s < count; ++s) {
        if (s + 2 * kAhead < count)
            __builtin_prefetch(&preorder[bounds[2 * (s + 2 * kAhead)]]);
        if (s + kAhead < count) {
            const std::uint32_t next = bounds[2 * (s + kAhead)];
            prefetchRecord<0>(&local[next]);
            prefetchRecord<1>(&world[next]);
            prefetchRecord<0>(&world[preorder[next].parent]);
        }
        for (std::uint32_t d = bounds[2 * s], end = bounds[2 * s + 1]; d < end; ++d) {
            const affine::Affine m =
                affine::compose(local[d].position, local[d].rotation, local[d].scale);
            world[d] = affine::multiply(world[preorder[d].parent], m);
        }
    }
}

namespace {

// More parts than threads, so that a worker that wakes late still finds some left.
constexpr std::size_t kPartsPerThread = 4;

// Scattered nodes (a dirty frame) count like streamed ones: a second thread did not make them
// faster on the machine this was measured on (docs/performance.md), so only the matrices count.
unsigned threadsFor(const TransformUpdateOptions& options, std::size_t work) {
    const std::size_t perThread = std::max<std::size_t>(1, options.minNodesPerThread);
    if (work < 2 * perThread)
        return 1;  // before asking the system anything: small updates
    unsigned available = options.maxThreads;
    if (available == 0) {
        // hardware_concurrency() reads sysfs (some 15 us, more than a small scene's update): once.
        static const unsigned hardware = std::clamp(std::thread::hardware_concurrency(), 1u, 8u);
        available = hardware;
    }
    return unsigned(std::clamp<std::size_t>(work / perThread, 1, available));
}

// Appends [begin, end) minus the (sorted) indices in `skip` to `out` as [begin, end) pairs.
void appendWithout(std::vector<std::uint32_t>& out, std::uint32_t begin, std::uint32_t end,
                   const std::vector<std::uint32_t>& skip) {
    auto s = std::lower_bound(skip.begin(), skip.end(), begin);
    for (; s != skip.end() && *s < end; ++s) {
        if (*s > begin) {
            out.push_back(begin);
            out.push_back(*s);
        }
        begin = *s + 1;
    }
    if (begin < end) {
        out.push_back(begin);
        out.push_back(end);
    }
}

}  // namespace

// bounds holds [begin, end) pairs in ascending order, `work` their total length.
void TransformTree::computeRanges(const std::vector<std::uint32_t>& bounds, std::size_t work) {
    stats_.ranges = bounds.size() / 2;
    stats_.recomputed = work;
    stats_.threads = 1;
    const unsigned threads = threadsFor(options_, work);

    // Split points at equal shares of the work, and the ancestors of each one inside its range.
    // A deep chain has too many such ancestors to gain anything: then fewer parts (one per
    // thread), and if even those have too many, stay on one thread.
    std::vector<std::uint32_t> splits, ancestors;
    const std::size_t ancestorLimit = work / (4 * threads);
    const auto split = [&](std::size_t parts) {
        splits.clear();
        ancestors.clear();
        std::size_t done = 0, range = 0;
        for (std::size_t t = 1; t < parts && ancestors.size() <= ancestorLimit; ++t) {
            const std::size_t target = work * t / parts;
            while (done + (bounds[range + 1] - bounds[range]) <= target) {
                done += bounds[range + 1] - bounds[range];
                range += 2;
            }
            const std::uint32_t begin = bounds[range];
            const std::uint32_t at = begin + std::uint32_t(target - done);
            splits.push_back(at);
            for (std::uint32_t p = preorder_[at].parent; p >= begin && at != begin;
                 p = preorder_[p].parent) {
                ancestors.push_back(p);
                if (ancestors.size() > ancestorLimit || p == 0)
                    break;
            }
        }
        if (ancestors.size() > ancestorLimit)
            splits.clear();
        return !splits.empty();
    };
    if (threads > 1 && !split(std::size_t(threads) * kPartsPerThread))
        split(threads);
    if (splits.empty()) {
        computeSpans(bounds.data(), bounds.size() / 2);
        return;
    }

    std::sort(ancestors.begin(), ancestors.end());
    ancestors.erase(std::unique(ancestors.begin(), ancestors.end()), ancestors.end());
    for (const std::uint32_t a : ancestors) {
        const std::uint32_t one[2] = {a, a + 1};
        computeSpans(one, 1);
    }

    // Part t is the ranges between splits[t - 1] and splits[t], without the ancestors.
    std::vector<std::vector<std::uint32_t>> spans(splits.size() + 1);
    std::size_t t = 0;
    for (std::size_t r = 0; r < bounds.size(); r += 2) {
        std::uint32_t begin = bounds[r];
        const std::uint32_t end = bounds[r + 1];
        while (t < splits.size() && splits[t] < end) {
            appendWithout(spans[t], begin, std::max(begin, splits[t]), ancestors);
            begin = std::max(begin, splits[t]);
            ++t;
        }
        appendWithout(spans[t], begin, end, ancestors);
    }
    if (!workers_ || workers_->workers() + 1 < threads)
        workers_ = std::make_unique<UpdateWorkers>(threads - 1);
    struct Job {
        TransformTree* tree;
        const std::vector<std::vector<std::uint32_t>>* spans;
    } job{this, &spans};
    workers_->run(
        spans.size(),
        [](void* context, std::size_t part) {
            const Job& j = *static_cast<const Job*>(context);
            const std::vector<std::uint32_t>& span = (*j.spans)[part];
            j.tree->computeSpans(span.data(), span.size() / 2);
        },
        &job);
    stats_.threads = threads;
}

void TransformTree::update() {
    stats_ = {};
    stats_.relayout = layoutStale_;
    ensureLayout();
    if (dirty_.empty())
        return;

    // Moved nodes in preorder; a subtree inside the previous range is already covered, a range
    // starting where the previous one ends extends it. Listed first, so that each node's
    // Preorder entry (a cache miss when the moves are scattered) is requested a few nodes ahead.
    moved_.clear();
    dirty_.consume([&](std::uint32_t d) { moved_.push_back(d); });
    scratch_.clear();
    std::size_t work = 0;
    constexpr std::size_t kAhead = 16;
    for (std::size_t i = 0; i < moved_.size(); ++i) {
        if (i + kAhead < moved_.size())
            __builtin_prefetch(&preorder_[moved_[i + kAhead]]);
        const std::uint32_t d = moved_[i];
        if (!scratch_.empty() && d < scratch_.back())
            continue;
        const std::uint32_t end = d + preorder_[d].size;
        if (!scratch_.empty() && scratch_.back() == d) {
            scratch_.back() = end;
        } else {
            scratch_.push_back(d);
            scratch_.push_back(end);
        }
        work += end - d;
    }
    for (std::size_t r = 0; r < scratch_.size(); r += 2) {
        if (scratch_[r + 1] - scratch_[r] == 1) {
            changed_[scratch_[r]] = true;  // the common case in a dirty frame: no fill call
        } else {
            std::fill(changed_.begin() + scratch_[r], changed_.begin() + scratch_[r + 1], true);
        }
    }
    computeRanges(scratch_, work);
}

void TransformTree::updateAll() {
    stats_ = {};
    stats_.relayout = layoutStale_;
    ensureLayout();
    std::uint32_t covered = 0;
    dirty_.consume([&](std::uint32_t d) {
        if (d < covered)
            return;
        covered = d + preorder_[d].size;
        std::fill(changed_.begin() + d, changed_.begin() + covered, true);
    });
    const std::uint32_t end = std::uint32_t(denseId_.size());
    if (end <= 1)
        return;
    scratch_.assign({1u, end});
    computeRanges(scratch_, end - 1);
}

}  // namespace sg
