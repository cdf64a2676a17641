// sg/scene/component_store.hpp: per-node data of one kind (meshes, cameras, lights), keyed by
// TransformHandle and kept in dense arrays so renderers walk them linearly.
//
// At most one component of a kind per node. remove() swaps the last element into the hole, so
// the order of iteration is not the hierarchy order and changes on removal.
// Pitfalls: the store does not check handles (a Scene removes the components of the nodes it
// destroys); pointers and references from set() and find() and the spans are invalidated by
// set() of a new node and by remove().
#pragma once

#include <cstddef>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

#include "sg/scene/transform_handle.hpp"

namespace sg {

template <typename T>
class ComponentStore {
  public:
    // Adds or replaces the node's component; returns the stored value. If it throws (out of
    // memory), the store is unchanged.
    T& set(TransformHandle node, T value) {
        auto [it, inserted] = index_.try_emplace(node, values_.size());
        if (!inserted)
            return values_[it->second] = std::move(value);
        try {
            handles_.push_back(node);
            values_.push_back(std::move(value));
            ++layoutChanges_;
        } catch (...) {
            if (handles_.size() > values_.size())
                handles_.pop_back();
            index_.erase(node);
            throw;
        }
        return values_.back();
    }
    T* find(TransformHandle node) {
        auto it = index_.find(node);
        return it == index_.end() ? nullptr : &values_[it->second];
    }
    const T* find(TransformHandle node) const {
        auto it = index_.find(node);
        return it == index_.end() ? nullptr : &values_[it->second];
    }
    bool remove(TransformHandle node) {
        auto it = index_.find(node);
        if (it == index_.end())
            return false;
        const std::size_t hole = it->second, last = values_.size() - 1;
        index_.erase(it);
        if (hole != last) {
            values_[hole] = std::move(values_[last]);
            handles_[hole] = handles_[last];
            index_.find(handles_[hole])->second = hole;
        }
        values_.pop_back();
        handles_.pop_back();
        ++layoutChanges_;
        return true;
    }

    std::size_t size() const { return values_.size(); }
    bool empty() const { return values_.empty(); }
    // Parallel arrays: handles()[i] owns values()[i].
    std::span<const TransformHandle> handles() const { return handles_; }
    std::span<T> values() { return values_; }
    std::span<const T> values() const { return values_; }
    // Counts the set() calls of new nodes and the remove() calls, the changes that invalidate the
    // spans: a walk over them compares it before and after each step.
    std::size_t layoutChanges() const { return layoutChanges_; }

  private:
    std::vector<T> values_;
    std::vector<TransformHandle> handles_;
    std::unordered_map<TransformHandle, std::size_t> index_;
    std::size_t layoutChanges_ = 0;
};

}  // namespace sg
