#include "core/scene/camera.h"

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

TEST_CASE("named views: where the camera stands and which way is up, in world space", "[core]")
{
    struct Expected {
        View view;
        glm::dvec3 forward, up, right;
    };
    // Anterior faces the subject (their right, +x, on the image's left); superior looks down -z.
    const Expected views[] = {
        {View::Anterior, {0, -1, 0}, {0, 0, 1}, {-1, 0, 0}}, {View::Posterior, {0, 1, 0}, {0, 0, 1}, {1, 0, 0}},
        {View::Left, {1, 0, 0}, {0, 0, 1}, {0, -1, 0}},      {View::Right, {-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {View::Superior, {0, 0, -1}, {0, 1, 0}, {1, 0, 0}},  {View::Inferior, {0, 0, 1}, {0, 1, 0}, {-1, 0, 0}}};
    for (const auto& e : views) {
        INFO(toString(e.view));
        const Camera c = makeCamera({Projection::Ortho, 0, 0, 1, e.view}, glm::dvec3(10), {64, 64});
        CHECK(glm::length(c.forward - e.forward) < 1e-12);
        CHECK(glm::length(c.up - e.up) < 1e-12);
        CHECK(glm::length(c.right - e.right) < 1e-12);
        // The image's right really is the image's right: +x in NDC.
        CHECK(ndc(c, 3.0 * e.right).x > 0.2);
        CHECK(ndc(c, 3.0 * e.up).y > 0.2);
    }
    // Azimuth turns about the view's up, moving the camera towards the image's right: from
    // anterior, 90 degrees is the left view (the subject's left was on the image's right).
    const Camera turned = makeCamera({Projection::Ortho, 90, 0, 1, View::Anterior}, glm::dvec3(10), {64, 64});
    const Camera left = makeCamera({Projection::Ortho, 0, 0, 1, View::Left}, glm::dvec3(10), {64, 64});
    CHECK(glm::length(turned.forward - left.forward) < 1e-12);
    CHECK(glm::length(turned.up - left.up) < 1e-12);
}

TEST_CASE("ortho fits the whole projected box at every view with square pixels, at any image size", "[core]")
{
    const glm::dvec3 extent(181, 217, 181);
    for (const glm::ivec2 size : {glm::ivec2(512, 512), glm::ivec2(512, 256), glm::ivec2(200, 400)})
        for (double az : {0.0, 22.5, 45.0, 120.0})
            for (double el : {0.0, 30.0, -60.0}) {
                const Camera c = makeCamera({Projection::Ortho, az, el, 1, View::Anterior}, extent, size);
                double reach = 0.0;
                for (int i = 0; i < 8; ++i) {
                    const glm::dvec3 corner = 0.5 * extent * glm::dvec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
                    const glm::dvec3 p = ndc(c, corner);
                    CHECK(std::abs(p.x) <= 1.0 + 1e-12);
                    CHECK(std::abs(p.y) <= 1.0 + 1e-12);
                    reach = std::max({reach, std::abs(p.x), std::abs(p.y)});
                }
                CHECK(reach == Approx(1.0));  // fitted, not merely inside
                // Square pixels: a world unit is as many pixels across as up.
                CHECK(c.projectionMatrix[0][0] * size.x == Approx(c.projectionMatrix[1][1] * size.y));
            }
}

TEST_CASE("a mirrored box gets a mirrored view: the same world picture, triangles wound the other way", "[core]")
{
    // Stored LAS: voxel x runs to the subject's left.
    const glm::dmat3 las(glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1));
    const Camera c = makeCamera({Projection::Perspective, 30, 20, 1, View::Anterior}, {40, 50, 30}, {64, 64}, las);
    const Camera ras = makeCamera({Projection::Perspective, 30, 20, 1, View::Anterior}, {40, 50, 30}, {64, 64});
    CHECK(c.mirrored());
    CHECK_FALSE(ras.mirrored());
    // A world point projects to the same pixel; in box space it is x mirrored.
    const glm::dvec3 world(7, -4, 9);
    const glm::dvec3 a = ndc(c, glm::dvec3(-world.x, world.y, world.z)), b = ndc(ras, world);
    CHECK(glm::length(a - b) < 1e-12);
    CHECK(glm::length(c.worldRight() - ras.worldRight()) < 1e-12);
}

TEST_CASE("pan shifts the image by fractions of its size", "[core]")
{
    const Camera c = makeCamera({Projection::Ortho, 0, 0, 1, View::Superior, {0.25, -0.5}}, {64, 32, 16}, {128, 64});
    CHECK(ndc(c, {0, 0, 0}).x == Approx(0.5));
    CHECK(ndc(c, {0, 0, 0}).y == Approx(-1.0));
}
