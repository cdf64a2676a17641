// render/asset_cache.hpp (private): GPU copies of shared CPU assets (geometry, images), keyed by
// the asset's address and a small variant number (sRGB or linear).
//
// Assets are immutable and shared (std::shared_ptr<const T>), so the address names the content
// for as long as the asset lives. The cache holds only a weak_ptr to each asset: it never keeps
// one alive, and an entry whose asset was freed is rebuilt if the address comes back for a new
// asset (the weak_ptr has expired then) and dropped by sweep().
//
// Pitfall: values are GL objects; get() and sweep() need the context current, and the cache must
// be destroyed while it still is.
#pragma once

#include <map>
#include <memory>
#include <utility>

namespace sg::render {

template <typename Asset, typename Value>
class AssetCache {
  public:
    // The value for (asset, variant), made by make() (returning std::unique_ptr<Value>) when
    // there is none yet or the one there belonged to a freed asset at the same address. The
    // reference stays valid until sweep() or clear() drops the entry.
    template <typename Make>
    Value& get(const std::shared_ptr<const Asset>& asset, int variant, Make&& make) {
        Entry& entry = entries_[Key{asset.get(), variant}];
        if (entry.value == nullptr || entry.owner.expired()) {
            entry.value.reset();  // free the stale GL objects before making new ones
            entry.value = make();
            entry.owner = asset;
        }
        return *entry.value;
    }

    // Drops the entries whose asset is gone. Cheap: one pass over the entries.
    void sweep() {
        for (auto it = entries_.begin(); it != entries_.end();) {
            it = it->second.owner.expired() || it->second.value == nullptr ? entries_.erase(it)
                                                                           : std::next(it);
        }
    }

    void clear() { entries_.clear(); }
    std::size_t size() const { return entries_.size(); }

  private:
    using Key = std::pair<const Asset*, int>;
    struct Entry {
        std::weak_ptr<const Asset> owner;
        std::unique_ptr<Value> value;
    };
    std::map<Key, Entry> entries_;
};

}  // namespace sg::render
