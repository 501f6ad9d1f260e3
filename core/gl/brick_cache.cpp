#include "core/gl/brick_cache.h"

#include <algorithm>

namespace cornrow::core::gl {

GLuint BrickCache::get(const Key& key, std::size_t bytes, const std::function<TextureName()>& upload)
{
    if (const auto it = index_.find(key); it != index_.end()) {
        lru_.splice(lru_.begin(), lru_, it->second);
        return it->second->texture.name();
    }
    // Make room: the least recently used first, never another texture of the same brick.
    for (auto it = lru_.end(); resident_ + bytes > budget_ && it != lru_.begin();) {
        --it;
        if (it->key.brick == key.brick)
            continue;
        resident_ -= it->bytes;
        index_.erase(it->key);
        it = lru_.erase(it);
    }
    lru_.push_front({key, upload(), bytes});
    index_[key] = lru_.begin();
    resident_ += bytes;
    peak_ = std::max(peak_, resident_);
    ++uploads_;
    uploadedBytes_ += bytes;
    return lru_.front().texture.name();
}

void BrickCache::clear()
{
    index_.clear();
    lru_.clear();
    resident_ = 0;
}

}  // namespace cornrow::core::gl
