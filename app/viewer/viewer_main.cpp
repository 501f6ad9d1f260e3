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

#include "app/options.h"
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
#include "renderer/renderer.h"
#include "renderer/scene_builder.h"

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

using renderer::Mode;
// The modes the viewer shows (keys 1-4), in the order of renderer::Mode.
const char* kModeNames[] = {"axis2d", "axis3d", "view", "ray"};
const char* kCompositingNames[] = {"DVR", "MIP", "isosurface"};

// Everything the user can change, in one place; `dirty` says the picture must be rendered again.
struct ViewerState {
    // The frame, in the vocabulary of `cornrow render` (app/options.h): mode, scene, sampling,
    // camera. The step and the window are always set here.
    app::FrameOptions frame;
    bool help = false;
    bool preintegrated = false;  // asked for; used where it applies (DVR with opacity correction)
    glm::dvec2 pan{0.0};  // in normalised device coordinates
    int transferPreset = 0;  // index into TransferFunction::presetNames(), -1 for a file's
    std::vector<core::TransferPoint> transferPoints;
    bool split = false;
    Mode second = Mode::Ray;  // the split view's other mode
    bool dirty = true;
    bool dragging = false;

    double step() const { return *frame.sampling.step; }
    core::IntensityWindow& window() { return *frame.scene.window; }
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
    std::optional<std::string> refusal;      // why the current frame cannot be drawn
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
    case GLFW_KEY_1: s.frame.mode = Mode::Axis2D; break;
    case GLFW_KEY_2: s.frame.mode = Mode::Axis3D; break;
    case GLFW_KEY_3: s.frame.mode = Mode::View; break;
    case GLFW_KEY_4: s.frame.mode = Mode::Ray; break;
    case GLFW_KEY_M: s.frame.scene.compositing = static_cast<core::Compositing>((static_cast<int>(s.frame.scene.compositing) + 1) % 3); break;
    case GLFW_KEY_L: s.frame.scene.lighting.enabled = !s.frame.scene.lighting.enabled; break;
    case GLFW_KEY_G: s.frame.scene.showGradients = !s.frame.scene.showGradients; break;
    case GLFW_KEY_J: s.frame.sampling.jitter = !s.frame.sampling.jitter; break;
    case GLFW_KEY_O: s.frame.scene.opacityCorrection = !s.frame.scene.opacityCorrection; break;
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
    case GLFW_KEY_KP_ADD: s.frame.sampling.step = std::max(s.step() / 2.0, 1.0 / 16); break;  // + : finer
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT: s.frame.sampling.step = std::min(s.step() * 2.0, 4.0); break;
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
        s.frame.camera.azimuth -= dx * 0.4;
        s.frame.camera.elevation = std::clamp(s.frame.camera.elevation + dy * 0.4, -89.0, 89.0);
    } else if (v.input.button == GLFW_MOUSE_BUTTON_RIGHT) {
        // As radiology viewers do: horizontal is the width, vertical the centre.
        const double span = std::max(v.dataRange.width, 1e-12);
        s.window().width = std::max(0.0, s.window().width + dx / width * span);
        s.window().centre -= dy / height * span;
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
    v.state.frame.camera.zoom = std::clamp(v.state.frame.camera.zoom * std::pow(1.15, dy), 0.1, 100.0);
    v.state.dirty = true;
}

