#include "core/scene/render_scale.h"

#include <catch2/catch.hpp>

using namespace cornrow;

TEST_CASE("voxel-matched scale: one pixel per voxel, never above 1", "[unit][render-scale]")
{
    // Ortho spans the x extent: 256 voxels over 512 pixels is 2 pixels a voxel, so 1/2.
    const glm::dvec3 extent(256.0);
    const core::Box box = core::Box::centred(extent);
    const auto ortho = core::makeCamera({core::Projection::Ortho, 0.0, 0.0, 1.0, core::View::Superior}, extent, {512, 512});
    CHECK(core::voxelMatchedScale(ortho, box, 1.0, {512, 512}) == Approx(0.5));
    CHECK(core::voxelMatchedScale(ortho, box, 1.0, {128, 128}) == 1.0);
    const auto zoomed = core::makeCamera({core::Projection::Ortho, 0.0, 0.0, 4.0, core::View::Superior}, extent, {512, 512});
    CHECK(core::voxelMatchedScale(zoomed, box, 1.0, {512, 512}) == Approx(0.125));
    // Perspective: at the farthest corner, depth d, one world unit is (H/2) / (d tan(fov/2)) pixels.
    const auto persp = core::makeCamera({core::Projection::Perspective, 30.0, 20.0, 1.0, core::View::Superior}, extent, {512, 512});
    double farthest = 0.0;
    for (int i = 0; i < 8; ++i) {
        const glm::dvec3 c(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y, i & 4 ? box.max.z : box.min.z);
        farthest = std::max(farthest, -(persp.view * glm::dvec4(c, 1.0)).z);
    }
    const double pixels = 256.0 / (farthest * std::tan(core::kFieldOfViewDegrees / 2.0 * M_PI / 180.0));
    CHECK(core::voxelMatchedScale(persp, box, 1.0, {512, 512}) == Approx(std::min(1.0, 1.0 / pixels)));
}
