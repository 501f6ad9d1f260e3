// cornrow-view: the desktop viewer (GLFW 3 + GLX, OpenGL 3.3 core). It renders the scene with any of
// the modes into a float framebuffer and shows it; switching modes keeps the uploaded textures.
// Mouse: left-drag orbits, wheel zooms, right-drag adjusts the window (horizontal: width,
// vertical: centre), middle-drag pans. Keys: 1-4 axis2d, axis3d, view, ray; M cycles DVR, MIP,
// isosurface; L lighting; G gradient colour; + and - the step; J jitter; O opacity correction;
// P post-classification or pre-integrated classification (DVR; the table is rebuilt as the
// transfer function is edited, and its build time shown);
// R resets the view; S writes a numbered screenshot (never overwriting); H help; Esc quits.
// D splits the window: the current mode, a second mode, and their difference as a heat map.
// A Dear ImGui panel shows and sets the same state, the frame time (median of the last 30), a
// small editor of the transfer function's points over the histogram, and on request the current
// view's PSNR against the CPU reference, computed in the background without freezing the window.
// While the mouse drags, frames render at half resolution; when nothing changes, nothing renders.

#include "core/camera.h"
#include "core/error.h"
#include "core/gl/framebuffer.h"
#include "core/gl/frame_timer.h"
#include "core/gl/gl_info.h"
#include "core/gl/program_cache.h"
#include "core/gl/scene_textures.h"
#include "core/image_io.h"
#include "core/preintegration.h"
#include "core/volume_statistics.h"
#include "datasets/volume_spec.h"
#include "gradients/gradient_filter.h"
#include "raycaster/ray_caster.h"
#include "slicer/slice_renderer.h"

#include <GL/glew.h>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <glm/gtc/matrix_transform.hpp>

#include "core/image_metrics.h"
#include "reference/reference_renderer.h"

#include <chrono>
#include <future>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

