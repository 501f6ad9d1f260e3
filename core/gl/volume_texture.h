#pragma once
// The volume as a 3D texture of normalised values (core/volume/texture_data.h), trilinear, clamped to
// edge. Keeps the mapping back to data units so windows in data units can be converted.

#include "core/gl/objects.h"
#include "core/gl/texture_upload.h"
#include "core/volume/texture_data.h"
#include "core/volume/volume.h"

namespace cornrow::core::gl {

TexelLayout scalarLayout(TextureFormat format);

class VolumeTexture {
public:
    // Throws InputError naming the volume when a dimension exceeds GL_MAX_3D_TEXTURE_SIZE or the
    // driver cannot allocate the texture.
    explicit VolumeTexture(const Volume& volume);

    GLuint name() const { return texture_.name(); }
    glm::ivec3 dims() const { return dims_; }
    TextureFormat format() const { return format_; }
    const TextureMapping& mapping() const { return mapping_; }
    std::size_t byteSize() const { return byteSize_; }

private:
    TextureName texture_;
    glm::ivec3 dims_;
    TextureFormat format_;
    TextureMapping mapping_;
    std::size_t byteSize_ = 0;
};

}  // namespace cornrow::core::gl
