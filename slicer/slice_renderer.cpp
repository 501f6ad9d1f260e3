#include "slicer/slice_renderer.h"

#include "core/error.h"
#include "core/gl/chunk_binders.h"
#include "core/gl/scoped_render_state.h"

#include <glm/gtc/type_ptr.hpp>

namespace cornrow::slicer {

SlicePlan SliceRenderer::draw(const core::Scene& scene, const core::Camera& camera, const SlicingSettings& settings,
                              const core::gl::Framebuffer& target)
{
    checkDrawable(scene);
    const bool preintegrated = scene.classifier.classification == core::Classification::Preintegrated;
    // DVR skips empty space: planes are cut to the bounds of the bricks the classifier can show.
    std::optional<core::Box> visible;
    if (scene.compositing == core::Compositing::Dvr && settings.skipEmptySpace)
        visible = textures_.emptySpace(scene.classifier, scene.worldClipBox()).bounds;
    const SlicePlan plan = planSlices(scene, camera, settings, visible);
    const bool stacks = settings.method == SlicingMethod::Axis2D;
    const bool mip = scene.compositing == core::Compositing::Mip;
    // The shared chunks. No preclassified table: a fragment's distance along its ray varies. The
    // pre-integration table is exact for the planes' spacing (a ray along their normal); every
    // other length reads the same table (core::preintegrationTable). Keyed on the spacing, not on
    // a view-dependent distance, so orbiting the camera never rebuilds it.
    const core::gl::ClassificationBinder classification(scene, textures_, {.preclassifiedRatio = std::nullopt,
                                                                           .segmentLength = plan.step()});
    const core::gl::ShadingBinder shading(scene, textures_, stacks ? std::optional<int>(plan.stackAxis) : std::nullopt);

    core::ShaderFeatures features;
    if (stacks) {
        features.enable("SOURCE_STACKS").enable("STACK_AXIS", std::to_string(plan.stackAxis));
        // A pre-integrated segment may end between layers (where a ray enters or leaves the box).
        if (plan.intermediate || preintegrated)
            features.enable("INTERMEDIATE");
    } else {
        features.enable("SOURCE_3D");
    }
    if (mip)
        features.enable("COMPOSITE_MIP");
    classification.enable(features);
    shading.enable(features);
    if (scene.showsGradients())
        features.enable("SHOW_GRADIENTS");
    if (camera.projection == core::Projection::Ortho)
        features.enable("ORTHO");
    const core::gl::Program& program = programs_.get(
        {.vertexStage = "slicer_slices.vert",
         .fragmentStage = "slicer_slices.frag",
         .chunks = core::gl::sharedChunks(),
         .features = features});

    // Pre-integrated, the box's entry faces first (the stretch before the first plane), then the planes.
    std::vector<glm::vec3> vertices = triangulate(plan.entryFaces);
    const auto entryVertices = static_cast<GLsizei>(vertices.size());
    const std::vector<glm::vec3> planes = triangulate(plan.polygons);
    vertices.insert(vertices.end(), planes.begin(), planes.end());
    const core::gl::ScopedRenderState restore;

    // The slicer's own texture, the scalar (a stack or the 3D texture), after the chunks' units.
    const core::Volume& volume = *scene.volume;
    constexpr int scalarUnit = core::gl::kFirstRendererUnit;
    glActiveTexture(GL_TEXTURE0 + scalarUnit);
    if (stacks)
        glBindTexture(GL_TEXTURE_2D_ARRAY, textures_.scalarStack(plan.stackAxis));
    else
        glBindTexture(GL_TEXTURE_3D, textures_.scalar3D().name());

    program.use();
    program.set("uScalar", scalarUnit);
    core::gl::bindWindow(program, textures_, scene.classifier);
    classification.bind(program);
    shading.bind(program);
    if (preintegrated) {
        program.set("uFirstPlane", static_cast<float>(plan.firstOffset));
        program.set("uPlaneCount", static_cast<float>(plan.count()));
    }
    const core::Box box = scene.worldBox();
    program.set("uViewProjection", glm::mat4(camera.viewProjection()));
    program.set("uBoxMin", glm::vec3(box.min));
    program.set("uBoxSize", glm::vec3(box.size()));
    program.set("uEye", glm::vec3(camera.eye));
    program.set("uForward", glm::vec3(camera.forward));
    program.set("uPlaneNormal", glm::vec3(plan.normal));
    program.set("uPlaneSpacing", static_cast<float>(plan.spacing));
    program.set("uReferenceDistance", static_cast<float>(scene.classifier.referenceDistance));
    const core::Box clip = scene.worldClipBox();
    program.set("uClipMin", glm::vec3(clip.min));
    program.set("uClipMax", glm::vec3(clip.max));
    if (stacks)
        program.set("uLayers", static_cast<float>(volume.dims()[plan.stackAxis]));

    target.bind();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    if (mip) {
        glBlendEquation(GL_MAX);
        glBlendFunc(GL_ONE, GL_ONE);
    } else {
        // Front to back, premultiplied: dst += (1 - dst.a) * src.
        glBlendEquation(GL_FUNC_ADD);
        glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_ONE);
    }
    glBindVertexArray(vertexArray_.name());
    glBindBuffer(GL_ARRAY_BUFFER, vertices_.name());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(glm::vec3)), vertices.data(),
                 GL_STREAM_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    GLuint query = 0;
    if (countSamples_) {
        glGenQueries(1, &query);
        glBeginQuery(GL_SAMPLES_PASSED, query);
    }
    if (entryVertices > 0) {
        program.set("uEntryFaces", 1.0f);
        glDrawArrays(GL_TRIANGLES, 0, entryVertices);
    }
    if (preintegrated)
        program.set("uEntryFaces", 0.0f);
    glDrawArrays(GL_TRIANGLES, entryVertices, static_cast<GLsizei>(vertices.size()) - entryVertices);
    if (query) {
        glEndQuery(GL_SAMPLES_PASSED);
        GLuint64 count = 0;
        glGetQueryObjectui64v(query, GL_QUERY_RESULT, &count);
        glDeleteQueries(1, &query);
        samples_ = count;
    }
    return plan;
}

}  // namespace cornrow::slicer
