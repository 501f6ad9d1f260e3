#pragma once
// Where a slicer puts its planes for one view, GL-free. Three methods:
//   Axis2D       planes perpendicular to the stack axis (the dominant axis of the view
//                direction), one per voxel layer by default; other counts blend two layers.
//   Axis3D       the same planes, any number, through the 3D texture (trilinear).
//   ViewAligned  planes perpendicular to the view direction, one voxel apart by default.
// `slices` sets the count over the clip box's extent along the plane normal; `step` (in voxels of
// the smallest spacing) sets the spacing. Planes are centred on the clip box, so axis3d and view
// cut the same planes at azimuth 0.

#include "core/bricks/brick_order.h"
#include "core/bricks/brick_ranges.h"
#include "core/scene/camera.h"
#include "core/scene/scene.h"
#include "slicer/slice_geometry.h"

#include <optional>

namespace cornrow::slicer {

enum class SlicingMethod { Axis2D, Axis3D, ViewAligned };

struct SlicingSettings {
    SlicingMethod method = SlicingMethod::ViewAligned;
    std::optional<int> slices;
    std::optional<double> step;  // voxels
    // Cut the planes to what can show (the renderer): DVR, what the classifier can make visible;
    // MIP, what the window leaves above 0.
    bool skipEmptySpace = true;
    // DVR: a pixel whose opacity has reached this takes no more planes (1: every plane is drawn).
    double earlyExit = core::kDefaultEarlyExit;
    // Bricked (core/bricks/brick_layout.h): voxels a brick owns along each edge, or 0 for the volume in
    // one texture. Each visible brick draws its part of the same planes, in visibility order.
    int brickSize = 0;
    core::BrickSpan span = {};  // bricked: which bricks this call draws (all, by default)
};

struct SlicePlan {
    SlicingMethod method = SlicingMethod::ViewAligned;
    int stackAxis = -1;        // axis-aligned methods: 0 x, 1 y, 2 z
    glm::dvec3 normal{0.0};    // unit, pointing away from the camera
    double spacing = 0.0;      // world units between planes
    double referenceDistance = 1.0;  // ds0: the smallest voxel spacing
    bool intermediate = false; // axis2d planes that fall between voxel layers
    int planned = 0;           // the planes the settings ask for
    std::vector<Polygon> polygons;  // front to back: those that meet the visible part of the box
    // Where each drawn plane's polygons end in `polygons` (a plane cut to several visible
    // rectangles has several; planes that meet nothing visible are left out).
    std::vector<std::size_t> planeEnds;
    // Post-classification DVR: within each plane the first `interiorCounts[k]` polygons lie so far
    // inside the clip box that no ray through them meets a face before the next or previous plane,
    // so their fragments' length along the ray is the spacing over the cosine: no slab test.
    std::vector<std::size_t> interiorCounts;
    core::Box region;  // the box every polygon lies in: the clip box, cut to what can be seen
    // Pre-integration: the clip box's entry faces (cut as the planes are), drawn before the planes;
    // their fragments own the stretch from where a ray enters the box to the first plane.
    std::vector<Polygon> entryFaces;
    double firstOffset = 0.0;  // of the first plane along the normal (world units)

    int count() const { return planned; }
    double step() const { return spacing / referenceDistance; }  // voxels
    // The distance between samples along the central ray, in voxels: step / |cos(theta)|.
    double sampleDistance(const glm::dvec3& forward) const
    {
        return step() / std::max(std::abs(glm::dot(forward, normal)), 1e-6);
    }
};

// Throws InputError when the settings ask for more planes than kMaxSlices. With `empty` (what the
// classifier leaves visible: core::EmptySpace) the polygons are cut to the visible bricks:
// axis-aligned planes to their brick layer's rectangles, view-aligned planes to each visible
// brick (sliceGrid), pre-integrated ones (whose segments cross brick faces) to their bounds. The planes stay where the clip box
// puts them, so the image is the same, with fewer fragments.
SlicePlan planSlices(const core::Scene& scene, const core::Camera& camera, const SlicingSettings& settings,
                     const core::EmptySpace* empty = nullptr);

inline constexpr int kMaxSlices = 1 << 16;

// The apron bricked slicing needs: a voxel for trilinear (or bilinear and intermediate-layer)
// interpolation; pre-integrated, also the longest segment a fragment reads past its plane (the
// spacing over the smallest cosine between a ray and the normal, with 1/4 as its floor so that a
// camera's turning seldom changes the layout), in voxels of the smallest spacing.
int sliceApron(const core::Scene& scene, const core::Camera& camera, const SlicePlan& plan);

// Throws SceneError for a scene the slicers cannot draw (isosurfaces, on-the-fly gradients,
// pre-integration outside DVR). SliceRenderer::draw asks it, and the scene builder before any GL work.
void checkDrawable(const core::Scene& scene);

}  // namespace cornrow::slicer
