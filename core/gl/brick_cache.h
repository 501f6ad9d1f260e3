#pragma once
// The bricks' textures (core/bricks/brick_layout.h), uploaded on first use and kept, least recently used
// first out, within a byte budget: a frame whose visible bricks exceed the budget streams them
// (each is uploaded, drawn, and may be evicted before the next frame needs it again). The
// textures of the brick being drawn are never evicted for one another.

#include "core/gl/objects.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <functional>
#include <list>
#include <map>
#include <tuple>

namespace cornrow::core::gl {

class BrickCache {
public:
    // What a texture holds: the scalar (source null) or one gradient volume's packing, of one
    // brick, as a 3D texture (form 0) or a stack of 2D layers along axis form - 1.
    struct Key {
        const void* source = nullptr;
        int packing = 0;
        int form = 0;
        std::size_t brick = 0;
        auto operator<=>(const Key&) const = default;
    };

    // A texture's dims and texel layout: one evicted for another of the same shape is written
    // over (glTexSubImage3D), not deleted and allocated again (llvmpipe's freed storage came back
    // to the heap only in part: 1.6 GB resident when streaming through 512 MiB).
    struct Shape {
        glm::ivec3 dims{0};
        int form = 0;
        GLenum internalFormat = 0;
        bool operator==(const Shape&) const = default;
    };

    void setBudget(std::size_t bytes) { budget_ = bytes; }
    std::size_t budget() const { return budget_; }
    // The texture of `key`, made by `upload` when not resident: a texture of `bytes` and `shape`,
    // written into `reuse` where that is not null (an evicted texture of the same shape).
    GLuint get(const Key& key, std::size_t bytes, const Shape& shape, const std::function<TextureName(TextureName reuse)>& upload);
    void clear();

    std::size_t residentBytes() const { return resident_; }
    std::size_t peakResidentBytes() const { return peak_; }
    std::size_t uploads() const { return uploads_; }
    std::size_t uploadedBytes() const { return uploadedBytes_; }

private:
    struct Entry {
        Key key;
        TextureName texture;
        std::size_t bytes;
        Shape shape;
    };
    std::list<Entry> lru_;  // most recently used first
    std::map<Key, std::list<Entry>::iterator> index_;
    std::size_t budget_ = 0;
    std::size_t resident_ = 0, peak_ = 0, uploads_ = 0, uploadedBytes_ = 0;
    std::size_t trimmedAt_ = 0;  // uploadedBytes_ when the heaps were last trimmed
};

}  // namespace cornrow::core::gl