bool panel(Viewer& v, double medianMs)
{
    ViewerState& s = v.state;
    bool changed = false;
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(0.55f);  // the volume stays visible behind the panel
    ImGui::Begin("cornrow");
    int mode = static_cast<int>(s.frame.mode);
    changed |= ImGui::Combo("mode", &mode, kModeNames, 4);
    s.frame.mode = static_cast<Mode>(mode);
    int compositing = static_cast<int>(s.frame.scene.compositing);
    changed |= ImGui::Combo("compositing", &compositing, kCompositingNames, 3);
    s.frame.scene.compositing = static_cast<core::Compositing>(compositing);
    float step = static_cast<float>(s.step());
    if (ImGui::SliderFloat("step (voxels)", &step, 1.0f / 16, 4.0f, "%.3f", ImGuiSliderFlags_Logarithmic)) {
        s.frame.sampling.step = step;
        changed = true;
    }
    float centre = static_cast<float>(s.window().centre), width = static_cast<float>(s.window().width);
    const float lo = static_cast<float>(v.dataRange.lower()), hi = static_cast<float>(v.dataRange.upper());
    if (ImGui::SliderFloat("window centre", &centre, lo, hi)) {
        s.window().centre = centre;
        changed = true;
    }
    if (ImGui::SliderFloat("window width", &width, 0.0f, hi - lo)) {
        s.window().width = width;
        changed = true;
    }
    static const auto presets = core::TransferFunction::presetNames();
    if (ImGui::BeginCombo("transfer function",
                          s.transferPreset >= 0 ? presets[static_cast<std::size_t>(s.transferPreset)].c_str() : "(file)")) {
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
    core::Lighting& light = s.frame.scene.lighting;
    changed |= ImGui::Checkbox("lighting (L)", &light.enabled);
    if (light.enabled && ImGui::TreeNode("lighting parameters")) {
        float terms[4] = {static_cast<float>(light.ambient), static_cast<float>(light.diffuse),
                          static_cast<float>(light.specular), static_cast<float>(light.shininess)};
        changed |= ImGui::SliderFloat("ambient", &terms[0], 0.0f, 1.0f);
        changed |= ImGui::SliderFloat("diffuse", &terms[1], 0.0f, 1.0f);
        changed |= ImGui::SliderFloat("specular", &terms[2], 0.0f, 1.0f);
        changed |= ImGui::SliderFloat("shininess", &terms[3], 1.0f, 128.0f, "%.0f", ImGuiSliderFlags_Logarithmic);
        light.ambient = terms[0];
        light.diffuse = terms[1];
        light.specular = terms[2];
        light.shininess = terms[3];
        ImGui::TreePop();
    }
    changed |= ImGui::Checkbox("gradient colour (G)", &s.frame.scene.showGradients);
    changed |= ImGui::Checkbox("opacity correction (O)", &s.frame.scene.opacityCorrection);
    changed |= ImGui::Checkbox("pre-integrated classification (P)", &s.preintegrated);
    if (s.preintegrated && (s.frame.scene.compositing != core::Compositing::Dvr || !s.frame.scene.opacityCorrection))
        ImGui::TextUnformatted("  (DVR with opacity correction only: post now)");
    else if (s.preintegrated && v.preintegrationMs)
        ImGui::Text("  table %dx%d, last built in %.1f ms", core::kPreintegrationTableSize, core::kPreintegrationTableSize,
                    *v.preintegrationMs);
    changed |= ImGui::Checkbox("jitter (J)", &s.frame.sampling.jitter);
    changed |= ImGui::Checkbox("split view with difference (D)", &s.split);
    if (s.split) {
        int second = static_cast<int>(s.second);
        changed |= ImGui::Combo("second mode", &second, kModeNames, 4);
        s.second = static_cast<Mode>(second);
    }
    if (v.refusal)
        ImGui::TextWrapped("cannot draw this frame: %s", v.refusal->c_str());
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
    const app::ParsedArgs parsed = app::parseArgs(app::Command::View, {argv + 1, argv + argc});
    if (app::answeredHelp(parsed, app::Command::View))
        return 0;
    if (parsed.positional.size() > 1 || (parsed.positional.size() == 1 && parsed.given.contains("--volume")))
        throw core::InputError("'" + parsed.positional.back() + "': one volume only (SPEC or --volume SPEC)");
    app::FrameOptions frame = parsed.options.frame;
    if (!parsed.positional.empty())
        frame.volume = parsed.positional.front();
    if (frame.mode == Mode::Reference || frame.mode == Mode::Slice)
        throw core::InputError("--mode " + std::string(renderer::toString(frame.mode)) +
                               ": the viewer shows axis2d, axis3d, view and ray (cornrow render draws the others)");
    const std::filesystem::path screenshotDir = parsed.options.screenshotDir;
    const glm::ivec2 size = frame.size;
    const core::Volume volume = datasets::loadVolume(frame.volume);
    // Before the viewer, so it outlives the background PSNR job that reads its gradients.
    renderer::SceneData data(volume);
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
    // The frame as the flags describe it, with the step and the window made explicit for the panel.
    frame.sampling.step = frame.sampling.stepFor(frame.mode);
    frame.scene.window = frame.scene.window.value_or(v.dataRange);
    v.state.frame = frame;
    v.state.preintegrated = frame.scene.classification == core::Classification::Preintegrated;
    v.state.transferPoints = frame.scene.transferFunction.points();
    const auto presets = core::TransferFunction::presetNames();
    const auto preset = std::find(presets.begin(), presets.end(), frame.scene.transferFunction.name());
    v.state.transferPreset = preset == presets.end() ? -1 : static_cast<int>(preset - presets.begin());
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

    renderer::Renderer renderer(volume);
    // The views shown: one, or with D the current mode, the second mode and their difference.
    std::unique_ptr<core::gl::Framebuffer> target, second, difference;
    double medianMs = 0.0;
    core::Scene scene, secondScene, referenceScene;
    core::Camera camera;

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
            // The panel's points, sorted, are the transfer function; pre-integration where it applies.
            std::vector<core::TransferPoint> points = s.transferPoints;
            std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.t < b.t; });
            app::FrameOptions frame = s.frame;
            frame.scene.transferFunction = core::TransferFunction(points, "viewer");
            const bool preintegrated = s.preintegrated && frame.scene.compositing == core::Compositing::Dvr &&
                                       frame.scene.opacityCorrection;
            frame.scene.classification = preintegrated ? core::Classification::Preintegrated : core::Classification::Post;
            frame.scene.iso = frame.scene.iso.value_or(s.window().centre);
            if (frame.scene.compositing == core::Compositing::Iso && frame.mode != Mode::Ray)
                s.frame.mode = frame.mode = Mode::Ray;  // isosurfaces are the ray caster's
            // Gradient colours are the slicers'; the ray caster and on-the-fly gradients shade.
            const Mode other = frame.scene.compositing == core::Compositing::Iso ? Mode::Ray : s.second;
            const auto sceneFor = [&](Mode mode) {
                app::FrameOptions f = frame;
                f.scene.showGradients = f.scene.showGradients && renderer::isSlicer(mode);
                if (renderer::isSlicer(mode) && f.scene.gradientSource == renderer::GradientSource::OnTheFly)
                    f.scene.gradientSource = renderer::GradientSource::Rgb16F;
                return renderer::buildScene(data, mode, f.scene, f.sampling);
            };
            camera = core::makeCamera(frame.camera, volume.extent(), renderSize, volume.boxAxes().axes);
            camera.projectionMatrix = glm::translate(glm::dmat4(1.0), glm::dvec3(s.pan, 0.0)) * camera.projectionMatrix;
            double ms = 0.0;
            v.refusal.reset();
            try {
                scene = sceneFor(frame.mode);
                app::FrameOptions f = frame;
                f.scene.showGradients = false;  // the reference shades; it shows no gradient colours
                referenceScene = renderer::buildScene(data, Mode::Reference, f.scene, {});
                ms = core::gl::timeFrames(1, false, [&] { renderer.draw(frame.mode, scene, camera, frame.sampling, *target); },
                                          core::gl::WarmUp::None)
                         .medianMs;
                if (s.split) {
                    secondScene = sceneFor(other);
                    renderer.draw(other, secondScene, camera, frame.sampling, *second);
                    const core::Image map = heatMap(target->read(), second->read());
                    glBindTexture(GL_TEXTURE_2D, difference->colorTexture());
                    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, renderSize.x, renderSize.y, GL_RGBA, GL_FLOAT, map.pixels().data());
                    glBindTexture(GL_TEXTURE_2D, 0);
                }
            } catch (const core::SceneError& e) {
                // What this frame cannot be drawn with (too many planes): said in the panel, and
                // the window stays open for the next change.
                v.refusal = e.what();
                target->clear(glm::vec4(0.0f));
            }
            v.frameMs.push_back(ms);
            if (v.frameMs.size() > 30)
                v.frameMs.pop_front();
            medianMs = core::gl::percentile({v.frameMs.begin(), v.frameMs.end()}, 0.5);
            char title[512];
            std::snprintf(title, sizeof title, "cornrow-view - %s - %s %s%s%s - %.1f ms", volume.name().c_str(),
                          kModeNames[static_cast<int>(s.frame.mode)], kCompositingNames[static_cast<int>(s.frame.scene.compositing)],
                          preintegrated ? " pre-integrated" : "", s.split ? " (split)" : "", ms);
            v.preintegrationMs = renderer.textures().lastPreintegrationBuildMs();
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
            v.psnr = std::async(std::launch::async, [referenceScene, camera, shown] {
                const core::Image reference = reference::renderReference(referenceScene, camera, {shown.width(), shown.height()}, {});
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
