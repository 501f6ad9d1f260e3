#include "gradients/gradient_filter.h"

#include "datasets/volume_spec.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace cornrow;

TEST_CASE("a linear ramp's gradient is constant and right in world units", "[gradients]")
{
    // ramp along x over 32 voxels of 0.5 mm: values (i + 0.5) / 32, so d/dx = (1/32) / 0.5 per mm.
    const auto ramp = datasets::loadVolume("synthetic:ramp:dims=32x8x4,spacing=0.5,2,3");
    for (auto method : {gradients::GradientMethod::CentralDifference, gradients::GradientMethod::Sobel}) {
        const auto g = gradients::computeGradients(ramp, method);
        for (const glm::ivec3 p : {glm::ivec3(0, 0, 0), glm::ivec3(15, 3, 2), glm::ivec3(31, 7, 3)}) {
            const glm::vec3 v = g.at(p.x, p.y, p.z);
            CHECK(v.x == Approx(1.0 / 32 / 0.5).epsilon(1e-4));  // borders included: one-sided there
            CHECK(v.y == Approx(0.0).margin(1e-6));
            CHECK(v.z == Approx(0.0).margin(1e-6));
        }
        CHECK(g.maxMagnitude == Approx(1.0 / 16).epsilon(1e-4));
    }
    // Along z with 3 mm spacing: 1/4 per voxel over 3 mm.
    const auto rampZ = datasets::loadVolume("synthetic:ramp:dims=4x4x4,spacing=1,1,3,axis=z");
    CHECK(gradients::computeGradients(rampZ).at(1, 1, 1).z == Approx(0.25 / 3.0));
}

TEST_CASE("a constant volume has zero gradients and packs without dividing by zero", "[gradients][stability]")
{
    const auto constant = datasets::loadVolume("synthetic:constant:n=8");
    const auto g = gradients::computeGradients(constant);
    CHECK(g.maxMagnitude == 0.0f);
    for (const auto& v : g.gradients)
        CHECK(v == glm::vec3(0.0f));
    for (auto packing : {core::GradientPacking::Rgb8, core::GradientPacking::Rgb16F}) {
        const auto packed = core::packGradients(g, packing);
        CHECK(packed.scale == 1.0f);
        CHECK(std::isfinite(core::unpackGradient(packed, 0).x));
        CHECK(glm::length(core::unpackGradient(packed, 0)) < 0.01f);
    }
}

TEST_CASE("one-voxel-thick volumes and NaN voxels give finite gradients", "[gradients][stability]")
{
    const auto flat = datasets::loadVolume("synthetic:ramp:dims=16x16x1");
    const auto g = gradients::computeGradients(flat);
    CHECK(g.at(3, 3, 0).z == 0.0f);
    CHECK(g.at(3, 3, 0).x == Approx(1.0 / 16));
    auto withNan = datasets::loadVolume("synthetic:ramp:n=4");
    withNan.setValue(withNan.index(1, 1, 1), std::numeric_limits<double>::quiet_NaN());
    withNan.setValue(withNan.index(2, 1, 1), std::numeric_limits<double>::infinity());
    for (const auto& v : gradients::computeGradients(withNan).gradients)
        CHECK(std::isfinite(glm::length(v)));
}

TEST_CASE("packing error: RGB8 within half a step of 255, RGB16F within half precision", "[gradients]")
{
    const auto ml = datasets::loadVolume("synthetic:marschner-lobb:n=24");
    const auto g = gradients::computeGradients(ml);
    const auto rgb8 = core::packGradients(g, core::GradientPacking::Rgb8);
    const auto rgb16 = core::packGradients(g, core::GradientPacking::Rgb16F);
    double worst8 = 0, worst16 = 0;
    for (std::size_t i = 0; i < g.gradients.size(); ++i) {
        worst8 = std::max(worst8, static_cast<double>(glm::length(core::unpackGradient(rgb8, i) - g.gradients[i])));
        worst16 = std::max(worst16, static_cast<double>(glm::length(core::unpackGradient(rgb16, i) - g.gradients[i])));
    }
    const double scale = g.maxMagnitude;
    CHECK(worst8 <= std::sqrt(3.0) * scale / 255.0 + 1e-7);
    CHECK(worst16 <= std::sqrt(3.0) * scale / 2048.0);
    CHECK(worst16 < worst8 / 4);
    WARN("worst packing error, fraction of the largest magnitude: rgb8 " << worst8 / scale << ", rgb16f " << worst16 / scale);
}

TEST_CASE("gradients by region are the whole volume's there, at its borders too, with the same largest magnitude",
          "[gradients][bricks]")
{
    // Uneven dims and spacing, a NaN and an infinity: every rule of the whole computation at a region's edge.
    auto volume = datasets::loadVolume("synthetic:marschner-lobb:dims=23x17x19,spacing=1,2,0.5");
    volume.setValue(volume.index(0, 5, 7), std::numeric_limits<double>::quiet_NaN());
    volume.setValue(volume.index(11, 16, 0), std::numeric_limits<double>::infinity());
    for (const auto method : {gradients::GradientMethod::CentralDifference, gradients::GradientMethod::Sobel}) {
        const core::GradientVolume whole = gradients::computeGradients(volume, method);
        const core::GradientVolume byRegion = gradients::gradientsByRegion(volume, method);
        CHECK(byRegion.gradients.empty());
        CHECK_FALSE(byRegion.whole());
        CHECK(byRegion.dims == whole.dims);
        CHECK(byRegion.maxMagnitude == whole.maxMagnitude);
        for (const auto& [origin, size] : {std::pair{glm::ivec3(0), glm::ivec3(8, 8, 8)}, {glm::ivec3(7, 3, 9), glm::ivec3(9, 14, 10)},
                                           {glm::ivec3(15, 9, 11), glm::ivec3(8, 8, 8)}, {glm::ivec3(0), glm::ivec3(23, 17, 19)}}) {
            const core::GradientVolume part = byRegion.region(origin, size);
            REQUIRE(part.dims == size);
            int differing = 0;
            for (int z = 0; z < size.z; ++z)
                for (int y = 0; y < size.y; ++y)
                    for (int x = 0; x < size.x; ++x)
                        differing += part.at(x, y, z) != whole.at(origin.x + x, origin.y + y, origin.z + z);
            INFO("origin " << origin.x << "," << origin.y << "," << origin.z);
            CHECK(differing == 0);
        }
    }
}
