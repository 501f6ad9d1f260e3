#pragma once
// The one explicit step from a volume's stored values to normalised texture values t in [0,1],
// GL-free so it is tested without a context. Integer types keep every stored value exactly
// (uint8 -> R8, uint16 and int16 -> R16 unsigned-normalised); float32 is mapped linearly from its
// finite range onto [0,1] in R32F. The mapping back to data units is kept beside the data so
// that windows given in data units can be converted to texture units.
//
// Non-finite float voxels are replaced here, once, so no shader ever sees them: NaN and -Inf
// become t = 0 (empty), +Inf becomes t = 1.

#include "core/volume/volume.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <vector>

namespace cornrow::core {

enum class TextureFormat { R8, R16, R32F };

constexpr std::size_t bytesPerTexel(TextureFormat format)
{
    return format == TextureFormat::R8 ? 1 : format == TextureFormat::R16 ? 2 : 4;
}

// The texture format a voxel type is uploaded as (see the rules above).
constexpr TextureFormat textureFormatFor(VoxelType type)
{
    return type == VoxelType::UInt8 ? TextureFormat::R8 : type == VoxelType::Float32 ? TextureFormat::R32F : TextureFormat::R16;
}

// The one mapping between texture values t and data values: data = dataAtZero + t (dataAtOne -
// dataAtZero). Kept beside the texels, the brick ranges and the GPU textures made from them, so
// that values and windows given in data units reach the shaders in texture units.
struct TextureMapping {
    double dataAtZero = 0.0;
    double dataAtOne = 1.0;

    double scale() const { return dataAtOne - dataAtZero; }  // data units per texture unit
    double toData(double t) const { return dataAtZero + t * scale(); }
    double toTexture(double dataValue) const { return (dataValue - dataAtZero) / scale(); }
    // A window's (centre, width) in texture units, as common_window.glsl's uWindow takes it.
    glm::vec2 window(double centre, double width) const
    {
        return {static_cast<float>(toTexture(centre)), static_cast<float>(width / scale())};
    }
};

struct NormalisedVoxels {
    TextureFormat format = TextureFormat::R8;
    std::vector<std::byte> texels;  // x fastest, as the volume
    TextureMapping mapping;
};

NormalisedVoxels normaliseForTexture(const Volume& volume);

// How a volume's stored values become texels: the format, the mapping, and for float32 the
// stored value at t = 0 and t per stored unit (its finite range onto [0,1]; one pass over it).
struct TexelConversion {
    TextureFormat format = TextureFormat::R8;
    TextureMapping mapping;
    double floatLow = 0.0;
    double floatScale = 1.0;
};

TexelConversion texelConversionFor(const Volume& volume);

// The texels of the voxels [origin, origin + dims) of the volume, x fastest: for every voxel the
// value normaliseForTexture gives it (a brick's texture is cut from the volume without the whole
// normalised copy).
std::vector<std::byte> normaliseRegion(const Volume& volume, const TexelConversion& conversion, glm::ivec3 origin,
                                       glm::ivec3 dims);

// Bytes each GPU resource of this volume would take, as uploaded (drivers may pad RGB to RGBA).
struct GpuMemoryEstimate {
    std::size_t scalar3D = 0;        // the 3D texture (axis3d, view, ray)
    std::size_t stacks2D = 0;        // three stacks of 2D slices (axis2d)
    std::size_t gradientRgb8 = 0;    // precomputed gradients, RGB8
    std::size_t gradientRgb16f = 0;  // precomputed gradients, RGB16F
};

GpuMemoryEstimate estimateGpuMemory(const Volume& volume);

}  // namespace cornrow::core
