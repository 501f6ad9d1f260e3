#include "core/gl/volume_texture.h"

#include "core/error.h"

#include <string>

namespace cornrow::core::gl {

VolumeTexture::VolumeTexture(const Volume& volume)
    : texture_(makeTexture()), dims_(volume.dims())
{
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &maxSize);
    if (dims_.x > maxSize || dims_.y > maxSize || dims_.z > maxSize)
        throw InputError(volume.name() + ": dims " + std::to_string(dims_.x) + "x" +
                         std::to_string(dims_.y) + "x" + std::to_string(dims_.z) +
                         " exceed GL_MAX_3D_TEXTURE_SIZE " + std::to_string(maxSize));
    const NormalisedVoxels voxels = normaliseForTexture(volume);
    format_ = voxels.format;
    dataAtZero_ = voxels.dataAtZero;
    dataAtOne_ = voxels.dataAtOne;
    byteSize_ = voxels.texels.size();
    const GLenum internalFormat = format_ == TextureFormat::R8 ? GL_R8 : format_ == TextureFormat::R16 ? GL_R16 : GL_R32F;
    const GLenum type = format_ == TextureFormat::R8    ? GL_UNSIGNED_BYTE
                        : format_ == TextureFormat::R16 ? GL_UNSIGNED_SHORT
                                                        : GL_FLOAT;
    GLint previous = 0, previousAlignment = 4;
    glGetIntegerv(GL_TEXTURE_BINDING_3D, &previous);
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &previousAlignment);
    while (glGetError() != GL_NO_ERROR) {
    }
    glBindTexture(GL_TEXTURE_3D, texture_.name());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows of odd width are not 4-byte aligned
    glTexImage3D(GL_TEXTURE_3D, 0, static_cast<GLint>(internalFormat), dims_.x, dims_.y, dims_.z, 0,
                 GL_RED, type, voxels.texels.data());
    const GLenum error = glGetError();
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, previousAlignment);
    glBindTexture(GL_TEXTURE_3D, static_cast<GLuint>(previous));
    if (error == GL_OUT_OF_MEMORY)
        throw InputError(volume.name() + ": the GL driver has no memory for a " +
                         std::to_string(byteSize_ >> 20) + " MiB 3D texture");
    if (error != GL_NO_ERROR)
        throw InternalError(volume.name() + ": 3D texture upload failed (GL error " +
                            std::to_string(error) + ")");
}

}  // namespace cornrow::core::gl
