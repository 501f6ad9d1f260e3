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
                     const std::optional<core::Box>& visible)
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
    if (visible) {
        core::Box reach = *visible;
        if (scene.classifier.classification == core::Classification::Preintegrated && !reach.empty()) {
            // A plane's segment runs to the next plane along each ray, so a plane whose segment
            // reaches into the visible box may lie outside it: the box grows by the longest such
            // segment, the spacing over the smallest cosine between a ray and the normal (at a
            // corner of the clip box: the rays with cosine >= c form a convex cone).
            const double reachOut = plan.spacing / segmentCosine(clip, camera, plan.normal);
            reach = {reach.min - reachOut, reach.max + reachOut};
        }
        cut = core::Box{glm::max(clip.min, reach.min), glm::min(clip.max, reach.max)};
    }
    const std::vector<double> offsets = centredOffsets(centre, plan.spacing, count);
    plan.firstOffset = offsets.front();
    if (scene.classifier.classification == core::Classification::Preintegrated && !cut.empty())
        plan.entryFaces = entryFaces(clip, camera.projection == core::Projection::Ortho,
                                     camera.projection == core::Projection::Ortho ? camera.forward : camera.eye, cut);
    for (double offset : offsets) {
        if (cut.empty())
            break;
        Polygon polygon = intersectPlaneWithBox(cut, plan.normal, offset);
        if (!polygon.empty())
            plan.polygons.push_back(std::move(polygon));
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
}

}  // namespace cornrow::slicer
