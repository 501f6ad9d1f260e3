#include "raycaster/ray_caster.h"

#include "core/bricks/brick_order.h"
#include "core/error.h"
#include "core/gl/chunk_binders.h"
#include "core/gl/frame_timer.h"
#include "core/gl/scoped_render_state.h"
#include "raycaster/brick_proxy.h"
#include "raycaster/ray_scene_check.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <tuple>
#include <vector>

namespace cornrow::raycaster {

namespace {

// The ray caster's own texture units, after the chunks': entry and exit points, the scalar, and
// for the saturation checks the target so far.
constexpr int kEntryUnit = core::gl::kFirstRendererUnit, kExitUnit = kEntryUnit + 1, kScalarUnit = kEntryUnit + 2,
              kCompositeUnit = kScalarUnit + 1;

// The 36 vertices of a box's faces, counter-clockwise seen from outside.
void appendBox(std::vector<glm::vec3>& out, const core::Box& box)
{
    const auto corner = [&](int c) {
        return glm::vec3(c & 1 ? box.max.x : box.min.x, c & 2 ? box.max.y : box.min.y, c & 4 ? box.max.z : box.min.z);
    };
    static constexpr int kFaces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
    for (const auto& f : kFaces)
        for (int i : {f[0], f[1], f[2], f[0], f[2], f[3]})
            out.push_back(corner(i));
}

}  // namespace

int brickApron(const core::Scene& scene, const RayCastSettings& settings)
{
    const bool readsBefore = scene.compositing == core::Compositing::Iso ||
                             (scene.compositing == core::Compositing::Dvr &&
                              scene.classifier.classification == core::Classification::Preintegrated);
    const glm::dvec3 spacing = scene.volume->spacing();
    const double stepVoxels = settings.step * scene.classifier.referenceDistance / std::min({spacing.x, spacing.y, spacing.z});
    return 1 + (scene.needsGradients() && scene.gradientsOnTheFly ? 1 : 0) +
           (readsBefore ? static_cast<int>(std::ceil(stepVoxels)) : 0);
}

RayCaster::RaySpan RayCaster::raySpan(const core::Scene& scene, const core::Camera& camera, const RayCastSettings& s)
{
    // Where rays sample: the clip box; skipping empty space (DVR: the bricks the classifier can
    // show; MIP: those the window leaves above 0), the visible bricks' bounds, or their outer
    // faces where those hug the visible part more tightly than the bounds do and the camera is in
    // front of the whole clip box (else a face cut by the near plane could hide a stretch of a ray).
    const core::Box clip = scene.worldClipBox();
    // Labels' regions and overlays' maps lie where the intensity's classifier may show nothing.
    if (!s.skipEmptySpace || scene.compositing == core::Compositing::Iso || !scene.skipsEmptySpace())
        return {clip, false};
    const core::EmptySpace& empty = textures_.emptySpace(scene.classifier, clip, scene.compositing == core::Compositing::Mip);
    bool inFront = true;
    for (int i = 0; i < 8; ++i) {
        const glm::dvec3 corner(i & 1 ? clip.max.x : clip.min.x, i & 2 ? clip.max.y : clip.min.y, i & 4 ? clip.max.z : clip.min.z);
        inFront = inFront && -(camera.view * glm::dvec4(corner, 1.0)).z > camera.nearPlane * 1.001;
    }
    const bool proxy = inFront && !empty.bounds.empty() && !empty.fillsBounds;
    if (proxy && empty.generation != proxyGeneration_) {
        proxy_ = visibleBrickFaces(textures_.brickRanges(), empty.visible, scene.worldBox(), scene.volume->spacing(), clip);
        proxyGeneration_ = empty.generation;
    }
    return {empty.bounds, proxy};
}

const core::gl::Program& RayCaster::program(const core::Scene& scene, const RayCastSettings& s, bool proxy,
                                            const core::gl::ClassificationBinder& classification,
                                            const core::gl::ShadingBinder& shading, const core::gl::LabelBinder& labels,
                                            const core::gl::LayerBinder& layers)
{
    using shaders::Feature;
    const bool bricked = s.brickSize > 0;
    shaders::Features features;
    features.enable(scene.compositing == core::Compositing::Iso   ? Feature::CompositeIso
                    : scene.compositing == core::Compositing::Mip ? Feature::CompositeMip
                                                                  : Feature::CompositeDvr);
    classification.enable(features);
    shading.enable(features);
    labels.enable(features);
    layers.enable(features);
    if (s.jitter)
        features.enable(Feature::Jitter);
    if (proxy)
        features.enable(Feature::EntryFromProxy);
    if (countSamples_)
        features.enable(Feature::CountSamples);
    if (bricked)
        features.enable(Feature::Bricked);
    return programs_.get({.vertexStage = bricked ? "raycast_proxy.vert" : "common_fullscreen.vert",
                          .fragmentStage = "raycast.frag",
                          .chunks = core::gl::sharedChunks(),
                          .features = features});
}

void RayCaster::drawEntryAndExit(const core::Camera& camera, glm::ivec2 size)
{
    if (!entry_ || entry_->size() != size) {
        entry_ = std::make_unique<core::gl::Framebuffer>(size, core::gl::ColorFormat::RGBA32F, core::gl::DepthBuffer::Depth24);
        exit_ = std::make_unique<core::gl::Framebuffer>(size, core::gl::ColorFormat::RGBA32F, core::gl::DepthBuffer::Depth24);
    }
    const core::gl::Program& proxy = programs_.get({.vertexStage = "raycast_proxy.vert",
                                                    .fragmentStage = "raycast_proxy.frag",
                                                    .chunks = {},
                                                    .features = {}});
    glBindVertexArray(proxyArray_.name());
    if (!proxy_.empty()) {
        // Uploaded once per rebuild; the vertex array keeps the buffer and its layout.
        glBindBuffer(GL_ARRAY_BUFFER, proxyVertices_.name());
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(proxy_.size() * sizeof(glm::vec3)), proxy_.data(), GL_STATIC_DRAW);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
        proxyVertexCount_ = static_cast<GLsizei>(proxy_.size());
        proxy_.clear();
    }
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    glEnable(GL_CULL_FACE);
    // A mirrored box (LAS) mirrors the view: its outward faces wind clockwise on screen.
    glFrontFace(camera.mirrored() ? GL_CW : GL_CCW);
    proxy.use();
    proxy.set("uViewProjection", glm::mat4(camera.viewProjection()));
    for (const auto& [framebuffer, culled, depthTest, clearDepth] :
         {std::tuple{entry_.get(), GL_BACK, GL_LESS, 1.0}, std::tuple{exit_.get(), GL_FRONT, GL_GREATER, 0.0}}) {
        framebuffer->bind();
        glClearColor(0, 0, 0, 0);
        glClearDepth(clearDepth);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glCullFace(culled);
        glDepthFunc(depthTest);
        glDrawArrays(GL_TRIANGLES, 0, proxyVertexCount_);
    }
    glDepthFunc(GL_LESS);
    glClearDepth(1.0);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
}

