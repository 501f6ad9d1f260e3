#include "core/volume/volume_statistics.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using cornrow::core::computeStatistics;
using cornrow::core::Volume;
using cornrow::core::VoxelType;

TEST_CASE("statistics cover the finite values and count NaN and Inf apart", "[core]")
{
    Volume v("f", {6, 1, 1}, glm::dvec3(1.0), VoxelType::Float32);
    const double values[] = {1.0, 3.0, std::nan(""), std::numeric_limits<double>::infinity(), -2.0, 4.0};
    for (int i = 0; i < 6; ++i)
        v.setValue(static_cast<std::size_t>(i), values[i]);
    const auto s = computeStatistics(v, 6);
    CHECK(s.min == -2.0);
    CHECK(s.max == 4.0);
    CHECK(s.mean == Approx(1.5));
    CHECK(s.finiteCount == 4);
    CHECK(s.nanCount == 1);
    CHECK(s.infCount == 1);
    REQUIRE(s.histogram.size() == 6);
    std::size_t total = 0;
    for (auto c : s.histogram)
        total += c;
    CHECK(total == 4);
    CHECK(s.histogram.front() == 1);  // -2
    CHECK(s.histogram.back() == 2);   // 3 and 4: the maximum lands in the last bin, not past it
}

TEST_CASE("statistics apply the rescale", "[core]")
{
    Volume v("u8", {2, 1, 1}, glm::dvec3(1.0), VoxelType::UInt8);
    v.voxels<std::uint8_t>()[0] = 0;
    v.voxels<std::uint8_t>()[1] = 10;
    v.setRescale({-1.0, 100.0});
    const auto s = computeStatistics(v);
    CHECK(s.min == 90.0);
    CHECK(s.max == 100.0);
}

TEST_CASE("percentiles of a uniform ramp", "[core]")
{
    Volume v("ramp", {1000, 1, 1}, glm::dvec3(1.0), VoxelType::Float32);
    for (int i = 0; i < 1000; ++i)
        v.setValue(static_cast<std::size_t>(i), i / 999.0);
    const auto s = computeStatistics(v, 100);
    CHECK(s.percentile(0.5) == Approx(0.5).margin(0.011));
    CHECK(s.percentile(0.01) == Approx(0.01).margin(0.011));
    CHECK(s.percentile(1.0) == Approx(1.0).margin(0.011));
}

TEST_CASE("a constant volume and an all-NaN volume do not divide by zero", "[core]")
{
    Volume c("c", {4, 4, 4}, glm::dvec3(1.0), VoxelType::Float32);
    for (std::size_t i = 0; i < c.voxelCount(); ++i)
        c.setValue(i, 7.0);
    const auto s = computeStatistics(c, 16);
    CHECK(s.min == 7.0);
    CHECK(s.max == 7.0);
    CHECK(s.histogram[0] == 64);
    CHECK(s.percentile(0.5) == 7.0);

    Volume n("n", {2, 1, 1}, glm::dvec3(1.0), VoxelType::Float32);
    n.setValue(0, std::nan(""));
    n.setValue(1, std::nan(""));
    const auto sn = computeStatistics(n);
    CHECK(sn.finiteCount == 0);
    CHECK(sn.nanCount == 2);
    CHECK(sn.min == 0.0);
    CHECK(sn.max == 0.0);
}
