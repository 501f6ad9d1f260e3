#include "core/bricks/brick_ranges.h"

#include "core/parallel.h"
#include "core/scene/preintegration.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>

namespace cornrow::core {

namespace {

float texelAt(const NormalisedVoxels& v, std::size_t i)
{
    switch (v.format) {
    case TextureFormat::R8:
        return static_cast<float>(std::to_integer<std::uint8_t>(v.texels[i])) / 255.0f;
    case TextureFormat::R16: {
        std::uint16_t u = 0;
        std::memcpy(&u, &v.texels[2 * i], 2);
        return static_cast<float>(u) / 65535.0f;
    }
    case TextureFormat::R32F: {
        float f = 0.0f;
        std::memcpy(&f, &v.texels[4 * i], 4);
        return f;
    }
    }
    return 0.0f;
}

}  // namespace

namespace {

BrickRanges emptyRanges(const TextureMapping& mapping, glm::ivec3 dims, int brickSize)
{
    BrickRanges r;
    r.brickSize = brickSize;
    r.dims = dims;
    r.bricks = (dims + brickSize - 1) / brickSize;
    r.mapping = mapping;
    r.range.assign(static_cast<std::size_t>(r.bricks.x) * r.bricks.y * r.bricks.z,
                   glm::vec2(std::numeric_limits<float>::max(), std::numeric_limits<float>::lowest()));
    return r;
}

// The ranges of brick row `bz` (each brick with the voxel beyond each face), from texels that hold
// whole slices from `zBase` on.
void rangesOfRow(BrickRanges& r, const NormalisedVoxels& voxels, int bz, int zBase)
{
    const glm::ivec3 dims = r.dims;
    const int brickSize = r.brickSize;
    const int z0 = std::max(bz * brickSize - 1, 0), z1 = std::min((bz + 1) * brickSize, dims.z - 1);
    for (int z = z0; z <= z1; ++z)
        for (int by = 0; by < r.bricks.y; ++by) {
            const int y0 = std::max(by * brickSize - 1, 0), y1 = std::min((by + 1) * brickSize, dims.y - 1);
            for (int y = y0; y <= y1; ++y)
                for (int bx = 0; bx < r.bricks.x; ++bx) {
                    const int x0 = std::max(bx * brickSize - 1, 0), x1 = std::min((bx + 1) * brickSize, dims.x - 1);
                    glm::vec2& range = r.range[r.index({bx, by, bz})];
                    const std::size_t row = (static_cast<std::size_t>(z - zBase) * dims.y + y) * dims.x;
                    for (int x = x0; x <= x1; ++x) {
                        const float t = texelAt(voxels, row + static_cast<std::size_t>(x));
                        range.x = std::min(range.x, t);
                        range.y = std::max(range.y, t);
                    }
                }
        }
}

}  // namespace

BrickRanges computeBrickRanges(const NormalisedVoxels& voxels, glm::ivec3 dims, int brickSize)
{
    BrickRanges r = emptyRanges(voxels.mapping, dims, brickSize);
    // One brick row of z at a time per thread: each writes only its own bricks.
    parallelFor(0, r.bricks.z, [&](int bz) { rangesOfRow(r, voxels, bz, 0); });
    return r;
}

BrickRanges computeBrickRanges(const Volume& volume, const TexelConversion& conversion, int brickSize)
{
    const glm::ivec3 dims = volume.dims();
    BrickRanges r = emptyRanges(conversion.mapping, dims, brickSize);
    const std::size_t slice = static_cast<std::size_t>(dims.x) * dims.y;
    // Per brick row its slab of slices, normalised on its own and released after: no whole copy,
    // and a mapped volume's pages leave resident memory as the rows are done.
    parallelFor(0, r.bricks.z, [&](int bz) {
        const int z0 = std::max(bz * brickSize - 1, 0), z1 = std::min((bz + 1) * brickSize, dims.z - 1);
        const NormalisedVoxels slab{conversion.format, normaliseRegion(volume, conversion, {0, 0, z0}, {dims.x, dims.y, z1 - z0 + 1}),
                                    conversion.mapping};
        rangesOfRow(r, slab, bz, z0);
        volume.releaseVoxels(static_cast<std::size_t>(z0) * slice, static_cast<std::size_t>(z1 - z0 + 1) * slice);
    });
    return r;
}

std::vector<bool> visibleBricks(const BrickRanges& ranges, const Classifier& classifier)
{
    return visibleBricks(ranges, classifier,
                         classifier.classification == Classification::Preintegrated ? preintegrationMargin()
                                                                                     : kPostClassificationMargin);
}

std::vector<bool> visibleBricks(const BrickRanges& ranges, const Classifier& classifier, double margin)
{
    std::vector<bool> visible(ranges.range.size());

    for (std::size_t i = 0; i < visible.size(); ++i) {
        // The window is monotonic, so the brick's t range is the window of its ends; widened by
        // the GPU table's spacing, over which it interpolates an opacity that starts at a point.
        const glm::vec2 r = ranges.range[i];
        const double t0 = classifier.window.apply(ranges.mapping.toData(r.x)) - margin;
        const double t1 = classifier.window.apply(ranges.mapping.toData(r.y)) + margin;
        visible[i] = classifier.maxOpacity(t0, t1) > 0.0;
    }
    return visible;
}

std::vector<bool> brightBricks(const BrickRanges& ranges, const IntensityWindow& window)
{
    std::vector<bool> bright(ranges.range.size());
    for (std::size_t i = 0; i < bright.size(); ++i)
        bright[i] = !(window.apply(ranges.mapping.toData(ranges.range[i].y)) <= 0.0);  // NaN: bright
    return bright;
}

Box brickBox(const BrickRanges& ranges, glm::ivec3 b, const Box& box, glm::dvec3 spacing)
{
    return {box.min + glm::dvec3(b * ranges.brickSize) * spacing,
            box.min + glm::dvec3(glm::min((b + 1) * ranges.brickSize, ranges.dims)) * spacing};
}

Box visibleBounds(const BrickRanges& ranges, const std::vector<bool>& visible, const Box& box, glm::dvec3 spacing,
                  const Box& clip)
{
    Box bounds{glm::dvec3(std::numeric_limits<double>::max()), glm::dvec3(std::numeric_limits<double>::lowest())};
    for (int z = 0; z < ranges.bricks.z; ++z)
        for (int y = 0; y < ranges.bricks.y; ++y)
            for (int x = 0; x < ranges.bricks.x; ++x)
                if (visible[ranges.index({x, y, z})]) {
                    const Box b = brickBox(ranges, {x, y, z}, box, spacing);
                    bounds.min = glm::min(bounds.min, b.min);
                    bounds.max = glm::max(bounds.max, b.max);
                }
    bounds = {glm::max(bounds.min, clip.min), glm::min(bounds.max, clip.max)};
    return bounds.empty() ? Box{} : bounds;
}

bool fillsBounds(const BrickRanges& ranges, const std::vector<bool>& visible, const Box& box, glm::dvec3 spacing,
                 const Box& bounds)
{
    for (int z = 0; z < ranges.bricks.z; ++z)
        for (int y = 0; y < ranges.bricks.y; ++y)
            for (int x = 0; x < ranges.bricks.x; ++x) {
                const Box b = brickBox(ranges, {x, y, z}, box, spacing);
                const Box inside{glm::max(b.min, bounds.min), glm::min(b.max, bounds.max)};
                if (!inside.empty() && !visible[ranges.index({x, y, z})])
                    return false;
            }
    return true;
}

std::vector<std::vector<Box>> visibleLayers(const BrickRanges& ranges, const std::vector<bool>& visible, const Box& box,
                                            glm::dvec3 spacing, const Box& clip, int axis)
{
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const glm::ivec3 n = ranges.bricks;
    std::vector<std::vector<Box>> layers(static_cast<std::size_t>(n[axis]));
    std::vector<bool> taken(static_cast<std::size_t>(n[u]) * n[v]);
    for (int layer = 0; layer < n[axis]; ++layer) {
        const auto brick = [&](int i, int j) {
            glm::ivec3 b;
            b[axis] = layer;
            b[u] = i;
            b[v] = j;
            return b;
        };
        std::fill(taken.begin(), taken.end(), false);
        const auto free = [&](int i, int j) {
            return visible[ranges.index(brick(i, j))] && !taken[static_cast<std::size_t>(j) * n[u] + i];
        };
        for (int j = 0; j < n[v]; ++j)
            for (int i = 0; i < n[u]; ++i) {
                if (!free(i, j))
                    continue;
                int i1 = i + 1;
                while (i1 < n[u] && free(i1, j))
                    ++i1;
                int j1 = j + 1;
                const auto runFree = [&](int jj) {
                    for (int ii = i; ii < i1; ++ii)
                        if (!free(ii, jj))
                            return false;
                    return true;
                };
                while (j1 < n[v] && runFree(j1))
                    ++j1;
                for (int jj = j; jj < j1; ++jj)
                    for (int ii = i; ii < i1; ++ii)
                        taken[static_cast<std::size_t>(jj) * n[u] + ii] = true;
                const Box merged{brickBox(ranges, brick(i, j), box, spacing).min, brickBox(ranges, brick(i1 - 1, j1 - 1), box, spacing).max};
                const Box cut{glm::max(merged.min, clip.min), glm::min(merged.max, clip.max)};
                if (!cut.empty())
                    layers[static_cast<std::size_t>(layer)].push_back(cut);
            }
    }
    return layers;
}

VisibleGrid visibleGrid(const BrickRanges& ranges, const std::vector<bool>& visible, const Box& box, glm::dvec3 spacing,
                        const Box& clip)
{
    VisibleGrid grid;
    std::array<int, 3> first{};  // the first brick the clip box meets along each axis
    for (int a = 0; a < 3; ++a) {
        auto& planes = grid.planes[static_cast<std::size_t>(a)];
        for (int b = 0; b < ranges.bricks[a]; ++b) {
            glm::ivec3 brick(0);
            brick[a] = b;
            const Box cell = brickBox(ranges, brick, box, spacing);
            if (!(cell.max[a] > clip.min[a] && cell.min[a] < clip.max[a]))
                continue;
            if (planes.empty()) {
                first[static_cast<std::size_t>(a)] = b;
                planes.push_back(std::max(cell.min[a], clip.min[a]));
            }
            planes.push_back(std::min(cell.max[a], clip.max[a]));
        }
    }
    const glm::ivec3 n(static_cast<int>(grid.planes[0].size()) - 1, static_cast<int>(grid.planes[1].size()) - 1,
                       static_cast<int>(grid.planes[2].size()) - 1);
    for (int z = 0; z < n.z; ++z)
        for (int y = 0; y < n.y; ++y)
            for (int x = 0; x < n.x; ++x)
                if (visible[ranges.index(glm::ivec3(x, y, z) + glm::ivec3(first[0], first[1], first[2]))])
                    grid.cells.emplace_back(x, y, z);
    return grid;
}

std::vector<bool> visibleBricks(const BrickLayout& layout, const BrickRanges& ranges, const std::vector<bool>& visible)
{
    std::vector<bool> result(layout.count(), false);
    for (std::size_t i = 0; i < layout.count(); ++i) {
        const glm::ivec3 b = layout.brick(i);
        const glm::ivec3 first = layout.ownedOrigin(b) / ranges.brickSize;
        const glm::ivec3 last = (layout.ownedOrigin(b) + layout.ownedDims(b) - 1) / ranges.brickSize;
        bool any = false;
        for (int z = first.z; z <= last.z && !any; ++z)
            for (int y = first.y; y <= last.y && !any; ++y)
                for (int x = first.x; x <= last.x && !any; ++x)
                    any = visible[ranges.index({x, y, z})];
        result[i] = any;
    }
    return result;
}

}  // namespace cornrow::core
