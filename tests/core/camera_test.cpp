#include "core/camera.h"

#include <catch2/catch.hpp>

using namespace cornrow::core;

namespace {

glm::dvec3 ndc(const Camera& c, const glm::dvec3& p)
{
    const glm::dvec4 clip = c.viewProjection() * glm::dvec4(p, 1.0);
    return glm::dvec3(clip) / clip.w;
}

}  // namespace

TEST_CASE("azimuth 0, elevation 0: on +z looking at -z, +x right, +y up", "[core]")
{
    const Camera c = makeCamera({Projection::Ortho, 0, 0, 1, View::Superior}, {64, 32, 16}, {128, 64});
    CHECK(c.forward.z == Approx(-1.0));
    CHECK(c.right.x == Approx(1.0));
    CHECK(c.up.y == Approx(1.0));
    // Ortho at zoom 1 spans the x extent horizontally and the y extent vertically.
    CHECK(ndc(c, {32, 0, 0}).x == Approx(1.0));
    CHECK(ndc(c, {0, 16, 0}).y == Approx(1.0));
    CHECK(ndc(c, {-32, -16, 8}).x == Approx(-1.0));
    // The whole box lies between the near and far planes.
    for (double z : {-8.0, 8.0}) {
        CHECK(ndc(c, {0, 0, z}).z > -1.0);
        CHECK(ndc(c, {0, 0, z}).z < 1.0);
    }
    const Camera zoomed = makeCamera({Projection::Ortho, 0, 0, 2, View::Superior}, {64, 32, 16}, {128, 64});
    CHECK(ndc(zoomed, {16, 0, 0}).x == Approx(1.0));
}

TEST_CASE("azimuth rotates about +y, elevation about the camera's x", "[core]")
{
    const Camera side = makeCamera({Projection::Ortho, 90, 0, 1, View::Superior}, glm::dvec3(10), {64, 64});
    CHECK(side.forward.x == Approx(-1.0));  // on +x looking at -x
    CHECK(side.right.z == Approx(-1.0));
    const Camera top = makeCamera({Projection::Ortho, 0, 90, 1, View::Superior}, glm::dvec3(10), {64, 64});
    CHECK(top.forward.y == Approx(-1.0));
    CHECK(top.up.z == Approx(-1.0));
    CHECK(top.right.x == Approx(1.0));
}

TEST_CASE("perspective at zoom 1 fits the box; zoom moves the camera in", "[core]")
{
    const glm::dvec3 extent(181, 217, 181);
    for (double az : {0.0, 30.0, 45.0, 120.0}) {
        const Camera c = makeCamera({Projection::Perspective, az, 20, 1, View::Superior}, extent, {300, 200});
        for (int i = 0; i < 8; ++i) {
            const glm::dvec3 corner = 0.5 * extent * glm::dvec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
            const glm::dvec3 p = ndc(c, corner);
            CHECK(std::abs(p.x) <= 1.0);
            CHECK(std::abs(p.y) <= 1.0);
            CHECK(std::abs(p.z) <= 1.0);
        }
    }
    const Camera far = makeCamera({Projection::Perspective, 0, 0, 1, View::Superior}, extent, {64, 64});
    const Camera near = makeCamera({Projection::Perspective, 0, 0, 4, View::Superior}, extent, {64, 64});
    CHECK(glm::length(near.eye) == Approx(glm::length(far.eye) / 4));
    // Zoomed into the volume: the eye is inside the box, the near plane still positive.
    const Camera inside = makeCamera({Projection::Perspective, 0, 0, 100, View::Superior}, extent, {64, 64});
    CHECK(glm::length(inside.eye) < 90.0);
    CHECK(inside.nearPlane > 0.0);
}
