#pragma once
// A label layer: a label volume on its own grid, its colour table and which labels it shows, and
// how the shown labels meet the intensity volume. Three styles:
// - Surface: the shown labels as one set whose indicator (1 inside, 0 outside) is interpolated
//   trilinearly (never the ids); the set's boundary is the indicator's 0.5 crossing, drawn as a
//   lit surface of the region's table colour and opacity, normal from the indicator's gradient
//   (central differences one label voxel either side). The intensity around it is drawn by its
//   own transfer function (the scene builder scales its opacity by the layer's context).
// - Tint: each sample's label (the nearest voxel's id) colours it where that label is shown; the
//   opacity is the intensity transfer function's times the label's. Elsewhere the transfer
//   function's own colour.
// - Mask: the intensity drawn by its own transfer function only where the sample's label is
//   shown (the nearest voxel's id; "A where B is one of these regions").
// This header is the CPU twin of shaders/common_labels.glsl: the reference calls these functions,
// the GPU renderers the chunk. GL-free.

#include "core/scene/label_table.h"
#include "core/volume/label_map.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace cornrow::core {

enum class LabelStyle { Surface, Tint, Mask };

// A label volume and its colour table, as a front end loads them (datasets/label_volume.h), every
// id of the volume in the table. `ofTheVolume`: the intensity volume is itself the label volume
// (a NIfTI of intent label given alone), so its ids are no intensities: the surface style draws
// the regions alone.
struct LabelData {
    LabelMap map;
    LabelTable table;
    bool ofTheVolume = false;
};

// Which labels of `table` a list shows: comma-separated ids, names and shell patterns (fnmatch:
// `Cerebelum*`, `*_L`), `*` for all, an item after `!` hidden again (`*,!Vermis*`), in order.
// By id (0..table.maxId()). Throws InputError for an id the table lacks or a name or pattern that
// matches no label.
std::vector<bool> selectLabels(const LabelTable& table, const std::string& list);

// The same list's items with a value each (`Cerebelum*=0.5,7=0`): per-label opacities over the
// table's. Throws InputError as selectLabels does, and for a value outside [0, 1].
std::vector<double> labelOpacities(const LabelTable& table, const std::string& list);

// What the surface style reads beside the ids, per label voxel: the shown set's indicator, and
// the shown label nearest it (its own, else one of its 26 neighbours', else 0), so that the colour
// at a boundary, half a voxel out, is the region's. The indicator is the set's (1 inside, 0
// outside) smoothed by the binomial [1 4 6 4 1] / 16 along each axis (a Gaussian of about one
// voxel), so that its 0.5 crossing is a smooth surface rather than the chamfered blocks of a
// binary field's (or the slice-by-slice steps of a hand-drawn atlas); a voxel of the set that the
// smoothing takes to 1/2 or below is held at kInsideAtLeast, and another voxel taken to 1/2 or
// above at 1 - kInsideAtLeast, so the surface still passes between each shown voxel's centre and
// each other's: no region one voxel thin is lost. Stored as bytes (value / 255), as the GPU's R8 texture holds it.
inline constexpr double kInsideAtLeast = 0.55;
struct LabelSurface {
    std::vector<std::uint8_t> inside;  // the indicator, 0..255
    std::vector<std::uint16_t> nearestShown;
    std::uint64_t generation = 0;  // unique to each made: what the GPU copies key on
};
LabelSurface makeLabelSurface(const LabelMap& map, const std::vector<bool>& shown);

struct LabelLayer {
    const LabelMap* map = nullptr;
    const LabelSurface* surface = nullptr;  // the surface style's
    LabelStyle style = LabelStyle::Surface;
    // By id, 0..entries.size() - 1: straight colour and opacity, opacity 0 where not shown (and
    // for 0, the background).
    std::vector<glm::vec4> entries;
    // Normalised box coordinates of the intensity volume ([0,1]^3 over its voxels' box, texture
    // conventions) -> those of the label volume, through both index-to-world transforms.
    glm::dmat4 boxToLabel{1.0};
    // The surface's gradient: central differences this far either side along each axis of the
    // intensity's box (one voxel of the label volume's smallest spacing), in its normalised box
    // coordinates, and that distance in world units.
    glm::dvec3 gradientDelta{0.0};
    double gradientDistance = 1.0;

    glm::vec4 entry(int id) const { return id < static_cast<int>(entries.size()) ? entries[id] : glm::vec4(0.0f); }
    // Where the intensity box's point p lies in the label volume's normalised coordinates.
    glm::dvec3 labelCoordinate(const glm::dvec3& p) const { return glm::dvec3(boxToLabel * glm::dvec4(p, 1.0)); }
    // The id the style reads at p (nearest voxel, clamped to the edge as the texture is): the
    // label itself for tint, the nearest shown one for surface.
    int idAt(const glm::dvec3& p) const;
    // Surface: the shown set's indicator at p, trilinear with GL's conventions (voxel centres at
    // (i + 0.5) / n, clamp to edge), and its gradient by central differences, in world units.
    double indicatorAt(const glm::dvec3& p) const;
    glm::dvec3 indicatorGradient(const glm::dvec3& p) const;
};

// The boundary between indicator values a (at distance 0) and b (at 1) along a segment, where
// the indicator crosses 1/2: both the GPU and the reference refine the crossing by bisection.
inline bool crossesBoundary(double a, double b) { return (a - 0.5) * (b - 0.5) < 0.0; }

// The transform from the intensity volume's normalised box coordinates to those of another grid
// (dims voxels placed by indexToWorld): a label volume's, an overlay's.
glm::dmat4 boxToGrid(const Volume& intensity, glm::ivec3 dims, const glm::dmat4& indexToWorld);
glm::dmat4 boxToLabel(const Volume& intensity, const LabelMap& map);

}  // namespace cornrow::core
