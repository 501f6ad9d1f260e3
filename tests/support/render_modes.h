#pragma once
// Every renderer behind one call, for the quality and stability tests that compare them: the three
// slicers, the GPU ray caster and the CPU reference, on one scene and one view. Needs a current
// headless context (except for the reference).

#include "core/gl/framebuffer.h"
#include "core/gl/program_cache.h"
#include "core/gl/scene_textures.h"
#include "raycaster/ray_caster.h"
#include "reference/reference_renderer.h"
#include "slicer/slice_renderer.h"

#include <string>

namespace cornrow::test {

enum class Mode { Axis2D, Axis3D, View, Ray, Reference };

inline std::string name(Mode m)
{
    const char* names[] = {"axis2d", "axis3d", "view", "ray", "reference"};
    return names[static_cast<int>(m)];
}

struct ViewSettings {
    core::Projection projection = core::Projection::Ortho;
    double azimuth = 0.0, elevation = 0.0, zoom = 1.0;
    glm::ivec2 size{64, 64};
};

struct Sampling {
    double step = 1.0;            // voxels: plane spacing for the slicers, ray step otherwise
    std::optional<int> slices;    // the slicers: a plane count instead
    double earlyExit = 1.0;
    bool onTheFlyGradients = false;
    reference::ReferenceSource source = reference::ReferenceSource::Grid;
    core::gl::ColorFormat target = core::gl::ColorFormat::RGBA32F;
};

inline Sampling stepOf(double step)
{
    Sampling s;
    s.step = step;
    return s;
}

inline core::Camera cameraFor(const core::Scene& scene, const ViewSettings& v)
{
    return core::makeCamera({v.projection, v.azimuth, v.elevation, v.zoom}, scene.volume->extent(), v.size);
}

inline core::Image renderWith(Mode mode, const core::Scene& scene, const ViewSettings& v, const Sampling& s = {})
{
    const core::Camera camera = cameraFor(scene, v);
    if (mode == Mode::Reference)
        return reference::renderReference(scene, camera, v.size, {s.step, s.source});
    core::gl::ProgramCache programs;
    core::gl::SceneTextures textures(*scene.volume);
    const core::gl::Framebuffer target(v.size, s.target);
    if (mode == Mode::Ray) {
        raycaster::RayCaster caster(programs, textures);
        caster.draw(scene, camera, {s.step, false, s.earlyExit, s.onTheFlyGradients}, target);
    } else {
        slicer::SliceRenderer renderer(programs, textures);
        const auto method = mode == Mode::Axis2D   ? slicer::SlicingMethod::Axis2D
                            : mode == Mode::Axis3D ? slicer::SlicingMethod::Axis3D
                                                   : slicer::SlicingMethod::ViewAligned;
        renderer.draw(scene, camera,
                      {method, s.slices, s.slices ? std::nullopt : std::optional<double>(s.step)}, target);
    }
    return target.read();
}

}  // namespace cornrow::test
