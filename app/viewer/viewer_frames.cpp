// cornrow-view's frames (app/viewer/viewer.h): the first pane (drawn in turns while its bricks
// stream), the split view's second pane and their difference, the title, the panes shown in the
// window, the background PSNR against the reference, and the screenshots.

#include "app/viewer/viewer.h"

#include "app/viewer/split_view.h"
#include "app/viewer/viewer_internal.h"
#include "core/gl/frame_timer.h"
#include "core/image/image_io.h"
#include "core/image/image_metrics.h"
#include "reference/reference_renderer.h"

#include <GL/glew.h>
#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdio>
#include <iostream>

namespace cornrow::app::viewer {

void Viewer::render(glm::ivec2 paneSize)
{
    followLabelLevers();
    followOverlayLevers();
    ViewState& s = state_;
    if (s.frame.scene.compositing == core::Compositing::Iso && s.frame.mode != Mode::Ray)
        s.frame.mode = Mode::Ray;  // isosurfaces are the ray caster's
    // Half resolution while dragging keeps llvmpipe interactive.
    renderSize_ = dragging_ ? glm::max(paneSize / 2, glm::ivec2(1)) : paneSize;
    Gpu& g = *gpu_;
    if (!g.first || g.first->size() != renderSize_) {
        g.first = std::make_unique<core::gl::Framebuffer>(renderSize_, core::gl::ColorFormat::RGBA32F);
        g.second = std::make_unique<core::gl::Framebuffer>(renderSize_, core::gl::ColorFormat::RGBA32F);
        g.difference = std::make_unique<core::gl::Framebuffer>(renderSize_, core::gl::ColorFormat::RGBA32F);
    }
    Loaded& l = *loaded_;
    const auto cameraFor = [&](const FrameOptions& f) {
        return core::makeCamera(f.camera, l.volume.extent(), renderSize_, l.volume.boxAxes().axes);
    };
    const FrameOptions first = renderedFrame(s, s.frame.mode, renderSize_);
    double ms = 0.0;
    refusal_.reset();
    splitPsnr_.reset();
    try {
        const core::Scene scene = renderer::buildScene(*l.data, first.mode, first.scene, first.sampling);
        g.camera = cameraFor(first);
        g.referenceSettings = first.scene;
        g.referenceSettings.showGradients = false;  // the reference shades; it shows no gradient colours
        // A bricked frame draws its bricks for streamBudgetMs_ a turn (the rest in the turns
        // after: continueFrame), so the window keeps answering while they stream. The split
        // view's difference needs both panes whole.
        ms = drawFirstPane(first, scene, s.viewer.split ? core::BrickSpan{} : core::BrickSpan{0, streamBudgetMs_});
        if (s.viewer.split && splitRefusal(s).empty()) {
            const FrameOptions other = renderedFrame(s, secondMode(s), renderSize_);
            const core::Scene secondScene = renderer::buildScene(*l.data, other.mode, other.scene, other.sampling);
            l.renderer.draw(other.mode, secondScene, cameraFor(other), other.sampling, *g.second);
            const core::Image a = g.first->read(), b = g.second->read();
            const core::Image map = differenceHeatMap(a, b);
            splitPsnr_ = framePsnr(a, b);
            glBindTexture(GL_TEXTURE_2D, g.difference->colorTexture());
            glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, renderSize_.x, renderSize_.y, GL_RGBA, GL_FLOAT, map.pixels().data());
            glBindTexture(GL_TEXTURE_2D, 0);
        } else if (s.viewer.split) {
            g.second->clear(glm::vec4(0.0f));
            g.difference->clear(glm::vec4(0.12f, 0.12f, 0.14f, 1.0f));  // not black: a black map would read as "equal"
        }
    } catch (const core::SceneError& e) {
        refuseFrame(e);
    }
    streamedMs_ = ms;
    finishTurn(first);
}

void Viewer::continueFrame()
{
    const FrameOptions first = renderedFrame(state_, state_.frame.mode, renderSize_);
    try {
        const core::Scene scene = renderer::buildScene(*loaded_->data, first.mode, first.scene, first.sampling);
        streamedMs_ += drawFirstPane(first, scene, {streaming_->next, streamBudgetMs_});
    } catch (const core::SceneError& e) {
        refuseFrame(e);
    }
    finishTurn(first);
}

double Viewer::drawFirstPane(const FrameOptions& first, const core::Scene& scene, core::BrickSpan span)
{
    Gpu& g = *gpu_;
    renderer::FrameFacts facts;
    const double ms =
        core::gl::timeFrames(1, false, [&] { facts = loaded_->renderer.draw(first.mode, scene, g.camera, first.sampling, *g.first, span); },
                             core::gl::WarmUp::None)
            .medianMs;
    streaming_ = facts.bricks.done() ? std::nullopt : std::optional(facts.bricks);
    filter_ = facts.filter;
    return ms;
}

void Viewer::refuseFrame(const core::SceneError& e)
{
    // What this frame cannot be drawn with (too many planes): said in the panel, and the window
    // stays open for the next change.
    refusal_ = e.what();
    streaming_.reset();
    gpu_->first->clear(glm::vec4(0.0f));
}

