#include "core/volume/texture_data.h"

#include "core/volume/volume_statistics.h"

#include <cmath>
#include <cstdint>
#include <cstring>

namespace cornrow::core {

namespace {

// The texel of one stored value (the rules in the header).
struct ToTexel {
    double floatLow, floatScale;
    std::uint8_t operator()(std::uint8_t v) const { return v; }
    std::uint16_t operator()(std::uint16_t v) const { return v; }
    // Shift into unsigned range: every stored value stays exactly representable.
    std::uint16_t operator()(std::int16_t v) const { return static_cast<std::uint16_t>(static_cast<int>(v) + 32768); }
    float operator()(float v) const
    {
        if (std::isnan(v))
            return 0.0f;
        if (std::isinf(v))
            return v > 0 ? 1.0f : 0.0f;
        return static_cast<float>((static_cast<double>(v) - floatLow) * floatScale);
    }
};

}  // namespace

TexelConversion texelConversionFor(const Volume& volume)
{
    TexelConversion c;
    c.format = textureFormatFor(volume.type());
    const Rescale r = volume.rescale();
    const auto data = [&r](double stored) { return r.slope * stored + r.intercept; };
    switch (volume.type()) {
    case VoxelType::UInt8: c.mapping = {data(0.0), data(255.0)}; return c;
    case VoxelType::UInt16: c.mapping = {data(0.0), data(65535.0)}; return c;
    case VoxelType::Int16: c.mapping = {data(-32768.0), data(32767.0)}; return c;
    case VoxelType::Float32: break;
    }
    const VolumeStatistics stats = computeStatistics(volume, 1);
    // The mapping is over stored values; rescale is folded into the mapping.
    const double storedLo = r.slope != 0.0 ? (stats.min - r.intercept) / r.slope : 0.0;
    const double storedHi = r.slope != 0.0 ? (stats.max - r.intercept) / r.slope : 0.0;
    const double lo = std::min(storedLo, storedHi);
    const double span = std::max(storedLo, storedHi) - lo;
    // A constant volume still needs an invertible mapping: give it a unit span.
    c.floatLow = lo;
    c.floatScale = span > 0.0 ? 1.0 / span : 1.0;
    c.mapping = {data(lo), data(lo + 1.0 / c.floatScale)};
    return c;
}

std::vector<std::byte> normaliseRegion(const Volume& volume, const TexelConversion& conversion, glm::ivec3 origin,
                                       glm::ivec3 dims)
{
    const ToTexel toTexel{conversion.floatLow, conversion.floatScale};
    return visitVoxels(volume, [&](auto voxels) {
        using Texel = decltype(toTexel(voxels[0]));
        std::vector<std::byte> bytes(static_cast<std::size_t>(dims.x) * dims.y * dims.z * sizeof(Texel));
        auto* out = reinterpret_cast<Texel*>(bytes.data());
        for (int z = 0; z < dims.z; ++z)
            for (int y = 0; y < dims.y; ++y) {
                const auto* in = voxels.data() + volume.index(origin.x, origin.y + y, origin.z + z);
                for (int x = 0; x < dims.x; ++x)
                    *out++ = toTexel(in[x]);
            }
        return bytes;
    });
}

NormalisedVoxels normaliseForTexture(const Volume& volume)
{
    const TexelConversion c = texelConversionFor(volume);
    return {c.format, normaliseRegion(volume, c, {0, 0, 0}, volume.dims()), c.mapping};
}

GpuMemoryEstimate estimateGpuMemory(const Volume& volume)
{
    const std::size_t n = volume.voxelCount();
    const std::size_t texel = bytesPerTexel(textureFormatFor(volume.type()));
    return {.scalar3D = n * texel,
            .stacks2D = 3 * n * texel,
            .gradientRgb8 = 3 * n,
            .gradientRgb16f = 6 * n};
}

}  // namespace cornrow::core