core::gl::FramebufferName RayCaster::frameTarget(const core::gl::Framebuffer& target)
{
    core::gl::FramebufferName framebuffer = core::gl::makeFramebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer.name());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target.colorTexture(), 0);
    if (countSamples_)
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, samples_->colorTexture(), 0);
    const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    glDrawBuffers(countSamples_ ? 2 : 1, buffers);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw core::InternalError("ray caster framebuffer incomplete");
    glViewport(0, 0, target.size().x, target.size().y);
    return framebuffer;
}

void RayCaster::setUniforms(const core::gl::Program& caster, const core::Scene& scene, const core::Camera& camera,
                            const RayCastSettings& s, const core::Box& rayBox, glm::ivec2 size)
{
    const core::Volume& volume = *scene.volume;
    const core::Box worldBox = scene.worldBox();
    const core::Box clip = scene.worldClipBox();
    caster.set("uEntry", kEntryUnit);
    caster.set("uExit", kExitUnit);
    caster.set("uScalar", kScalarUnit);
    caster.set("uInverseViewProjection", glm::mat4(glm::inverse(camera.viewProjection())));
    caster.set("uViewProjection", glm::mat4(camera.viewProjection()));
    caster.set("uTargetSize", glm::vec2(size));
    caster.set("uBoxMin", glm::vec3(worldBox.min));
    caster.set("uBoxSize", glm::vec3(worldBox.size()));
    caster.set("uClipMin", glm::vec3(clip.min));
    caster.set("uClipMax", glm::vec3(clip.max));
    caster.set("uRayBoxMin", glm::vec3(rayBox.min));
    caster.set("uRayBoxMax", glm::vec3(rayBox.max));
    const double ds0 = scene.classifier.referenceDistance;
    caster.set("uStep", static_cast<float>(s.step * ds0));
    caster.set("uReferenceDistance", static_cast<float>(ds0));
    caster.set("uEarlyExit", static_cast<float>(s.earlyExit));
    const core::TextureMapping& mapping = textures_.textureMapping();
    caster.set("uIso", static_cast<float>(mapping.toTexture(scene.iso)));
    caster.set("uVoxel", glm::vec3(1.0f) / glm::vec3(volume.dims()));
    caster.set("uSpacing", glm::vec3(volume.spacing()));
    caster.set("uDataScale", static_cast<float>(mapping.scale()));
    caster.set("uVolumeDims", glm::vec3(volume.dims()));
}

