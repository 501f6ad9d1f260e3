#include "slicer/slice_plan.h"

#include "core/error.h"

#include <algorithm>
#include <cmath>

namespace cornrow::slicer {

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
        throw core::InputError("--slices/--step: " + std::to_string(count) + " planes, more than " +
                               std::to_string(kMaxSlices));
    plan.planned = count;
    const double centre = glm::dot(clip.centre(), plan.normal);
    const core::Box cut = visible ? core::Box{glm::max(clip.min, visible->min), glm::min(clip.max, visible->max)} : clip;
    for (double offset : centredOffsets(centre, plan.spacing, count)) {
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

}  // namespace cornrow::slicer
