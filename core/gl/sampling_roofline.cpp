#include "core/gl/sampling_roofline.h"

#include "core/gl/framebuffer.h"
#include "core/gl/scoped_render_state.h"

namespace cornrow::core::gl {

Roofline measureSamplingRoofline(ProgramCache& programs, const VolumeTexture& texture, glm::ivec2 size, int fetches,
                                 int frames, bool gpuTimer)
{
    const Program& program = programs.get({.vertexStage = "common_fullscreen.vert",
                                           .fragmentStage = "bench_roofline.frag",
                                           .chunks = {},
                                           .features = {}});
    const Framebuffer target(size, ColorFormat::RGBA32F);
    const VertexArrayName vertexArray = makeVertexArray();
    const ScopedRenderState restore;
    target.bind();
    glDisable(GL_BLEND);
    program.use();
    program.set("uScalar", 0);
    program.set("uFetches", fetches);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_3D, texture.name());
    glBindVertexArray(vertexArray.name());
    Roofline r;
    r.fetchesPerPixel = fetches;
    r.times = timeFrames(frames, gpuTimer, [] { glDrawArrays(GL_TRIANGLES, 0, 3); });
    r.samplesPerSecond = static_cast<double>(size.x) * size.y * fetches / (r.times.medianMs * 1e-3);
    return r;
}

Roofline measureSlicingRoofline(ProgramCache& programs, const VolumeTexture& texture, glm::ivec2 size, int slices,
                                int frames, bool gpuTimer)
{
    const Program& program = programs.get({.vertexStage = "bench_roofline_slices.vert",
                                           .fragmentStage = "bench_roofline_slices.frag",
                                           .chunks = {},
                                           .features = {}});
    const Framebuffer target(size, ColorFormat::RGBA32F);
    const VertexArrayName vertexArray = makeVertexArray();
    const ScopedRenderState restore;
    target.bind();
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_ONE);
    program.use();
    program.set("uScalar", 0);
    program.set("uSlices", slices);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_3D, texture.name());
    glBindVertexArray(vertexArray.name());
    Roofline r;
    r.fetchesPerPixel = slices;
    r.times = timeFrames(frames, gpuTimer, [&] {
        target.clear(glm::vec4(0.0f));
        glDrawArrays(GL_TRIANGLES, 0, 6 * slices);
    });
    r.samplesPerSecond = static_cast<double>(size.x) * size.y * slices / (r.times.medianMs * 1e-3);
    return r;
}

}  // namespace cornrow::core::gl
