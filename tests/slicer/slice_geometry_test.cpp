#include "slicer/slice_geometry.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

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
