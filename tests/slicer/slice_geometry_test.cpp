#include "slicer/slice_geometry.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>

using namespace cornrow;
using slicer::chooseStackAxis;
using slicer::intersectPlaneWithBox;

namespace {

const core::Box kBox{{-1.0, -2.0, -3.0}, {1.0, 2.0, 3.0}};

void checkPolygon(const slicer::Polygon& p, const glm::dvec3& n, double offset)
{
    for (const auto& v : p) {
        CHECK(glm::dot(v, n) == Approx(offset).margin(1e-9));
        for (int a = 0; a < 3; ++a) {
            CHECK(v[a] >= kBox.min[a] - 1e-9);
            CHECK(v[a] <= kBox.max[a] + 1e-9);
        }
    }
    // Counter-clockwise about n: every consecutive turn agrees with n.
    for (std::size_t i = 0; i < p.size(); ++i) {
        const auto& a = p[i];
        const auto& b = p[(i + 1) % p.size()];
        const auto& c = p[(i + 2) % p.size()];
        CHECK(glm::dot(glm::cross(b - a, c - b), n) > 0.0);
    }
}

}  // namespace

TEST_CASE("the stack axis is the dominant component; ties at 45 degrees are deterministic", "[slicer]")
{
    CHECK(chooseStackAxis({0, 0, -1}) == 2);
    CHECK(chooseStackAxis({0.9, 0.1, 0.3}) == 0);
    CHECK(chooseStackAxis({0.1, -0.9, 0.3}) == 1);
    const double s = std::sin(std::numbers::pi / 4), c = std::cos(std::numbers::pi / 4);
    CHECK(chooseStackAxis({s, 0, -c}) == 2);   // azimuth 45: z wins the tie
    CHECK(chooseStackAxis({-c, 0, s}) == 2);
    CHECK(chooseStackAxis({s, c, 0}) == 0);    // x before y
    // The choice does not flicker with rounding on either side of the tie.
    CHECK(chooseStackAxis({s + 1e-12, 0, -c}) == 2);
    CHECK(chooseStackAxis({s - 1e-12, 0, -c}) == 2);
}

TEST_CASE("plane and box: rectangles, triangles, hexagons", "[slicer]")
{
    const auto rect = intersectPlaneWithBox(kBox, {0, 0, 1}, 0.5);
    REQUIRE(rect.size() == 4);
    checkPolygon(rect, {0, 0, 1}, 0.5);

    const glm::dvec3 diagonal = glm::normalize(glm::dvec3(1, 1, 1));
    const core::Box cube{glm::dvec3(-1.0), glm::dvec3(1.0)};
    const auto hexagon = intersectPlaneWithBox(cube, diagonal, 0.0);
    CHECK(hexagon.size() == 6);
    // In this elongated box the same plane meets only four edges (and two corners).
    CHECK(intersectPlaneWithBox(kBox, diagonal, 0.0).size() == 4);

    // Near the corner (1, 2, 3) the plane cuts off a triangle.
    const double cornerOffset = glm::dot(glm::dvec3(1, 2, 3), diagonal);
    const auto triangle = intersectPlaneWithBox(kBox, diagonal, cornerOffset - 0.1);
    CHECK(triangle.size() == 3);
    checkPolygon(triangle, diagonal, cornerOffset - 0.1);

    CHECK(intersectPlaneWithBox(kBox, diagonal, cornerOffset + 0.1).empty());
    CHECK(intersectPlaneWithBox(kBox, diagonal, cornerOffset).empty());  // touches one corner

    // A plane through two opposite edges: a rectangle across the box, no duplicate vertices.
    const glm::dvec3 n = glm::normalize(glm::dvec3(2, -1, 0));
    const auto across = intersectPlaneWithBox(kBox, n, 0.0);
    CHECK(across.size() == 4);
    checkPolygon(across, n, 0.0);
}

TEST_CASE("every slice of a view-aligned sweep has 3 to 6 vertices", "[slicer]")
{
    const glm::dvec3 n = glm::normalize(glm::dvec3(0.3, -0.7, 0.5));
    const double extent = slicer::extentAlong(kBox, n);
    const auto offsets = slicer::centredOffsets(0.0, extent / 200, 200);
    for (double offset : offsets) {
        const auto p = intersectPlaneWithBox(kBox, n, offset);
        REQUIRE(p.size() >= 3);
        CHECK(p.size() <= 6);
    }
}

