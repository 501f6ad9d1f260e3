#include "core/gl/brick_cache.h"

#include <algorithm>

#include <malloc.h>

namespace cornrow::core::gl {

GLuint BrickCache::get(const Key& key, std::size_t bytes, const Shape& shape,
                       const std::function<TextureName(TextureName reuse)>& upload)
{
    if (const auto it = index_.find(key); it != index_.end()) {
        lru_.splice(lru_.begin(), lru_, it->second);
        return it->second->texture.name();
    }
    // Make room: the least recently used first, never another texture of the same brick. The
    // draws queued so far may still read the textures that go: finished first, so that the driver
    // lets them go now rather than at the frame's end (llvmpipe held every brick of a streamed
    // frame until then: 3.8 GB resident for a 512 MiB budget).
    if (resident_ + bytes > budget_ && !lru_.empty())
        glFinish();
    TextureName reuse;
    bool evicted = false;
    for (auto it = lru_.end(); resident_ + bytes > budget_ && it != lru_.begin();) {
        --it;
        if (it->key.brick == key.brick)
            continue;
        resident_ -= it->bytes;
        evicted = true;
        if (!reuse.name() && it->shape == shape)
            reuse = std::move(it->texture);
        index_.erase(it->key);
        it = lru_.erase(it);
    }
    lru_.push_front({key, upload(std::move(reuse)), bytes, shape});
    // Streaming: the texels cut for each brick come and go in the driver's and our threads' heaps,
    // whose free pages glibc keeps resident unless asked. Asked once an eighth of the budget has
    // streamed since (1024^3 uint16 through 512 MiB: 2.0 GB resident without; after every brick
    // 1.10 GB, but the frame took 2.4 times as long).
    if (evicted && uploadedBytes_ + bytes - trimmedAt_ >= budget_ / 8) {
        malloc_trim(0);
        trimmedAt_ = uploadedBytes_ + bytes;
    }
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