void RayCaster::draw(const core::Scene& scene, const core::Camera& camera, const RayCastSettings& s,
                     const core::gl::Framebuffer& target)
{
    checkDrawable(scene);
    bricks_ = {};
    const glm::ivec2 size = target.size();
    const bool bricked = s.brickSize > 0;
    // The shared chunks: classification (every step stands for the same distance, so a
    // preclassified table serves; pre-integrated, the table is exact for a full step), shading.
    const core::gl::ClassificationBinder classification(scene, textures_, {.preclassifiedRatio = s.step, .segmentLength = s.step});
    const core::gl::ShadingBinder shading(scene, textures_, std::nullopt, bricked);
    const core::gl::LabelBinder labels(scene, textures_);
    const core::gl::LayerBinder layers(scene, textures_);
    const RaySpan span = raySpan(scene, camera, s);
    const core::gl::Program& caster = program(scene, s, span.proxy, classification, shading, labels, layers);

    const core::gl::ScopedRenderState restore;
    if (countSamples_ && (!samples_ || samples_->size() != size))
        samples_ = std::make_unique<core::gl::Framebuffer>(size, core::gl::ColorFormat::RGBA32F);
    core::gl::lap(clock_, core::gl::Stage::Setup);
    if (span.box.empty()) {
        // Nothing the classifier can show: no ray to cast (bricked: none of the bricks drawn).
        if (bricked)
            bricks_.total = core::BrickLayout::make(scene.volume->dims(), s.brickSize, brickApron(scene, s)).count();
        target.clear(glm::vec4(0.0f));
        if (countSamples_)
            samples_->clear(glm::vec4(0.0f));
        core::gl::lap(clock_, core::gl::Stage::Clear);
        return;
    }
    if (span.proxy) {
        drawEntryAndExit(camera, size);
        core::gl::lap(clock_, core::gl::Stage::Proxy);
    }
    const core::gl::FramebufferName framebuffer = frameTarget(target);
    if (span.proxy) {
        glActiveTexture(GL_TEXTURE0 + kEntryUnit);
        glBindTexture(GL_TEXTURE_2D, entry_->colorTexture());
        glActiveTexture(GL_TEXTURE0 + kExitUnit);
        glBindTexture(GL_TEXTURE_2D, exit_->colorTexture());
    }
    if (!bricked) {
        glActiveTexture(GL_TEXTURE0 + kScalarUnit);
        glBindTexture(GL_TEXTURE_3D, textures_.scalar3D().name());
    }
    caster.use();
    core::gl::bindWindow(caster, textures_, scene.classifier);
    classification.bind(caster);
    shading.bind(caster);
    labels.bind(caster);
    layers.bind(caster);
    setUniforms(caster, scene, camera, s, span.box, size);
    drawBricks(scene, camera, s, caster, target, framebuffer.name());
    core::gl::lap(clock_, core::gl::Stage::Sampling);
}

