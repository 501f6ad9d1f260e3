#include "core/volume/texture_data.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>

using namespace cornrow::core;

namespace {

template <typename T> T texel(const NormalisedVoxels& n, std::size_t i)
{
    T v;
    std::memcpy(&v, n.texels.data() + i * sizeof(T), sizeof(T));
    return v;
}

}  // namespace

TEST_CASE("uint8 and uint16 keep every stored value; the mapping returns data units", "[core]")
{
    Volume v("u8", {3, 1, 1}, glm::dvec3(1.0), VoxelType::UInt8);
    v.voxels<std::uint8_t>()[0] = 0;
    v.voxels<std::uint8_t>()[1] = 128;
    v.voxels<std::uint8_t>()[2] = 255;
    const auto n = normaliseForTexture(v);
    CHECK(n.format == TextureFormat::R8);
    CHECK(texel<std::uint8_t>(n, 1) == 128);
    CHECK(n.mapping.toData(128.0 / 255.0) == Approx(128.0));

    Volume u16("u16", {1, 1, 1}, glm::dvec3(1.0), VoxelType::UInt16);
    u16.setRescale({0.5, 10.0});
    const auto n16 = normaliseForTexture(u16);
    CHECK(n16.format == TextureFormat::R16);
    CHECK(n16.mapping.dataAtZero == 10.0);
    CHECK(n16.mapping.dataAtOne == Approx(10.0 + 0.5 * 65535.0));
}

TEST_CASE("int16 shifts into unsigned range exactly", "[core]")
{
    Volume v("ct", {3, 1, 1}, glm::dvec3(1.0), VoxelType::Int16);
    v.setValue(0, -32768);
    v.setValue(1, -1024);
    v.setValue(2, 32767);
    const auto n = normaliseForTexture(v);
    CHECK(n.format == TextureFormat::R16);
    CHECK(texel<std::uint16_t>(n, 0) == 0);
    CHECK(texel<std::uint16_t>(n, 1) == 32768 - 1024);
    CHECK(texel<std::uint16_t>(n, 2) == 65535);
    CHECK(n.mapping.toData(texel<std::uint16_t>(n, 1) / 65535.0) == Approx(-1024.0));
}

TEST_CASE("float32 maps its finite range to [0,1]; NaN and -Inf become 0, +Inf 1", "[core]")
{
    Volume v("f", {5, 1, 1}, glm::dvec3(1.0), VoxelType::Float32);
    const double values[] = {-2.0, 6.0, std::nan(""), std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity()};
    for (int i = 0; i < 5; ++i)
        v.setValue(static_cast<std::size_t>(i), values[i]);
    const auto n = normaliseForTexture(v);
    CHECK(n.format == TextureFormat::R32F);
    CHECK(texel<float>(n, 0) == 0.0f);
    CHECK(texel<float>(n, 1) == 1.0f);
    CHECK(texel<float>(n, 2) == 0.0f);
    CHECK(texel<float>(n, 3) == 1.0f);
    CHECK(texel<float>(n, 4) == 0.0f);
    CHECK(n.mapping.dataAtZero == -2.0);
    CHECK(n.mapping.dataAtOne == 6.0);
    CHECK(n.mapping.toTexture(2.0) == Approx(0.5));
}

TEST_CASE("a constant float volume still has an invertible mapping", "[core]")
{
    Volume v("c", {2, 2, 2}, glm::dvec3(1.0), VoxelType::Float32);
    for (std::size_t i = 0; i < v.voxelCount(); ++i)
        v.setValue(i, 3.0);
    const auto n = normaliseForTexture(v);
    CHECK(texel<float>(n, 0) == 0.0f);
    CHECK(n.mapping.dataAtOne > n.mapping.dataAtZero);
    CHECK(std::isfinite(n.mapping.toTexture(3.0)));
}

TEST_CASE("GPU memory estimate per resource", "[core]")
{
    Volume v("u16", {10, 10, 10}, glm::dvec3(1.0), VoxelType::UInt16);
    const auto m = estimateGpuMemory(v);
    CHECK(m.scalar3D == 2000);
    CHECK(m.stacks2D == 6000);
    CHECK(m.gradientRgb8 == 3000);
    CHECK(m.gradientRgb16f == 6000);
}
