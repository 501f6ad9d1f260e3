#include "core/bricks/brick_order.h"

#include "core/box.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <map>
#include <tuple>

using namespace cornrow;

namespace {

// The cells a ray passes through (more than a touch), nearest first, by the cells' slab tests.
std::vector<glm::ivec3> cellsAlong(const std::array<std::vector<double>, 3>& planes, const glm::dvec3& origin,
                                   const glm::dvec3& direction)
{
    std::vector<std::pair<double, glm::ivec3>> hits;
    for (int z = 0; z + 1 < static_cast<int>(planes[2].size()); ++z)
        for (int y = 0; y + 1 < static_cast<int>(planes[1].size()); ++y)
            for (int x = 0; x + 1 < static_cast<int>(planes[0].size()); ++x) {
                const glm::ivec3 c(x, y, z);
                core::Box box;
                for (int a = 0; a < 3; ++a) {
                    box.min[a] = planes[static_cast<std::size_t>(a)][static_cast<std::size_t>(c[a])];
                    box.max[a] = planes[static_cast<std::size_t>(a)][static_cast<std::size_t>(c[a] + 1)];
                }
                double t0 = 0.0, t1 = 0.0;
                if (core::clipRay(origin, direction, box, t0, t1) && t1 > t0 + 1e-9)
                    hits.emplace_back(t0, c);
            }
    std::sort(hits.begin(), hits.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<glm::ivec3> cells;
    for (const auto& h : hits)
        cells.push_back(h.second);
    return cells;
}

}  // namespace

TEST_CASE("bricks in visibility order: every ray meets them in the order listed, eye outside or inside", "[unit][bricks]")
{
    const std::array<std::vector<double>, 3> planes{std::vector<double>{-4.0, -2.5, -0.5, 0.3, 2.0, 4.0},
                                                    std::vector<double>{-3.0, -1.0, 0.0, 1.5, 3.0},
                                                    std::vector<double>{-2.0, -0.7, 0.9, 2.0}};
    std::uint32_t state = 2024;
    const auto uniform = [&](double lo, double hi) {
        state = state * 1664525u + 1013904223u;
        return lo + (hi - lo) * ((state >> 8) / 16777216.0);
    };
    int rays = 0, orderedPairs = 0;
    for (int trial = 0; trial < 40; ++trial) {
        const bool ortho = trial % 4 == 3;
        // Eyes outside the grid, on every side, and inside it (trial % 4 == 2).
        const glm::dvec3 eye = trial % 4 == 2 ? glm::dvec3(uniform(-3.9, 3.9), uniform(-2.9, 2.9), uniform(-1.9, 1.9))
                                              : glm::dvec3(uniform(-12, 12), uniform(-12, 12), uniform(-12, 12));
        const glm::dvec3 forward = glm::normalize(glm::dvec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)));
        const auto order = core::visibilityOrder(planes, ortho, ortho ? forward : eye);
        REQUIRE(order.size() == 5 * 4 * 3);
        std::map<std::tuple<int, int, int>, std::size_t> position;
        for (std::size_t i = 0; i < order.size(); ++i)
            position[{order[i].x, order[i].y, order[i].z}] = i;
        CHECK(position.size() == order.size());  // each cell once
        for (int r = 0; r < 200; ++r) {
            const glm::dvec3 target(uniform(-4, 4), uniform(-3, 3), uniform(-2, 2));
            const glm::dvec3 direction = ortho ? forward : glm::normalize(target - eye);
            const glm::dvec3 origin = ortho ? target - 30.0 * forward : eye;
            const auto along = cellsAlong(planes, origin, direction);
            ++rays;
            for (std::size_t i = 1; i < along.size(); ++i) {
                INFO("trial " << trial << (ortho ? " ortho" : " perspective"));
                CHECK(position[{along[i - 1].x, along[i - 1].y, along[i - 1].z}] <
                      position[{along[i].x, along[i].y, along[i].z}]);
                ++orderedPairs;
            }
        }
    }
    CHECK(rays == 8000);
    CHECK(orderedPairs > 10000);
    // A degenerate grid (no cells along an axis) orders nothing.
    CHECK(core::visibilityOrder({std::vector<double>{0.0}, std::vector<double>{0.0, 1.0}, std::vector<double>{0.0, 1.0}},
                                false, glm::dvec3(5.0))
              .empty());
}
