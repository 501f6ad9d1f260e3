#pragma once
// Empty-space skipping's data (GL-free): the range of normalised values in each brick of
// size^3 voxels, over the voxels trilinear interpolation reads anywhere inside the brick (the
// brick and a one-voxel apron, clamped at the volume's edge as the texture clamps). A brick whose
// whole range the classifier maps to opacity 0 contributes nothing to any DVR ray, whatever the
// step, so the ray caster need not sample it.

#include "core/box.h"
#include "core/bricks/brick_layout.h"
#include "core/scene/classifier.h"
#include "core/volume/texture_data.h"

#include <glm/glm.hpp>

#include <array>
#include <vector>

namespace cornrow::core {

struct BrickRanges {
    int brickSize = 8;            // voxels per brick edge
    glm::ivec3 dims{0};           // the volume's voxels
    glm::ivec3 bricks{0};         // ceil(dims / brickSize)
    std::vector<glm::vec2> range;  // (min, max) in texture units per brick, x fastest
    TextureMapping mapping;  // texture units -> data units, as the voxels'

    std::size_t index(glm::ivec3 b) const
    {
        return (static_cast<std::size_t>(b.z) * bricks.y + b.y) * bricks.x + b.x;
    }
};

BrickRanges computeBrickRanges(const NormalisedVoxels& voxels, glm::ivec3 dims, int brickSize = 8);
// The same ranges from the volume itself, a slab of slices at a time (no whole normalised copy).
BrickRanges computeBrickRanges(const Volume& volume, const TexelConversion& conversion, int brickSize = 8);

// Per brick: can the classifier give any value of its range an opacity above 0? The range's t
// span is widened by `margin`, how far the GPU's interpolated table reaches beyond a feature: by
// default the post-classification table's two texels, or for pre-integration
// core::preintegrationMargin (a segment reads the 2D table between its two ends).
std::vector<bool> visibleBricks(const BrickRanges& ranges, const Classifier& classifier, double margin);
std::vector<bool> visibleBricks(const BrickRanges& ranges, const Classifier& classifier);
inline constexpr double kPostClassificationMargin = 1.0 / 512;

// Per brick: does the window map its largest value above 0? Only those can hold a MIP's maximum;
// every sample elsewhere is windowed to 0.
std::vector<bool> brightBricks(const BrickRanges& ranges, const IntensityWindow& window);

// The world box of brick `b` (`box` the volume's world box, `spacing` its voxel size); the last
// brick along an axis ends at the volume's last voxel.
Box brickBox(const BrickRanges& ranges, glm::ivec3 b, const Box& box, glm::dvec3 spacing);

// The bounding box of the visible bricks, cut to `clip`; empty when none is visible. Outside it
// every sample is transparent, so the slicers cut their planes to it.
Box visibleBounds(const BrickRanges& ranges, const std::vector<bool>& visible, const Box& box, glm::dvec3 spacing,
                  const Box& clip);

// Whether every brick that meets `bounds` is visible: then the bounds are as tight as the
// visible bricks' faces.
bool fillsBounds(const BrickRanges& ranges, const std::vector<bool>& visible, const Box& box, glm::dvec3 spacing,
                 const Box& bounds);

// Per layer of bricks across `axis`, its visible bricks merged into rectangles (greedily, runs
// along the next axis grown over the one after), one brick layer thick and cut to `clip`:
// axis-aligned planes through a layer are cut to these, which hug the visible part closer than
// slices of the 3D boxes do.
std::vector<std::vector<Box>> visibleLayers(const BrickRanges& ranges, const std::vector<bool>& visible, const Box& box,
                                            glm::dvec3 spacing, const Box& clip, int axis);

// The bricks as the cells of a grid cut to the clip box: along each axis the brick faces inside
// the clip box, with the clip box's faces at the ends, and the cells that are visible. Neighbouring
// cells share their faces' coordinates to the bit, so polygons cut from them meet without cracks.
struct VisibleGrid {
    std::array<std::vector<double>, 3> planes;  // ascending; planes[a].size() - 1 cells along a
    std::vector<glm::ivec3> cells;              // the visible ones, x fastest
};

VisibleGrid visibleGrid(const BrickRanges& ranges, const std::vector<bool>& visible, const Box& box, glm::dvec3 spacing,
                        const Box& clip);

// Per brick of `layout` (bricked rendering): whether any of the ranges' bricks that meet its owned
// part is visible. The others' samples are all transparent (or, for MIP, dark), so they are
// neither uploaded nor drawn.
std::vector<bool> visibleBricks(const BrickLayout& layout, const BrickRanges& ranges, const std::vector<bool>& visible);

// What one classifier and clip box leave of a volume: per brick whether it is visible, the
// visible bricks' bounds in the clip box, and whether they fill them. `generation` changes
// whenever the rest does, so users can cache what they build from it.
struct EmptySpace {
    std::vector<bool> visible;
    int brickSize = 8;  // voxels per brick edge
    Box bounds;
    std::array<std::vector<std::vector<Box>>, 3> layers;  // visibleLayers across x, y and z
    VisibleGrid grid;
    bool fillsBounds = true;
    unsigned generation = 0;
};

}  // namespace cornrow::core
