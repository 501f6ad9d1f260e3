#include "core/bricks/brick_ranges.h"

#include "datasets/volume_spec.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstdint>

using namespace cornrow;

namespace {

core::Classifier classifierWith(core::TransferFunction tf, core::IntensityWindow window)
{
    core::Classifier c;
    c.transferFunction = std::move(tf);
    c.window = window;
    return c;
}

}  // namespace

TEST_CASE("brick ranges cover each brick and the one-voxel apron trilinear interpolation reads", "[unit][empty-space]")
{
    // A step along x at voxel 8: with 8-voxel bricks, brick 0 (voxels 0..7) reads voxel 8 through
    // its apron, so it holds both values; brick 2 (voxels 16..23) only the upper one.
    const auto volume = datasets::loadVolume("synthetic:step:dims=24x8x8,type=uint8,axis=x,at=0.3333");
    const auto voxels = core::normaliseForTexture(volume);
    const auto ranges = core::computeBrickRanges(voxels, volume.dims(), 8);
    REQUIRE(ranges.bricks == glm::ivec3(3, 1, 1));
    const glm::vec2 b0 = ranges.range[ranges.index({0, 0, 0})];
    const glm::vec2 b2 = ranges.range[ranges.index({2, 0, 0})];
    INFO("brick 0 " << b0.x << ".." << b0.y << ", brick 2 " << b2.x << ".." << b2.y);
    CHECK(b0.x < b0.y);
    CHECK(b2.x == b2.y);
    CHECK(b2.x == Approx(b0.y));
}

TEST_CASE("brick ranges taken slab by slab from the volume are those of the whole normalised copy", "[unit][empty-space]")
{
    // Out of core there is no whole copy; every type (float through its range pass), odd dims.
    for (const char* spec : {"synthetic:marschner-lobb:dims=37x29x43,type=uint8", "synthetic:marschner-lobb:dims=37x29x43,type=uint16",
                             "synthetic:marschner-lobb:dims=37x29x43,type=float32", "synthetic:sphere:dims=9x9x70,type=int16"}) {
        INFO(spec);
        const auto volume = datasets::loadVolume(spec);
        const auto whole = core::computeBrickRanges(core::normaliseForTexture(volume), volume.dims(), 8);
        const auto slabs = core::computeBrickRanges(volume, core::texelConversionFor(volume), 8);
        CHECK(slabs.bricks == whole.bricks);
        CHECK(slabs.range == whole.range);
    }
}

TEST_CASE("a brick is visible exactly when the transfer function gives some value of its range opacity", "[unit][empty-space]")
{
    const auto volume = datasets::loadVolume("synthetic:step:dims=24x8x8,type=uint8,axis=x,at=0.3333");
    const auto ranges = core::computeBrickRanges(core::normaliseForTexture(volume), volume.dims(), 8);
    const core::IntensityWindow window = core::IntensityWindow::fromRange(0.0, 1.0);
    // Opacity only above t = 0.5: the low side of the step is empty.
    const core::TransferFunction high({{0.0, {1, 1, 1, 0}}, {0.5, {1, 1, 1, 0}}, {1.0, {1, 1, 1, 1}}}, "high");
    const core::TransferFunction low({{0.0, {1, 1, 1, 1}}, {0.5, {1, 1, 1, 0}}, {1.0, {1, 1, 1, 0}}}, "low");
    const core::TransferFunction none({{0.0, {1, 1, 1, 0}}, {1.0, {1, 1, 1, 0}}}, "none");
    const auto lowValue = ranges.range[ranges.index({0, 0, 0})].x;
    const auto highValue = ranges.range[ranges.index({2, 0, 0})].x;
    REQUIRE(lowValue < 0.5f);
    REQUIRE(highValue > 0.5f);
    const auto visibleHigh = core::visibleBricks(ranges, classifierWith(high, window));
    CHECK(visibleHigh == std::vector<bool>{true, true, true});
    const auto visibleLow = core::visibleBricks(ranges, classifierWith(low, window));
    CHECK(visibleLow == std::vector<bool>{true, true, false});
    CHECK(core::visibleBricks(ranges, classifierWith(none, window)) == std::vector<bool>{false, false, false});
    // A zero-width window is a step at its centre: everything above it has t = 1.
    const auto stepWindow = core::visibleBricks(ranges, classifierWith(low, {0.5 * (lowValue + highValue), 0.0}));
    CHECK(stepWindow == std::vector<bool>{true, true, false});
}