void RayCaster::drawBricks(const core::Scene& scene, const core::Camera& camera, const RayCastSettings& s,
                           const core::gl::Program& caster, const core::gl::Framebuffer& target, GLuint framebuffer)
{
    const bool bricked = s.brickSize > 0;
    const bool mip = scene.compositing == core::Compositing::Mip;
    const bool iso = scene.compositing == core::Compositing::Iso;
    // The volume in one texture is one pass, a full-screen triangle that writes every pixel.
    std::optional<core::BrickLayout> layout;
    std::array<std::vector<double>, 3> planes;
    std::vector<core::BrickPart> drawn;
    if (bricked) {
        layout = core::BrickLayout::make(scene.volume->dims(), s.brickSize, brickApron(scene, s));
        const core::Box clip = scene.worldClipBox();
        // The bricks the classifier (MIP: the window) leaves visible; the isosurface samples all.
        const std::vector<bool>* visible =
            s.skipEmptySpace && !iso ? &textures_.visibleBricks(*layout, textures_.emptySpace(scene.classifier, clip, mip)) : nullptr;
        const bool ortho = camera.projection == core::Projection::Ortho;
        planes = layout->planes(scene.worldBox(), scene.volume->spacing());
        drawn = core::visibleParts(*layout, planes, clip, visible, ortho,
                                   ortho ? camera.forward : camera.eye);
        bricks_ = {drawn.size(), layout->count(), drawn.size()};
    }
    const std::size_t passes = bricked ? drawn.size() : 1;
    // Drawn a quarter voxel larger: a pixel on the box's silhouette whose ray the slab test puts
    // in the brick then still gets its fragment (the others find no span and add nothing).
    const glm::dvec3 margin = 0.25 * scene.volume->spacing();
    std::vector<glm::vec3> triangles;
    for (const core::BrickPart& d : drawn)
        appendBox(triangles, {d.part.min - margin, d.part.max + margin});
    // A pixel is done once its opacity reaches the bound (DVR), or at a surface hit (alpha 1):
    // what later bricks would add there is at most 1 - earlyExit, or nothing.
    const bool checks = (iso || (!mip && s.earlyExit < 1.0)) && passes > 1;
    const float doneAt = iso ? 1.0f : static_cast<float>(s.earlyExit);
    const std::size_t every = core::gl::checkInterval(passes);
    if (checks) {
        saturation_.attach(target);
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, saturation_.renderbuffer());
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw core::InternalError("ray caster framebuffer with stencil incomplete");
        glClearStencil(0);
    }
    // A new bricked frame starts clear; one that goes on keeps its colour and its marks.
    const core::BrickSpan span = bricked ? s.span : core::BrickSpan{};
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    if (bricked && span.first == 0)
        glClear(GL_COLOR_BUFFER_BIT | (checks ? GL_STENCIL_BUFFER_BIT : 0));
    const core::gl::Program* saturated = checks ? &programs_.get({.vertexStage = "common_fullscreen.vert",
                                                                  .fragmentStage = "slicer_saturated.frag",
                                                                  .chunks = {},
                                                                  .features = {}})
                                                : nullptr;
    const auto passState = [&] {
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        if (!bricked) {
            glDisable(GL_BLEND);
            glBindVertexArray(emptyArray_.name());
            return;
        }
        glBindVertexArray(brickArray_.name());
        // Under the frame, front to back (premultiplied: what is in front stays); MIP the maximum.
        glEnable(GL_BLEND);
        glBlendEquation(mip ? GL_MAX : GL_FUNC_ADD);
        glBlendFunc(mip ? GL_ONE : GL_ONE_MINUS_DST_ALPHA, GL_ONE);
        // Back faces only: one fragment a pixel whose ray meets the box, the eye inside it too;
        // depth clamped, so no face is lost to the near or far plane.
        glEnable(GL_CULL_FACE);
        glCullFace(GL_FRONT);
        glFrontFace(camera.mirrored() ? GL_CW : GL_CCW);
        glEnable(GL_DEPTH_CLAMP);
        if (checks) {
            glEnable(GL_STENCIL_TEST);
            glStencilFunc(GL_EQUAL, 0, 0xFF);
            glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        }
        caster.use();
    };
    passState();
    if (bricked) {
        glBindBuffer(GL_ARRAY_BUFFER, brickVertices_.name());
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(triangles.size() * sizeof(glm::vec3)), triangles.data(), GL_STREAM_DRAW);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    }
    const auto rectangle = [&](std::size_t i) {
        const core::Box& part = drawn[i].part;
        return core::gl::screenRectangle({part.min - margin, part.max + margin}, camera, target.size());
    };
    runPasses(
        {.count = passes,
         .span = span,
         .checks = checks,
         .checkEvery = every,
         .rectangle = rectangle,
         .check =
             [&](std::size_t, const glm::ivec4& checked) {
                 saturation_.mark(*saturated, target, doneAt, checked, kCompositeUnit);
                 passState();
             },
         .draw =
             [&](std::size_t i) {
                 if (!bricked) {
                     glDrawArrays(GL_TRIANGLES, 0, 3);
                     return;
                 }
                 drawBrick(scene, caster, *layout, core::BrickLayout::ownedBox(planes, drawn[i].brick), drawn[i].brick);
                 glDrawArrays(GL_TRIANGLES, static_cast<GLint>(36 * i), 36);
             }},
        bricked);
    glDisable(GL_DEPTH_CLAMP);
    glDisable(GL_STENCIL_TEST);
    glBlendEquation(GL_FUNC_ADD);
}