void Viewer::finishTurn(const FrameOptions& first)
{
    const ViewState& s = state_;
    Loaded& l = *loaded_;
    // A frame's time is that of all its turns, counted once it is done.
    if (!streaming_) {
        frameMs_ = streamedMs_;
        frameTimes_.push_back(streamedMs_);
        if (frameTimes_.size() > kFrameTimesKept)
            frameTimes_.erase(frameTimes_.begin());
    }
    preintegrationMs_ = l.renderer.textures().lastPreintegrationBuildMs();
    char streaming[64] = "";
    if (streaming_)
        std::snprintf(streaming, sizeof streaming, " - streaming bricks %zu of %zu", streaming_->next, streaming_->drawn);
    char title[512];
    std::snprintf(title, sizeof title, "cornrow-view - %s - %s%s - %dx%d - %.1f ms%s", l.volume.name().c_str(),
                  modeLabel(s.frame.mode, first).c_str(), s.viewer.split ? " (split)" : "", renderSize_.x, renderSize_.y, streamedMs_,
                  streaming);
    title_ = title;
    glfwSetWindowTitle(window_, title);
}

void Viewer::show(const ViewLayout& layout, glm::ivec2 framebuffer)
{
    int windowWidth = 1, windowHeight = 1;
    glfwGetWindowSize(window_, &windowWidth, &windowHeight);
    const glm::dvec2 scale = glm::dvec2(framebuffer) / glm::max(glm::dvec2(windowWidth, windowHeight), glm::dvec2(1.0));
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glViewport(0, 0, framebuffer.x, framebuffer.y);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    const Gpu& g = *gpu_;
    if (!g.first)
        return;
    const core::gl::Framebuffer* panes[] = {g.first.get(), g.second.get(), g.difference.get()};
    for (std::size_t i = 0; i < layout.panes.size(); ++i) {
        // Window pixels from the top left to framebuffer pixels from the bottom left.
        const PixelRect& pane = layout.panes[i];
        const int x0 = static_cast<int>(std::lround(pane.origin.x * scale.x));
        const int x1 = static_cast<int>(std::lround((pane.origin.x + pane.size.x) * scale.x));
        const int y1 = framebuffer.y - static_cast<int>(std::lround(pane.origin.y * scale.y));
        const int y0 = framebuffer.y - static_cast<int>(std::lround((pane.origin.y + pane.size.y) * scale.y));
        glBindFramebuffer(GL_READ_FRAMEBUFFER, panes[i]->name());
        glBlitFramebuffer(0, 0, panes[i]->size().x, panes[i]->size().y, x0, y0, x1, y1, GL_COLOR_BUFFER_BIT, GL_LINEAR);
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
}

void Viewer::writeRequestedScreenshots(glm::ivec2 framebuffer)
{
    if (screenshotRequested_ && gpu_->first && !streaming_) {  // S writes the whole frame
        const auto path = nextFree(screenshotDir_, "cornrow-view", "png");
        attempt([&] {
            core::writePng(path, gpu_->first->read());
            lastScreenshot_ = path;
            std::cout << "cornrow-view: wrote " << path.string() << "\n" << std::flush;
        });
        screenshotRequested_ = false;
    }
    if (windowScreenshotRequested_) {
        // The back buffer as it will be shown: the panes, their labels and the panel.
        std::vector<float> rgba(static_cast<std::size_t>(framebuffer.x) * static_cast<std::size_t>(framebuffer.y) * 4);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
        glReadBuffer(GL_BACK);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, framebuffer.x, framebuffer.y, GL_RGBA, GL_FLOAT, rgba.data());
        core::Image image(framebuffer.x, framebuffer.y);
        for (int y = 0; y < framebuffer.y; ++y)  // GL's row 0 is the bottom
            for (int x = 0; x < framebuffer.x; ++x) {
                const float* p = &rgba[(static_cast<std::size_t>(framebuffer.y - 1 - y) * framebuffer.x + x) * 4];
                image.at(x, y) = glm::vec4(p[0], p[1], p[2], 1.0f);
            }
        const auto path = nextFree(screenshotDir_, "cornrow-window", "png");
        attempt([&] {
            core::writePng(path, image);
            lastWindowScreenshot_ = path;
            std::cout << "cornrow-view: wrote " << path.string() << "\n" << std::flush;
        });
        windowScreenshotRequested_ = false;
    }
}

// The PSNR request: the reference of this scene and view, on another thread, from the frame read
// back once (never every frame), of a whole frame (a request waits while bricks stream). What the
// reference cannot draw (a lit volume whose gradients do not fit memory) is said in the panel.
void Viewer::updatePsnr()
{
    Gpu& g = *gpu_;
    if (psnrRequested_ && !streaming_) {
        if (!g.psnr.valid() && g.first && !refusal_) {
            try {
                const core::Scene scene = renderer::buildScene(*loaded_->data, Mode::Reference, g.referenceSettings, {});
                const core::Image shown = g.first->read();
                g.psnr = std::async(std::launch::async, [scene, camera = g.camera, shown] {
                    const core::Image reference = reference::renderReference(scene, camera, {shown.width(), shown.height()}, {});
                    return core::psnr(core::rmse(shown, reference));
                });
            } catch (const core::InputError& e) {
                error_ = e.what();
            }
        }
        psnrRequested_ = false;
    }
    if (g.psnr.valid() && g.psnr.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
        try {
            referencePsnr_ = g.psnr.get();
        } catch (const core::InputError& e) {
            error_ = e.what();
        }
    }

}

}  // namespace cornrow::app::viewer
