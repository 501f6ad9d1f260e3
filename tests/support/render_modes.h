#pragma once
// Every renderer behind one call, for the quality and stability tests that compare them: the
// Renderer facade (renderer/renderer.h) on one scene and one view, as `render` and `bench` draw.
// Needs a current headless context (except for the reference).

#include "core/gl/framebuffer.h"
#include "renderer/mode.h"
#include "renderer/renderer.h"
#include "renderer/sampling.h"

#include <string>

namespace cornrow::test {

using renderer::Mode;

inline std::string name(Mode m) { return std::string(renderer::toString(m)); }

// The five modes that composite a volume.
inline constexpr auto kCompositingModes = renderer::kCompositingModes;

struct ViewSettings {
    core::Projection projection = core::Projection::Ortho;
    double azimuth = 0.0, elevation = 0.0, zoom = 1.0;
    glm::ivec2 size{64, 64};
    // The tests look along the box's axes: from above, for a box stored along the world's.
    core::View view = core::View::Superior;
};

// The tests sample everything by default (no early termination): they compare images.
inline renderer::Sampling stepOf(double step)
{
    renderer::Sampling s;
    s.step = step;
    s.earlyExit = 1.0;
    return s;
}

inline core::Camera cameraFor(const core::Scene& scene, const ViewSettings& v)
{
    return core::makeCamera({v.projection, v.azimuth, v.elevation, v.zoom, v.view}, scene.volume->extent(), v.size,
                            scene.volume->boxAxes().axes);
}

inline core::Image renderWith(Mode mode, const core::Scene& scene, const ViewSettings& v, const renderer::Sampling& s = stepOf(1.0),
                              core::gl::ColorFormat target = core::gl::ColorFormat::RGBA32F)
{
    renderer::Renderer r(*scene.volume);
    return r.render(mode, scene, cameraFor(scene, v), s, v.size, target);
}

}  // namespace cornrow::test
