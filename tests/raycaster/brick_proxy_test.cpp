#include "raycaster/brick_proxy.h"

#include <catch2/catch.hpp>

#include <set>
#include <tuple>

using namespace cornrow;

namespace {

core::BrickRanges grid(glm::ivec3 dims, int brickSize)
{
    core::BrickRanges r;
    r.brickSize = brickSize;
    r.dims = dims;
    r.bricks = (dims + brickSize - 1) / brickSize;
    r.range.assign(static_cast<std::size_t>(r.bricks.x) * r.bricks.y * r.bricks.z, glm::vec2(0.0f));
    return r;
}

// The outward normal of each triangle, from its winding.
glm::dvec3 normalOf(const glm::vec3* t)
{
    return glm::normalize(glm::cross(glm::dvec3(t[1] - t[0]), glm::dvec3(t[2] - t[0])));
}

}  // namespace

TEST_CASE("one visible brick is a closed box: 12 triangles wound outwards", "[unit][empty-space]")
{
    const auto r = grid({16, 16, 16}, 8);
    std::vector<bool> visible(8, false);
    visible[r.index({1, 0, 1})] = true;
    const core::Box box{glm::dvec3(-8.0), glm::dvec3(8.0)};
    const auto t = raycaster::visibleBrickFaces(r, visible, box, glm::dvec3(1.0), box);
    REQUIRE(t.size() == 36);
    const glm::dvec3 centre(4.0, -4.0, 4.0);  // brick (1, 0, 1) spans [0,8] x [-8,0] x [0,8]
    for (std::size_t i = 0; i < t.size(); i += 3) {
        const glm::dvec3 faceCentre = (glm::dvec3(t[i]) + glm::dvec3(t[i + 1]) + glm::dvec3(t[i + 2])) / 3.0;
        CHECK(glm::dot(normalOf(&t[i]), faceCentre - centre) > 0.0);
        for (int k = 0; k < 3; ++k) {
            CHECK(glm::all(glm::greaterThanEqual(glm::dvec3(t[i + k]), glm::dvec3(0.0, -8.0, 0.0))));
            CHECK(glm::all(glm::lessThanEqual(glm::dvec3(t[i + k]), glm::dvec3(8.0, 0.0, 8.0))));
        }
    }
}

TEST_CASE("faces between two visible bricks are left out, and the clip box cuts the bricks", "[unit][empty-space]")
{
    const auto r = grid({16, 8, 8}, 8);
    const core::Box box{glm::dvec3(-8.0, -4.0, -4.0), glm::dvec3(8.0, 4.0, 4.0)};
    CHECK(raycaster::visibleBrickFaces(r, {true, true}, box, glm::dvec3(1.0), box).size() == 10 * 6);
    CHECK(raycaster::visibleBrickFaces(r, {false, false}, box, glm::dvec3(1.0), box).empty());
    // Clipped to x <= 2: the second brick keeps [0, 2]; every vertex stays inside the clip box.
    const core::Box clip{box.min, glm::dvec3(2.0, 4.0, 4.0)};
    const auto t = raycaster::visibleBrickFaces(r, {true, true}, box, glm::dvec3(1.0), clip);
    CHECK(t.size() == 10 * 6);
    for (const auto& v : t)
        CHECK(v.x <= 2.0f);
    // Clipped away entirely, the second brick counts as empty: the first is closed on its own.
    const core::Box left{box.min, glm::dvec3(-1.0, 4.0, 4.0)};
    CHECK(raycaster::visibleBrickFaces(r, {true, true}, box, glm::dvec3(1.0), left).size() == 6 * 6);
}

TEST_CASE("a brick at the volume's edge ends at the volume's last voxel, spacing applied", "[unit][empty-space]")
{
    // 10 voxels of 0.5 mm along x in bricks of 8: the second brick holds 2 voxels, 1 mm.
    const auto r = grid({10, 8, 8}, 8);
    const core::Box box{glm::dvec3(-2.5, -2.0, -2.0), glm::dvec3(2.5, 2.0, 2.0)};
    const auto t = raycaster::visibleBrickFaces(r, {false, true}, box, glm::dvec3(0.5), box);
    REQUIRE(t.size() == 36);
    float lo = 1e9f, hi = -1e9f;
    for (const auto& v : t) {
        lo = std::min(lo, v.x);
        hi = std::max(hi, v.x);
    }
    CHECK(lo == Approx(1.5));
    CHECK(hi == Approx(2.5));
}
