#pragma once
// The bricks' textures (core/brick_layout.h), uploaded on first use and kept, least recently used
// first out, within a byte budget: a frame whose visible bricks exceed the budget streams them
// (each is uploaded, drawn, and may be evicted before the next frame needs it again). The
// textures of the brick being drawn are never evicted for one another.

#include "core/gl/objects.h"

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

    void setBudget(std::size_t bytes) { budget_ = bytes; }
    std::size_t budget() const { return budget_; }
    // The texture of `key`, made by `upload` (which returns a texture of `bytes`) when not resident.
    GLuint get(const Key& key, std::size_t bytes, const std::function<TextureName()>& upload);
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
    };
    std::list<Entry> lru_;  // most recently used first
    std::map<Key, std::list<Entry>::iterator> index_;
    std::size_t budget_ = 0;
    std::size_t resident_ = 0, peak_ = 0, uploads_ = 0, uploadedBytes_ = 0;
};

}  // namespace cornrow::core::gl