namespace {

using namespace cornrow;

enum class ViewMode { Axis2D, Axis3D, View, Ray };
const char* kModeNames[] = {"axis2d", "axis3d", "view", "ray"};
const char* kCompositingNames[] = {"DVR", "MIP", "isosurface"};

// Everything the user can change, in one place; `dirty` says the picture must be rendered again.
struct ViewerState {
    ViewMode mode = ViewMode::View;
    core::Compositing compositing = core::Compositing::Dvr;
    bool lighting = true, showGradients = false, jitter = false, opacityCorrection = true, help = false;
    bool preintegrated = false;  // pre-integrated classification (DVR with opacity correction)
    double step = 1.0;  // voxels
    double azimuth = 30.0, elevation = 20.0, zoom = 1.0;
    glm::dvec2 pan{0.0};  // in normalised device coordinates
    core::IntensityWindow window;
    int transferPreset = 1;  // index into TransferFunction::presetNames()
    std::vector<core::TransferPoint> transferPoints = core::TransferFunction::preset("mid-band").points();
    core::Lighting light;  // ambient, diffuse, specular, shininess (enabled is `lighting`)
    bool split = false;
    ViewMode second = ViewMode::Ray;  // the split view's other mode
    bool dirty = true;
    bool dragging = false;
};

struct Input {
    int button = -1;
    double x = 0, y = 0;
};

struct Viewer {
    GLFWwindow* window = nullptr;
    const core::Volume* volume = nullptr;
    core::IntensityWindow dataRange;
    ViewerState state;
    ViewerState initial;
    Input input;
    std::filesystem::path screenshotDir = ".";
    std::deque<double> frameMs;
    bool screenshotRequested = false;  // S: the frame shown, written once it has rendered
    std::vector<float> histogram;  // log counts, for the transfer-function editor
    std::future<double> psnr;      // the PSNR against the reference, when asked for
    std::optional<double> lastPsnr;
    std::optional<double> preintegrationMs;  // the last pre-integration table build
};

Viewer* viewerOf(GLFWwindow* window) { return static_cast<Viewer*>(glfwGetWindowUserPointer(window)); }

std::filesystem::path nextScreenshot(const std::filesystem::path& dir)
{
    for (int n = 1;; ++n) {
        char name[64];
        std::snprintf(name, sizeof name, "cornrow-view-%04d.png", n);
        if (!std::filesystem::exists(dir / name))
            return dir / name;
    }
}

void onKey(GLFWwindow* window, int key, int, int action, int)
{
    if (action != GLFW_PRESS && action != GLFW_REPEAT)
        return;
    if (ImGui::GetIO().WantCaptureKeyboard)
        return;
    Viewer& v = *viewerOf(window);
    ViewerState& s = v.state;
    switch (key) {
    case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(window, GLFW_TRUE); return;
    case GLFW_KEY_1: s.mode = ViewMode::Axis2D; break;
    case GLFW_KEY_2: s.mode = ViewMode::Axis3D; break;
    case GLFW_KEY_3: s.mode = ViewMode::View; break;
    case GLFW_KEY_4: s.mode = ViewMode::Ray; break;
    case GLFW_KEY_M: s.compositing = static_cast<core::Compositing>((static_cast<int>(s.compositing) + 1) % 3); break;
    case GLFW_KEY_L: s.lighting = !s.lighting; break;
    case GLFW_KEY_G: s.showGradients = !s.showGradients; break;
    case GLFW_KEY_J: s.jitter = !s.jitter; break;
    case GLFW_KEY_O: s.opacityCorrection = !s.opacityCorrection; break;
    case GLFW_KEY_P: s.preintegrated = !s.preintegrated; break;
    case GLFW_KEY_H: s.help = !s.help; break;
    case GLFW_KEY_D: s.split = !s.split; break;
    case GLFW_KEY_R: {
        const bool help = s.help;
        s = v.initial;
        s.help = help;
        break;
    }
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD: s.step = std::max(s.step / 2.0, 1.0 / 16); break;  // + : finer
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT: s.step = std::min(s.step * 2.0, 4.0); break;
    case GLFW_KEY_S: v.screenshotRequested = true; return;
    default: return;
    }
    s.dirty = true;
}

void onButton(GLFWwindow* window, int button, int action, int)
{
    Viewer& v = *viewerOf(window);
    if (ImGui::GetIO().WantCaptureMouse && action == GLFW_PRESS)
        return;
    if (action == GLFW_PRESS) {
        v.input.button = button;
        glfwGetCursorPos(window, &v.input.x, &v.input.y);
        v.state.dragging = true;
    } else if (action == GLFW_RELEASE && button == v.input.button) {
        v.input.button = -1;
        v.state.dragging = false;
        v.state.dirty = true;  // the full-resolution frame
    }
}

void onCursor(GLFWwindow* window, double x, double y)
{
    Viewer& v = *viewerOf(window);
    if (v.input.button < 0)
        return;
    const double dx = x - v.input.x, dy = y - v.input.y;
    v.input.x = x;
    v.input.y = y;
    ViewerState& s = v.state;
    int width = 1, height = 1;
    glfwGetWindowSize(window, &width, &height);
    if (v.input.button == GLFW_MOUSE_BUTTON_LEFT) {
        s.azimuth -= dx * 0.4;
        s.elevation = std::clamp(s.elevation + dy * 0.4, -89.0, 89.0);
    } else if (v.input.button == GLFW_MOUSE_BUTTON_RIGHT) {
        // As radiology viewers do: horizontal is the width, vertical the centre.
        const double span = std::max(v.dataRange.width, 1e-12);
        s.window.width = std::max(0.0, s.window.width + dx / width * span);
        s.window.centre -= dy / height * span;
    } else if (v.input.button == GLFW_MOUSE_BUTTON_MIDDLE) {
        s.pan += glm::dvec2(2.0 * dx / width, -2.0 * dy / height);
    }
    s.dirty = true;
}

void onScroll(GLFWwindow* window, double, double dy)
{
    if (ImGui::GetIO().WantCaptureMouse)
        return;
    Viewer& v = *viewerOf(window);
    v.state.zoom = std::clamp(v.state.zoom * std::pow(1.15, dy), 0.1, 100.0);
    v.state.dirty = true;
}

bool panel(Viewer& v, double medianMs)
{
    ViewerState& s = v.state;
    bool changed = false;
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(0.55f);  // the volume stays visible behind the panel
    ImGui::Begin("cornrow");
    int mode = static_cast<int>(s.mode);
    changed |= ImGui::Combo("mode", &mode, kModeNames, 4);
    s.mode = static_cast<ViewMode>(mode);
    int compositing = static_cast<int>(s.compositing);
    changed |= ImGui::Combo("compositing", &compositing, kCompositingNames, 3);
    s.compositing = static_cast<core::Compositing>(compositing);
    float step = static_cast<float>(s.step);
    if (ImGui::SliderFloat("step (voxels)", &step, 1.0f / 16, 4.0f, "%.3f", ImGuiSliderFlags_Logarithmic)) {
        s.step = step;
        changed = true;
    }
    float centre = static_cast<float>(s.window.centre), width = static_cast<float>(s.window.width);
    const float lo = static_cast<float>(v.dataRange.lower()), hi = static_cast<float>(v.dataRange.upper());
    if (ImGui::SliderFloat("window centre", &centre, lo, hi)) {
        s.window.centre = centre;
        changed = true;
    }
    if (ImGui::SliderFloat("window width", &width, 0.0f, hi - lo)) {
        s.window.width = width;
        changed = true;
    }
    static const auto presets = core::TransferFunction::presetNames();
    if (ImGui::BeginCombo("transfer function", presets[static_cast<std::size_t>(s.transferPreset)].c_str())) {
        for (int i = 0; i < static_cast<int>(presets.size()); ++i)
            if (ImGui::Selectable(presets[static_cast<std::size_t>(i)].c_str(), i == s.transferPreset)) {
                s.transferPreset = i;
                s.transferPoints = core::TransferFunction::preset(presets[static_cast<std::size_t>(i)]).points();
                changed = true;
            }
        ImGui::EndCombo();
    }
    if (ImGui::TreeNode("transfer function points")) {
        // The histogram of the data (log counts) behind the points, over the window.
        ImGui::PlotHistogram("##histogram", v.histogram.data(), static_cast<int>(v.histogram.size()), 0, "histogram (log)",
                             0.0f, FLT_MAX, ImVec2(0, 60));
        for (std::size_t i = 0; i < s.transferPoints.size(); ++i) {
            ImGui::PushID(static_cast<int>(i));
            auto& p = s.transferPoints[i];
            float t = static_cast<float>(p.t);
            const float lo = i > 0 ? static_cast<float>(s.transferPoints[i - 1].t) : 0.0f;
            const float hi = i + 1 < s.transferPoints.size() ? static_cast<float>(s.transferPoints[i + 1].t) : 1.0f;
            ImGui::SetNextItemWidth(80);
            if (ImGui::SliderFloat("t", &t, lo, hi)) {
                p.t = t;
                changed = true;
            }
            ImGui::SameLine();
            float rgba[4] = {static_cast<float>(p.rgba.r), static_cast<float>(p.rgba.g), static_cast<float>(p.rgba.b),
                             static_cast<float>(p.rgba.a)};
            if (ImGui::ColorEdit4("rgba", rgba, ImGuiColorEditFlags_NoInputs | ImGuiColorEditFlags_AlphaBar)) {
                p.rgba = glm::dvec4(rgba[0], rgba[1], rgba[2], rgba[3]);
                changed = true;
            }
            ImGui::SameLine();
            if (s.transferPoints.size() > 1 && ImGui::SmallButton("-")) {
                s.transferPoints.erase(s.transferPoints.begin() + static_cast<std::ptrdiff_t>(i));
                changed = true;
                ImGui::PopID();
                break;
            }
            ImGui::PopID();
        }
        if (ImGui::SmallButton("add point")) {
            const auto& last = s.transferPoints.back();
            s.transferPoints.push_back({std::min(last.t + 0.1, 1.0), last.rgba});
            changed = true;
        }
        ImGui::TreePop();
    }
    changed |= ImGui::Checkbox("lighting (L)", &s.lighting);
    if (s.lighting && ImGui::TreeNode("lighting parameters")) {
        float terms[4] = {static_cast<float>(s.light.ambient), static_cast<float>(s.light.diffuse),
                          static_cast<float>(s.light.specular), static_cast<float>(s.light.shininess)};
        changed |= ImGui::SliderFloat("ambient", &terms[0], 0.0f, 1.0f);
        changed |= ImGui::SliderFloat("diffuse", &terms[1], 0.0f, 1.0f);
        changed |= ImGui::SliderFloat("specular", &terms[2], 0.0f, 1.0f);
        changed |= ImGui::SliderFloat("shininess", &terms[3], 1.0f, 128.0f, "%.0f", ImGuiSliderFlags_Logarithmic);
        s.light.ambient = terms[0];
        s.light.diffuse = terms[1];
        s.light.specular = terms[2];
        s.light.shininess = terms[3];
        ImGui::TreePop();
    }
    changed |= ImGui::Checkbox("gradient colour (G)", &s.showGradients);
    changed |= ImGui::Checkbox("opacity correction (O)", &s.opacityCorrection);
    changed |= ImGui::Checkbox("pre-integrated classification (P)", &s.preintegrated);
    if (s.preintegrated && (s.compositing != core::Compositing::Dvr || !s.opacityCorrection))
        ImGui::TextUnformatted("  (DVR with opacity correction only: post now)");
    else if (s.preintegrated && v.preintegrationMs)
        ImGui::Text("  table %dx%d, last built in %.1f ms", core::kPreintegrationTableSize, core::kPreintegrationTableSize,
                    *v.preintegrationMs);
    changed |= ImGui::Checkbox("jitter (J)", &s.jitter);
    changed |= ImGui::Checkbox("split view with difference (D)", &s.split);
    if (s.split) {
        int second = static_cast<int>(s.second);
        changed |= ImGui::Combo("second mode", &second, kModeNames, 4);
        s.second = static_cast<ViewMode>(second);
    }
    ImGui::Text("frame %.1f ms (median of %zu)", medianMs, v.frameMs.size());
    if (v.psnr.valid()) {
        ImGui::TextUnformatted("PSNR against the reference: computing...");
    } else {
        if (ImGui::Button("PSNR against the reference"))
            v.lastPsnr = -1.0;  // a request; run() starts it with the current scene
        if (v.lastPsnr && *v.lastPsnr >= 0.0)
            ImGui::Text("PSNR %.2f dB (for the view when asked)", *v.lastPsnr);
    }
    if (s.help)
        ImGui::TextUnformatted("1-4 mode  M compositing  L light  G gradients\n+/- step  J jitter  O opacity corr.  P pre-integration\n"
                               "R reset  S screenshot  H help  Esc quit\nleft: orbit  wheel: zoom  right: window  middle: pan");
    else
        ImGui::TextUnformatted("H: help");
    ImGui::End();
    return changed;
}

int run(int argc, char** argv)
{
    std::string spec = datasets::kDefaultVolumeSpec;
    std::filesystem::path screenshotDir = ".";
    glm::ivec2 size{800, 600};
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--screenshot-dir" && i + 1 < argc) {
            screenshotDir = argv[++i];
            if (!std::filesystem::is_directory(screenshotDir))
                throw core::InputError("--screenshot-dir " + screenshotDir.string() + ": no such folder");
        } else if (arg == "--size" && i + 1 < argc) {
            if (std::sscanf(argv[++i], "%dx%d", &size.x, &size.y) != 2 || size.x < 64 || size.y < 64)
                throw core::InputError(std::string("--size ") + argv[i] + ": expected WxH, at least 64x64");
        } else if (arg.starts_with("--")) {
            throw core::InputError(arg + ": unknown flag (cornrow-view [SPEC] [--size WxH] [--screenshot-dir DIR])");
        } else {
            spec = arg;
        }
    }
    const core::Volume volume = datasets::loadVolume(spec);
    const auto stats = core::computeStatistics(volume, 64);
    if (!glfwInit())
        throw core::InputError("cornrow-view: no display (GLFW could not initialise; is DISPLAY set?)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    Viewer v;
    v.window = glfwCreateWindow(size.x, size.y, "cornrow-view", nullptr, nullptr);
    if (!v.window) {
        glfwTerminate();
        throw core::InputError("cornrow-view: cannot open an OpenGL 3.3 core window");
    }
    glfwMakeContextCurrent(v.window);
    glfwSwapInterval(1);
    core::gl::loadGlFunctions("glx");
    v.volume = &volume;
    v.screenshotDir = screenshotDir;
    v.dataRange = core::IntensityWindow::fromRange(stats.min, stats.max);
    v.state.window = v.dataRange;
    v.initial = v.state;
    for (std::size_t count : stats.histogram)
        v.histogram.push_back(std::log1p(static_cast<float>(count)));
    glfwSetWindowUserPointer(v.window, &v);

    // Ours first: ImGui 1.86 installs its own and chains to these.
    glfwSetKeyCallback(v.window, onKey);
    glfwSetMouseButtonCallback(v.window, onButton);
    glfwSetCursorPosCallback(v.window, onCursor);
    glfwSetScrollCallback(v.window, onScroll);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui_ImplGlfw_InitForOpenGL(v.window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");

    core::gl::ProgramCache programs;
    core::gl::SceneTextures textures(volume);
    slicer::SliceRenderer slicer(programs, textures);
    raycaster::RayCaster caster(programs, textures);
    std::optional<core::GradientVolume> gradients;
    // The views shown: one, or with D the current mode, the second mode and their difference.
    std::unique_ptr<core::gl::Framebuffer> target, second, difference;
    double medianMs = 0.0;
    core::Scene scene;
    core::Camera camera;

    const auto renderMode = [&](ViewMode mode, const core::gl::Framebuffer& into) {
        if (mode == ViewMode::Ray) {
            caster.draw(scene, camera, {v.state.step, v.state.jitter, core::kDefaultEarlyExit, false}, into);
        } else {
            const auto method = mode == ViewMode::Axis2D   ? slicer::SlicingMethod::Axis2D
                                : mode == ViewMode::Axis3D ? slicer::SlicingMethod::Axis3D
                                                           : slicer::SlicingMethod::ViewAligned;
            slicer.draw(scene, camera, {method, std::nullopt, v.state.step}, into);
        }
    };
    // |luminance difference| x 10 as a black-red-yellow-white heat map.
    const auto heatMap = [](const core::Image& a, const core::Image& b) {
        core::Image out(a.width(), a.height());
        for (std::size_t i = 0; i < out.pixels().size(); ++i) {
            const glm::vec4 d = glm::abs(a.pixels()[i] - b.pixels()[i]);
            const float e = std::clamp(10.0f * (0.2126f * d.r + 0.7152f * d.g + 0.0722f * d.b), 0.0f, 1.0f);
            out.pixels()[i] = glm::vec4(std::min(3.0f * e, 1.0f), std::clamp(3.0f * e - 1.0f, 0.0f, 1.0f),
                                        std::clamp(3.0f * e - 2.0f, 0.0f, 1.0f), 1.0f);
        }
        return out;
    };
    const auto blit = [](const core::gl::Framebuffer& from, int x0, int x1, int height) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, from.name());
        glBlitFramebuffer(0, 0, from.size().x, from.size().y, x0, 0, x1, height, GL_COLOR_BUFFER_BIT, GL_LINEAR);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    };

    while (!glfwWindowShouldClose(v.window)) {
        // Sleep until something happens; a pending frame or a running PSNR keeps the loop going.
        if (v.state.dirty || v.psnr.valid())
            glfwWaitEventsTimeout(v.state.dirty ? 0.0 : 0.1);
        else
            glfwWaitEventsTimeout(0.25);
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        if (panel(v, medianMs))
            v.state.dirty = true;
        ImGui::Render();

        int fbWidth = 1, fbHeight = 1;
        glfwGetFramebufferSize(v.window, &fbWidth, &fbHeight);
        ViewerState& s = v.state;
        const int panels = s.split ? 3 : 1;
        if (s.dirty) {
            // Half resolution while dragging keeps llvmpipe interactive.
            glm::ivec2 renderSize(std::max(fbWidth / panels, 1), std::max(fbHeight, 1));
            if (s.dragging)
                renderSize = glm::max(renderSize / 2, glm::ivec2(1));
            if (!target || target->size() != renderSize) {
                target = std::make_unique<core::gl::Framebuffer>(renderSize, core::gl::ColorFormat::RGBA32F);
                second = std::make_unique<core::gl::Framebuffer>(renderSize, core::gl::ColorFormat::RGBA32F);
                difference = std::make_unique<core::gl::Framebuffer>(renderSize, core::gl::ColorFormat::RGBA32F);
            }
            scene = core::Scene{};
            scene.volume = &volume;
            scene.classifier.window = s.window;
            std::vector<core::TransferPoint> points = s.transferPoints;
            std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.t < b.t; });
            scene.classifier.transferFunction = core::TransferFunction(points, "viewer");
            scene.classifier.opacityCorrection = s.opacityCorrection;
            // Pre-integration classifies DVR segments over their real length; elsewhere post.
            const bool preintegrated = s.preintegrated && s.compositing == core::Compositing::Dvr && s.opacityCorrection;
            scene.classifier.classification = preintegrated ? core::Classification::Preintegrated : core::Classification::Post;
            const glm::dvec3 spacing = volume.spacing();
            scene.classifier.referenceDistance = std::min({spacing.x, spacing.y, spacing.z});
            scene.compositing = s.compositing;
            scene.iso = s.window.centre;
            scene.lighting = s.light;
            scene.lighting.enabled = s.lighting;
            if (s.compositing == core::Compositing::Iso && s.mode != ViewMode::Ray)
                s.mode = ViewMode::Ray;  // isosurfaces are the ray caster's
            const bool slicersOnly = s.mode != ViewMode::Ray && (!s.split || s.second != ViewMode::Ray);
            scene.showGradients = s.showGradients && slicersOnly;
            if (scene.needsGradients()) {
                if (!gradients)
                    gradients = gradients::computeGradients(volume);  // once, on first use
                scene.gradients = &*gradients;
            }
            camera = core::makeCamera({core::Projection::Perspective, s.azimuth, s.elevation, s.zoom}, volume.extent(),
                                      renderSize);
            camera.projectionMatrix = glm::translate(glm::dmat4(1.0), glm::dvec3(s.pan, 0.0)) * camera.projectionMatrix;
            const auto start = std::chrono::steady_clock::now();
            renderMode(s.mode, *target);
            glFinish();
            const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            if (s.split) {
                const ViewMode other = s.compositing == core::Compositing::Iso ? ViewMode::Ray : s.second;
                renderMode(other, *second);
                const core::Image map = heatMap(target->read(), second->read());
                glBindTexture(GL_TEXTURE_2D, difference->colorTexture());
                glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, renderSize.x, renderSize.y, GL_RGBA, GL_FLOAT, map.pixels().data());
                glBindTexture(GL_TEXTURE_2D, 0);
            }
            v.frameMs.push_back(ms);
            if (v.frameMs.size() > 30)
                v.frameMs.pop_front();
            medianMs = core::gl::percentile({v.frameMs.begin(), v.frameMs.end()}, 0.5);
            char title[512];
            std::snprintf(title, sizeof title, "cornrow-view - %s - %s %s%s%s - %.1f ms", volume.name().c_str(),
                          kModeNames[static_cast<int>(s.mode)], kCompositingNames[static_cast<int>(s.compositing)],
                          preintegrated ? " pre-integrated" : "", s.split ? " (split)" : "", ms);
            v.preintegrationMs = textures.lastPreintegrationBuildMs();
            glfwSetWindowTitle(v.window, title);
            s.dirty = false;
        }
        // The PSNR request: the reference of this scene and view, on another thread.
        // Both read the frame back from the GPU only when asked for, never every frame.
        if (v.screenshotRequested && target && !s.dirty) {
            const auto path = nextScreenshot(v.screenshotDir);
            core::writePng(path, target->read());
            std::cout << "cornrow-view: wrote " << path.string() << "\n" << std::flush;
            v.screenshotRequested = false;
        }
        if (v.lastPsnr && *v.lastPsnr < 0.0 && !v.psnr.valid() && target) {
            const core::Image shown = target->read();
            v.psnr = std::async(std::launch::async, [scene, camera, shown] {
                const core::Image reference = reference::renderReference(scene, camera, {shown.width(), shown.height()}, {});
                return core::psnr(core::rmse(shown, reference));
            });
        }
        if (v.psnr.valid() && v.psnr.wait_for(std::chrono::seconds(0)) == std::future_status::ready)
            v.lastPsnr = v.psnr.get();

        // Show the frames, scaled to the window, then the panel on top.
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
        glViewport(0, 0, fbWidth, fbHeight);
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        if (target) {
            const int w = fbWidth / panels;
            blit(*target, 0, w, fbHeight);
            if (s.split) {
                blit(*second, w, 2 * w, fbHeight);
                blit(*difference, 2 * w, 3 * w, fbHeight);
            }
        }
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        glfwSwapBuffers(v.window);
    }
    if (v.psnr.valid())
        v.psnr.wait();
    target.reset();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(v.window);
    glfwTerminate();
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    try {
        return run(argc, argv);
    } catch (const cornrow::core::InputError& e) {
        std::cerr << "cornrow-view: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "cornrow-view: internal error (a bug, please report): " << e.what() << "\n";
        return 1;
    }
}
