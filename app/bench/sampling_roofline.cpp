#include "app/bench/sampling_roofline.h"

#include "core/gl/framebuffer.h"
#include "app/bench/shaders/bench_shaders.h"
#include "core/gl/scoped_render_state.h"
#include "shaders/shader_sources.h"

#include <functional>
#include <string>

namespace cornrow::app::bench {

std::string_view benchShaderSource(std::string_view name)
{
    for (const std::string_view own : embedded::names())
        if (own == name)
            return embedded::source(name);
    return shaders::source(name);
}

namespace {

using namespace core::gl;

// Times one roofline shader: `fetches` trilinear fetches of `texture` per pixel, drawn by `draw`
// into a float target with blending as `blend` says.
Roofline measure(ProgramCache& programs, const std::string& vertexStage, const std::string& fragmentStage,
                 const VolumeTexture& texture, glm::ivec2 size, int fetches, bool blend, int frames, bool gpuTimer,
                 const std::function<void(const Framebuffer&)>& draw)
{
    const Program& program = programs.get(
        {.vertexStage = vertexStage, .fragmentStage = fragmentStage, .chunks = {}, .features = {}, .sources = &benchShaderSource});
    const Framebuffer target(size, ColorFormat::RGBA32F);
    const VertexArrayName vertexArray = makeVertexArray();
    const ScopedRenderState restore;
    target.bind();
    if (blend) {
        // The slicers' front-to-back under operator.
        glEnable(GL_BLEND);
        glBlendEquation(GL_FUNC_ADD);
        glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_ONE);
    } else {
        glDisable(GL_BLEND);
    }
    program.use();
    program.set("uScalar", 0);
    program.set("uFetches", fetches);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_3D, texture.name());
    glBindVertexArray(vertexArray.name());
    Roofline r;
    r.fetchesPerPixel = fetches;
    r.times = timeFrames(frames, gpuTimer, [&] { draw(target); });
    r.samplesPerSecond = static_cast<double>(size.x) * size.y * fetches / (r.times.medianMs * 1e-3);
    return r;
}

}  // namespace

Roofline measureSamplingRoofline(ProgramCache& programs, const VolumeTexture& texture, glm::ivec2 size, int fetches,
                                 int frames, bool gpuTimer)
{
    return measure(programs, "common_fullscreen.vert", "bench_roofline.frag", texture, size, fetches, false, frames,
                   gpuTimer, [](const Framebuffer&) { glDrawArrays(GL_TRIANGLES, 0, 3); });
}

Roofline measureSlicingRoofline(ProgramCache& programs, const VolumeTexture& texture, glm::ivec2 size, int slices,
                                int frames, bool gpuTimer)
{
    return measure(programs, "bench_roofline_slices.vert", "bench_roofline_slices.frag", texture, size, slices, true,
                   frames, gpuTimer, [slices](const Framebuffer& target) {
                       target.clear(glm::vec4(0.0f));
                       glDrawArrays(GL_TRIANGLES, 0, 6 * slices);
                   });
}

}  // namespace cornrow::app::bench
