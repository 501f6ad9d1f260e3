#include "core/texture_data.h"

#include "core/volume_statistics.h"

#include <cmath>
#include <cstdint>
#include <cstring>

namespace cornrow::core {

namespace {

template <typename Out, typename In, typename F>
std::vector<std::byte> convert(std::span<const In> in, F&& f)
{
    std::vector<std::byte> bytes(in.size() * sizeof(Out));
    auto* out = reinterpret_cast<Out*>(bytes.data());
    for (std::size_t i = 0; i < in.size(); ++i)
        out[i] = f(in[i]);
    return bytes;
}

}  // namespace

NormalisedVoxels normaliseForTexture(const Volume& volume)
{
    NormalisedVoxels result;
    result.format = textureFormatFor(volume.type());
    const Rescale r = volume.rescale();
    const auto data = [&r](double stored) { return r.slope * stored + r.intercept; };
    switch (volume.type()) {
    case VoxelType::UInt8: {
        const auto bytes = volume.bytes();
        result.texels.assign(bytes.begin(), bytes.end());
        result.mapping.dataAtZero = data(0.0);
        result.mapping.dataAtOne = data(255.0);
        return result;
    }
    case VoxelType::UInt16: {
        const auto bytes = volume.bytes();
        result.texels.assign(bytes.begin(), bytes.end());
        result.mapping.dataAtZero = data(0.0);
        result.mapping.dataAtOne = data(65535.0);
        return result;
    }
    case VoxelType::Int16:
        // Shift into unsigned range: every stored value stays exactly representable.
        result.texels = convert<std::uint16_t>(volume.voxels<std::int16_t>(), [](std::int16_t v) {
            return static_cast<std::uint16_t>(static_cast<int>(v) + 32768);
        });
        result.mapping.dataAtZero = data(-32768.0);
        result.mapping.dataAtOne = data(32767.0);
        return result;
    case VoxelType::Float32:
        break;
    }
    const VolumeStatistics stats = computeStatistics(volume, 1);
    // The mapping is over stored values; rescale is folded into the mapping.
    const double storedLo = r.slope != 0.0 ? (stats.min - r.intercept) / r.slope : 0.0;
    const double storedHi = r.slope != 0.0 ? (stats.max - r.intercept) / r.slope : 0.0;
    const double lo = std::min(storedLo, storedHi);
    const double span = std::max(storedLo, storedHi) - lo;
    // A constant volume still needs an invertible mapping: give it a unit span.
    const double scale = span > 0.0 ? 1.0 / span : 1.0;
    result.texels = convert<float>(volume.voxels<float>(), [lo, scale](float v) {
        if (std::isnan(v))
            return 0.0f;
        if (std::isinf(v))
            return v > 0 ? 1.0f : 0.0f;
        return static_cast<float>((static_cast<double>(v) - lo) * scale);
    });
    result.mapping.dataAtZero = data(lo);
    result.mapping.dataAtOne = data(lo + 1.0 / scale);
    return result;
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
