#include "core/gl/volume_texture.h"

#include "core/gl/texture_upload.h"

namespace cornrow::core::gl {

TexelLayout scalarLayout(TextureFormat format)
{
    switch (format) {
    case TextureFormat::R8: return {GL_R8, GL_RED, GL_UNSIGNED_BYTE, 1};
    case TextureFormat::R16: return {GL_R16, GL_RED, GL_UNSIGNED_SHORT, 2};
    case TextureFormat::R32F: break;
    }
    return {GL_R32F, GL_RED, GL_FLOAT, 4};
}

VolumeTexture::VolumeTexture(const Volume& volume) : dims_(volume.dims())
{
    const NormalisedVoxels voxels = normaliseForTexture(volume);
    format_ = voxels.format;
    mapping_ = voxels.mapping;
    byteSize_ = voxels.texels.size();
    texture_ = upload3D(volume.name(), dims_, voxels.texels, scalarLayout(format_));
}

}  // namespace cornrow::core::gl