void RayCaster::drawBrick(const core::Scene& scene, const core::gl::Program& caster, const core::BrickLayout& layout,
                          const core::Box& owned, const glm::ivec3& b)
{
    glActiveTexture(GL_TEXTURE0 + kScalarUnit);
    glBindTexture(GL_TEXTURE_3D, textures_.scalarBrick(layout, b));
    if (scene.needsGradients() && !scene.gradientsOnTheFly) {
        glActiveTexture(GL_TEXTURE0 + core::gl::kGradientUnit);
        glBindTexture(GL_TEXTURE_3D, textures_.gradientBrick(*scene.gradients, scene.gradientPacking, layout, b));
    }
    caster.set("uBrickMin", glm::vec3(owned.min));
    caster.set("uBrickMax", glm::vec3(owned.max));
    caster.set("uBrickOrigin", glm::vec3(layout.textureOrigin(b)));
    caster.set("uBrickDims", glm::vec3(layout.textureDims(b)));
}

double RayCaster::lastSampleCount() const
{
    if (!samples_)
        return 0.0;
    double total = 0.0;
    const core::Image counts = samples_->read();
    for (const auto& p : counts.pixels())
        total += p.r;
    return total;
}

double RayCaster::meanSamplesPerRay() const
{
    if (!samples_)
        return 0.0;
    double total = 0.0;
    std::size_t rays = 0;
    const core::Image counts = samples_->read();
    for (const auto& p : counts.pixels())
        if (p.r > 0.0f) {
            total += p.r;
            ++rays;
        }
    return rays ? total / static_cast<double>(rays) : 0.0;
}

}  // namespace cornrow::raycaster