TEST_CASE("layer rectangles cover exactly the visible bricks, once each", "[unit][empty-space]")
{
    // A random pattern of visible bricks, uneven dims (the last bricks are thinner), a clip box
    // that cuts some: every point of a visible brick inside the clip is in exactly one rectangle
    // of its layer, across each axis; no point of a hidden brick is in any.
    core::BrickRanges ranges;
    ranges.dims = {37, 29, 21};
    ranges.bricks = {5, 4, 3};
    std::vector<bool> visible(60);
    std::uint32_t state = 12345;
    for (std::size_t i = 0; i < visible.size(); ++i) {
        state = state * 1664525u + 1013904223u;
        visible[i] = (state >> 16) % 3 != 0;
    }
    const glm::dvec3 spacing(1.0, 0.5, 2.0);
    const core::Box box = core::Box::centred(glm::dvec3(ranges.dims) * spacing);
    const core::Box clip{box.min + glm::dvec3(3.0, 0.0, 5.0), box.max - glm::dvec3(0.0, 2.0, 0.0)};
    std::array<std::vector<std::vector<core::Box>>, 3> layers;
    for (int axis = 0; axis < 3; ++axis)
        layers[static_cast<std::size_t>(axis)] = core::visibleLayers(ranges, visible, box, spacing, clip, axis);
    std::size_t rectangles = 0;
    for (const auto& layer : layers[2])
        rectangles += layer.size();
    CHECK(rectangles < static_cast<std::size_t>(std::count(visible.begin(), visible.end(), true)));  // merged
    const auto inside = [](const core::Box& b, const glm::dvec3& p) {
        return glm::all(glm::greaterThan(p, b.min)) && glm::all(glm::lessThan(p, b.max));
    };
    int checked = 0;
    for (double fz = 0.013; fz < 1.0; fz += 0.031)
        for (double fy = 0.017; fy < 1.0; fy += 0.029)
            for (double fx = 0.011; fx < 1.0; fx += 0.023) {
                const glm::dvec3 p = box.min + glm::dvec3(fx, fy, fz) * box.size();
                const glm::ivec3 voxel(glm::floor((p - box.min) / spacing));
                const glm::ivec3 brick = voxel / ranges.brickSize;
                const bool expected = visible[ranges.index(brick)] && inside(clip, p);
                for (int axis = 0; axis < 3; ++axis) {
                    const auto& layer = layers[static_cast<std::size_t>(axis)][static_cast<std::size_t>(brick[axis])];
                    CHECK(std::count_if(layer.begin(), layer.end(), [&](const core::Box& b) { return inside(b, p); }) == (expected ? 1 : 0));
                }
                ++checked;
            }
    CHECK(checked > 10000);
}

TEST_CASE("the visible grid: brick faces cut to the clip box, and the visible cells in it", "[unit][empty-space]")
{
    core::BrickRanges ranges;
    ranges.dims = {37, 29, 21};
    ranges.bricks = {5, 4, 3};
    std::vector<bool> visible(60);
    for (std::size_t i = 0; i < visible.size(); ++i)
        visible[i] = (i * 7) % 5 < 2;
    const glm::dvec3 spacing(1.0, 0.5, 2.0);
    const core::Box box = core::Box::centred(glm::dvec3(ranges.dims) * spacing);
    const core::Box clip{box.min + glm::dvec3(9.0, 0.0, 5.0), box.max - glm::dvec3(0.0, 2.0, 0.0)};
    const core::VisibleGrid grid = core::visibleGrid(ranges, visible, box, spacing, clip);
    for (int a = 0; a < 3; ++a) {
        const auto& planes = grid.planes[static_cast<std::size_t>(a)];
        REQUIRE(planes.size() >= 2);
        CHECK(planes.front() == clip.min[a]);
        CHECK(planes.back() == clip.max[a]);
        CHECK(std::is_sorted(planes.begin(), planes.end()));
    }
    CHECK(grid.planes[0].size() == 5);  // x from 9 - 18.5 = -9.5: bricks 1..4 remain
    for (double fz = 0.013; fz < 1.0; fz += 0.031)
        for (double fy = 0.017; fy < 1.0; fy += 0.029)
            for (double fx = 0.011; fx < 1.0; fx += 0.023) {
                const glm::dvec3 p = clip.min + glm::dvec3(fx, fy, fz) * clip.size();
                const glm::ivec3 brick = glm::ivec3(glm::floor((p - box.min) / spacing)) / ranges.brickSize;
                glm::ivec3 cell;
                for (int a = 0; a < 3; ++a) {
                    const auto& planes = grid.planes[static_cast<std::size_t>(a)];
                    cell[a] = static_cast<int>(std::upper_bound(planes.begin(), planes.end(), p[a]) - planes.begin()) - 1;
                }
                const bool listed = std::find(grid.cells.begin(), grid.cells.end(), cell) != grid.cells.end();
                CHECK(listed == visible[ranges.index(brick)]);
            }
}
