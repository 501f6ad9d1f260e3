#include "slicer/slice_plan.h"

#include "core/error.h"

#include <algorithm>
#include <cmath>

namespace cornrow::slicer {

namespace {

// The smallest |cos| between the planes' normal and a ray through the clip box; tiny (no cut)
// where a ray could run along the planes or the camera is inside the box.
double segmentCosine(const core::Box& clip, const core::Camera& camera, const glm::dvec3& normal)
{
    if (camera.projection == core::Projection::Ortho)
        return std::max(std::abs(glm::dot(camera.forward, normal)), 1e-6);
    if (glm::all(glm::greaterThanEqual(camera.eye, clip.min)) && glm::all(glm::lessThanEqual(camera.eye, clip.max)))
        return 1e-6;
    double smallest = 1.0;
    for (int i = 0; i < 8; ++i) {
        const glm::dvec3 corner(i & 1 ? clip.max.x : clip.min.x, i & 2 ? clip.max.y : clip.min.y, i & 4 ? clip.max.z : clip.min.z);
        smallest = std::min(smallest, glm::dot(glm::normalize(corner - camera.eye), normal));
    }
    return std::max(smallest / 1.01, 1e-6);  // 1% for rounding
}

}  // namespace

SlicePlan planSlices(const core::Scene& scene, const core::Camera& camera, const SlicingSettings& s,
                     const core::EmptySpace* empty)
{
    const core::Volume& volume = *scene.volume;
    const core::Box clip = scene.worldClipBox();
    const glm::dvec3 spacing = volume.spacing();
    SlicePlan plan;
    plan.method = s.method;
    plan.referenceDistance = std::min({spacing.x, spacing.y, spacing.z});
    double extent = 0.0;
    double defaultSpacing = plan.referenceDistance;
    if (s.method == SlicingMethod::ViewAligned) {
        plan.normal = camera.forward;
        extent = extentAlong(clip, plan.normal);
    } else {
        plan.stackAxis = chooseStackAxis(camera.forward);
        plan.normal = glm::dvec3(0.0);
        // Away from the camera, so the planes are listed front to back when offsets ascend.
        plan.normal[plan.stackAxis] = camera.forward[plan.stackAxis] < 0.0 ? -1.0 : 1.0;
        extent = clip.size()[plan.stackAxis];
        defaultSpacing = spacing[plan.stackAxis];  // one plane per voxel layer
    }
    int count = 0;
    if (s.slices) {
        count = *s.slices;
        plan.spacing = extent / count;
    } else {
        plan.spacing = s.step ? *s.step * plan.referenceDistance : defaultSpacing;
        // Enough planes to cover the extent; a whole number of steps inside it.
        count = std::max(1, static_cast<int>(std::floor(extent / plan.spacing + 1e-9)));
    }
    if (count > kMaxSlices)
        throw core::SceneError({core::Setting::Sampling}, std::to_string(count) + " planes, more than the slicers' " +
                                                              std::to_string(kMaxSlices));
    plan.planned = count;
    const double centre = glm::dot(clip.centre(), plan.normal);
    core::Box cut = clip;
    const bool preintegrated = scene.classifier.classification == core::Classification::Preintegrated;
    if (empty) {
        core::Box reach = empty->bounds;
        if (preintegrated && !reach.empty()) {
            // A plane's segment runs to the next plane along each ray, so a plane whose segment
            // reaches into the visible box may lie outside it: the box grows by the longest such
            // segment, the spacing over the smallest cosine between a ray and the normal (at a
            // corner of the clip box: the rays with cosine >= c form a convex cone).
            const double reachOut = plan.spacing / segmentCosine(clip, camera, plan.normal);
            reach = {reach.min - reachOut, reach.max + reachOut};
        }
        cut = core::Box{glm::max(clip.min, reach.min), glm::min(clip.max, reach.max)};
    }
    plan.region = cut;
    const std::vector<double> offsets = centredOffsets(centre, plan.spacing, count);
    plan.firstOffset = offsets.front();
    if (scene.classifier.classification == core::Classification::Preintegrated && !cut.empty())
        plan.entryFaces = entryFaces(clip, camera.projection == core::Projection::Ortho,
                                     camera.projection == core::Projection::Ortho ? camera.forward : camera.eye, cut);
    // Axis-aligned planes (post-classification) are cut to their brick layer's rectangles where
    // those leave holes in the bounds: the rectangles' corners lie on the brick grid, so their
    // shared edges rasterise without cracks (the golden images and the MRI's PSNR are unchanged
    // to the last bit). View-aligned planes keep the bounds, and the renderer skips the empty
    // space inside them by depth (SliceRenderer): cut to merged 3D boxes their polygons met at
    // T-junctions and cracked (seen: 0.4 at box seams); cut to every visible brick apart they
    // were exact, but their hundred thousand small polygons cost more than the fragments saved.
    const bool perLayer = empty && !preintegrated && !empty->fillsBounds && plan.stackAxis >= 0;
    const std::vector<core::Box> whole{cut};
    const double layerStart = -0.5 * volume.extent()[std::max(plan.stackAxis, 0)];
    const double layerThickness = perLayer ? empty->brickSize * spacing[plan.stackAxis] : 1.0;
    // Interior polygons: every vertex further than `reach` (the longest distance along a ray
    // between two planes, with a margin) from each face of the clip box.
    const bool known = scene.compositing == core::Compositing::Dvr && !preintegrated;
    const double reach = 1.01 * plan.spacing / segmentCosine(clip, camera, plan.normal) + 1e-9;
    const core::Box inner{clip.min + reach, clip.max - reach};
    const auto interior = [&](const Polygon& p) {
        return known && !inner.empty() && std::all_of(p.begin(), p.end(), [&](const glm::dvec3& v) {
                   return glm::all(glm::greaterThan(v, inner.min)) && glm::all(glm::lessThan(v, inner.max));
               });
    };
    for (double offset : offsets) {
        if (cut.empty())
            break;
        const std::size_t planeStart = plan.polygons.size();
        const std::vector<core::Box>* boxes = &whole;
        if (perLayer) {
            // The brick layer holding the plane (half open: a plane on a layer face goes to the
            // layer above, whose closed bricks' ranges cover it).
            const double position = offset * plan.normal[plan.stackAxis];
            const auto layer = static_cast<long>(std::floor((position - layerStart) / layerThickness));
            const auto& layers = empty->layers[static_cast<std::size_t>(plan.stackAxis)];
            if (layer < 0 || layer >= static_cast<long>(layers.size()))
                continue;
            boxes = &layers[static_cast<std::size_t>(layer)];
        }
        for (const core::Box& b : *boxes) {
            Polygon polygon = intersectPlaneWithBox(b, plan.normal, offset);
            if (!polygon.empty())
                plan.polygons.push_back(std::move(polygon));
        }
        if (plan.polygons.size() > planeStart) {
            // Interior polygons first: the order within a plane does not matter (they are disjoint).
            const auto split = std::stable_partition(plan.polygons.begin() + static_cast<std::ptrdiff_t>(planeStart),
                                                     plan.polygons.end(), interior);
            plan.interiorCounts.push_back(static_cast<std::size_t>(split - plan.polygons.begin()) - planeStart);
            plan.planeEnds.push_back(plan.polygons.size());
        }
    }
    if (s.method == SlicingMethod::Axis2D) {
        // Planes on voxel-layer centres need one layer; any others blend two.
        const int axis = plan.stackAxis;
        const double layer = spacing[axis];
        const double boxMin = -0.5 * volume.extent()[axis];
        plan.intermediate = std::any_of(plan.polygons.begin(), plan.polygons.end(), [&](const Polygon& p) {
            const double u = (p[0][axis] - boxMin) / layer - 0.5;
            return std::abs(u - std::round(u)) > 1e-6;
        });
    }
    return plan;
}

int sliceApron(const core::Scene& scene, const core::Camera& camera, const SlicePlan& plan)
{
    if (scene.classifier.classification != core::Classification::Preintegrated)
        return 1;
    const core::Box clip = scene.worldClipBox();
    double cosine = segmentCosine(clip, camera, plan.normal);
    if (cosine <= 1e-6 && camera.projection == core::Projection::Perspective) {
        // The eye inside the clip box: the rays within the view's frustum, whose smallest cosine
        // is at one of its corners.
        cosine = 1.0;
        const glm::dmat4 inverse = glm::inverse(camera.viewProjection());
        for (int i = 0; i < 4; ++i) {
            const glm::dvec4 far = inverse * glm::dvec4(i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, 1.0, 1.0);
            cosine = std::min(cosine, std::abs(glm::dot(glm::normalize(glm::dvec3(far) / far.w - camera.eye), plan.normal)));
        }
    }
    const glm::dvec3 spacing = scene.volume->spacing();
    const double reach = plan.spacing / std::max(std::min(cosine, 0.25), 1e-3) / std::min({spacing.x, spacing.y, spacing.z});
    return 1 + static_cast<int>(std::ceil(reach - 1e-9));
}

void checkDrawable(const core::Scene& scene)
{
    if (scene.compositing == core::Compositing::Iso)
        throw core::SceneError({core::Setting::Mode, core::Setting::Compositing},
                               "the slicers composite DVR and MIP; isosurfaces are found by the ray caster and the reference");
    if (scene.needsGradients() && scene.gradientsOnTheFly)
        throw core::SceneError({core::Setting::Mode, core::Setting::GradientSource},
                               "the slicers shade with precomputed gradient textures (RGB8 or RGB16F); on-the-fly "
                               "gradients are the ray caster's");
    scene.checkClassification();
    scene.checkLayers();
}

}  // namespace cornrow::slicer