TEST_CASE("offsets are centred and ascending; fans triangulate in order", "[slicer]")
{
    const auto offsets = slicer::centredOffsets(1.0, 0.5, 4);
    CHECK(offsets == std::vector<double>{0.25, 0.75, 1.25, 1.75});
    const auto triangles = slicer::triangulate({intersectPlaneWithBox(kBox, {0, 0, 1}, -1),
                                                intersectPlaneWithBox(kBox, {0, 0, 1}, 1)});
    REQUIRE(triangles.size() == 12);
    CHECK(triangles[0].z == -1.0f);
    CHECK(triangles[11].z == 1.0f);
}

TEST_CASE("the visible cells' outer faces: the nearest facing the camera is where a ray enters them, the farthest facing away where it leaves", "[slicer][empty-space]")
{
    // A random pattern of visible cells on an uneven grid; rays in ortho and from an eye. Each
    // ray's entry into (and last exit from) the union of visible cells, from the cells' slab
    // tests, must be the nearest camera-facing (farthest away-facing) face it crosses.
    core::VisibleGrid grid;
    grid.planes = {std::vector<double>{-2.0, -1.1, 0.0, 0.7, 2.0}, std::vector<double>{-1.0, 0.0, 0.5, 1.0},
                   std::vector<double>{-3.0, -1.0, 1.0, 3.0}};
    std::uint32_t state = 777;
    for (int z = 0; z < 3; ++z)
        for (int y = 0; y < 3; ++y)
            for (int x = 0; x < 4; ++x) {
                state = state * 1664525u + 1013904223u;
                if ((state >> 16) % 5 < 2)
                    grid.cells.emplace_back(x, y, z);
            }
    REQUIRE(grid.cells.size() > 6);
    const auto cellBox = [&](glm::ivec3 c) {
        core::Box b;
        for (int a = 0; a < 3; ++a) {
            b.min[a] = grid.planes[static_cast<std::size_t>(a)][static_cast<std::size_t>(c[a])];
            b.max[a] = grid.planes[static_cast<std::size_t>(a)][static_cast<std::size_t>(c[a] + 1)];
        }
        return b;
    };
    // Where the ray crosses a convex planar quad, or nothing.
    const auto crossing = [](const slicer::Polygon& q, const glm::dvec3& o, const glm::dvec3& d) -> std::optional<double> {
        const glm::dvec3 n = glm::cross(q[1] - q[0], q[2] - q[0]);
        const double along = glm::dot(n, d);
        if (std::abs(along) < 1e-12)
            return std::nullopt;
        const double t = glm::dot(n, q[0] - o) / along;
        const glm::dvec3 p = o + t * d;
        for (std::size_t i = 0; i < 4; ++i)
            if (glm::dot(glm::cross(q[(i + 1) % 4] - q[i], p - q[i]), n) < -1e-9)
                return std::nullopt;
        return t;
    };
    int hits = 0;
    for (const bool ortho : {true, false}) {
        const glm::dvec3 eye(7.0, -5.0, 9.0);
        const glm::dvec3 forward = glm::normalize(glm::dvec3(-0.613, 0.4377, -1.0));  // generic: no ray along an edge
        const auto towards = slicer::visibleFaces(grid, ortho, ortho ? forward : eye, true);
        const auto away = slicer::visibleFaces(grid, ortho, ortho ? forward : eye, false);
        CHECK(towards.size() < 6 * grid.cells.size());
        for (double u = -2.5; u <= 2.5; u += 0.173)
            for (double v = -3.5; v <= 3.5; v += 0.191) {
                const glm::dvec3 target(u, 0.37 * v - 0.1, v);
                const glm::dvec3 d = ortho ? forward : glm::normalize(target - eye);
                const glm::dvec3 o = ortho ? target - 20.0 * forward : eye;
                double enter = std::numeric_limits<double>::max(), leave = -1.0;
                bool grazes = false;  // along an edge or through a corner only: either answer holds
                for (const glm::ivec3& c : grid.cells) {
                    double t0 = 0.0, t1 = 0.0;
                    if (!core::clipRay(o, d, cellBox(c), t0, t1))
                        continue;
                    if (t1 > t0 + 1e-9) {
                        enter = std::min(enter, t0);
                        leave = std::max(leave, t1);
                    } else {
                        grazes = true;
                    }
                }
                if (grazes)
                    continue;
                double nearest = std::numeric_limits<double>::max(), farthest = -1.0;
                for (const auto& f : towards)
                    if (const auto t = crossing(f, o, d))
                        nearest = std::min(nearest, *t);
                for (const auto& f : away)
                    if (const auto t = crossing(f, o, d))
                        farthest = std::max(farthest, *t);
                if (leave < 0.0) {
                    CHECK(nearest == std::numeric_limits<double>::max());
                    continue;
                }
                ++hits;
                CHECK(nearest == Approx(enter).margin(1e-6));
                CHECK(farthest == Approx(leave).margin(1e-6));
            }
    }
    CHECK(hits > 100);
}
