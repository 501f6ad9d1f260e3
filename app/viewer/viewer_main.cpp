// cornrow-view: the desktop viewer (GLFW 3 + GLX, OpenGL 3.3 core). It renders the scene with any of
// the modes into a float framebuffer and shows it; switching modes keeps the uploaded textures.
// Mouse: left-drag orbits, wheel zooms, right-drag adjusts the window (horizontal: width,
// vertical: centre), middle-drag pans. Keys: 1-4 axis2d, axis3d, view, ray; M cycles DVR, MIP,
// isosurface; L lighting; G gradient colour; + and - the step; J jitter; O opacity correction;
// R resets the view; S writes a numbered screenshot (never overwriting); H help; Esc quits.
// A Dear ImGui panel shows and sets the same state and the frame time (median of the last 30).
// While the mouse drags, frames render at half resolution; when nothing changes, nothing renders.
// In progress (issue 7): the split view with a difference heat map (D), the transfer-function
// editor over the histogram, and the PSNR against the reference on request.

#include "core/camera.h"
#include "core/error.h"
#include "core/gl/framebuffer.h"
#include "core/gl/frame_timer.h"
#include "core/gl/gl_info.h"
#include "core/gl/program_cache.h"
#include "core/gl/scene_textures.h"
#include "core/image_io.h"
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

#include <chrono>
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
    double step = 1.0;  // voxels
    double azimuth = 30.0, elevation = 20.0, zoom = 1.0;
    glm::dvec2 pan{0.0};  // in normalised device coordinates
    core::IntensityWindow window;
    int transferPreset = 1;  // index into TransferFunction::presetNames()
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
    std::unique_ptr<core::Image> lastImage;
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

void onKey(GLFWwindow* window, int key, int, int action, int mods)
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
    case GLFW_KEY_H: s.help = !s.help; break;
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
    case GLFW_KEY_S:
        if (v.lastImage) {
            const auto path = nextScreenshot(v.screenshotDir);
            core::writePng(path, *v.lastImage);
            std::cout << "cornrow-view: wrote " << path.string() << "\n" << std::flush;
        }
        return;
    default: return;
    }
    (void)mods;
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
                changed = true;
            }
        ImGui::EndCombo();
    }
    changed |= ImGui::Checkbox("lighting (L)", &s.lighting);
    changed |= ImGui::Checkbox("gradient colour (G)", &s.showGradients);
    changed |= ImGui::Checkbox("opacity correction (O)", &s.opacityCorrection);
    changed |= ImGui::Checkbox("jitter (J)", &s.jitter);
    ImGui::Text("frame %.1f ms (median of %zu)", medianMs, v.frameMs.size());
    if (s.help)
        ImGui::TextUnformatted("1-4 mode  M compositing  L light  G gradients\n+/- step  J jitter  O opacity corr.\n"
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
    const auto stats = core::computeStatistics(volume, 1);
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
    const core::gl::GlInfo gl = core::gl::loadGlFunctions("glx");
    v.volume = &volume;
    v.screenshotDir = screenshotDir;
    v.dataRange = core::IntensityWindow::fromRange(stats.min, stats.max);
    v.state.window = v.dataRange;
    v.initial = v.state;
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
    std::unique_ptr<core::gl::Framebuffer> target;
    double medianMs = 0.0;
    while (!glfwWindowShouldClose(v.window)) {
        // Sleep until something happens; a pending frame keeps the loop running.
        if (v.state.dirty)
            glfwPollEvents();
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
        if (s.dirty) {
            // Half resolution while dragging keeps llvmpipe interactive.
            const glm::ivec2 renderSize = s.dragging ? glm::max(glm::ivec2(fbWidth, fbHeight) / 2, glm::ivec2(1))
                                                     : glm::ivec2(fbWidth, fbHeight);
            if (!target || target->size() != renderSize)
                target = std::make_unique<core::gl::Framebuffer>(renderSize, core::gl::ColorFormat::RGBA32F);
            core::Scene scene;
            scene.volume = &volume;
            scene.classifier.window = s.window;
            scene.classifier.transferFunction =
                core::TransferFunction::preset(core::TransferFunction::presetNames()[static_cast<std::size_t>(s.transferPreset)]);
            scene.classifier.opacityCorrection = s.opacityCorrection;
            const glm::dvec3 spacing = volume.spacing();
            scene.classifier.referenceDistance = std::min({spacing.x, spacing.y, spacing.z});
            scene.compositing = s.compositing;
            scene.iso = s.window.centre;
            scene.lighting.enabled = s.lighting;
            scene.showGradients = s.showGradients && s.mode != ViewMode::Ray;
            if (scene.needsGradients() || (s.lighting && s.compositing == core::Compositing::Iso)) {
                if (!gradients)
                    gradients = gradients::computeGradients(volume);  // once, on first use
                scene.gradients = &*gradients;
            }
            if (s.compositing == core::Compositing::Iso && s.mode != ViewMode::Ray)
                s.mode = ViewMode::Ray;  // isosurfaces are the ray caster's
            core::Camera camera = core::makeCamera({core::Projection::Perspective, s.azimuth, s.elevation, s.zoom},
                                                   volume.extent(), renderSize);
            camera.projectionMatrix = glm::translate(glm::dmat4(1.0), glm::dvec3(s.pan, 0.0)) * camera.projectionMatrix;
            const auto start = std::chrono::steady_clock::now();
            if (s.mode == ViewMode::Ray) {
                caster.draw(scene, camera, {s.step, s.jitter, 0.99, false}, *target);
            } else {
                const auto method = s.mode == ViewMode::Axis2D   ? slicer::SlicingMethod::Axis2D
                                    : s.mode == ViewMode::Axis3D ? slicer::SlicingMethod::Axis3D
                                                                 : slicer::SlicingMethod::ViewAligned;
                slicer.draw(scene, camera, {method, std::nullopt, s.step}, *target);
            }
            glFinish();
            const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            v.frameMs.push_back(ms);
            if (v.frameMs.size() > 30)
                v.frameMs.pop_front();
            medianMs = core::gl::percentile({v.frameMs.begin(), v.frameMs.end()}, 0.5);
            if (!s.dragging)
                v.lastImage = std::make_unique<core::Image>(target->read());
            char title[512];
            std::snprintf(title, sizeof title, "cornrow-view - %s - %s %s - %.1f ms", volume.name().c_str(),
                          kModeNames[static_cast<int>(s.mode)], kCompositingNames[static_cast<int>(s.compositing)], ms);
            glfwSetWindowTitle(v.window, title);
            s.dirty = false;
        }
        // Show the last frame, scaled to the window, then the panel on top.
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
        glViewport(0, 0, fbWidth, fbHeight);
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        if (target) {
            glBindFramebuffer(GL_READ_FRAMEBUFFER, target->name());
            glBlitFramebuffer(0, 0, target->size().x, target->size().y, 0, 0, fbWidth, fbHeight, GL_COLOR_BUFFER_BIT,
                              GL_LINEAR);
            glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
        }
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        glfwSwapBuffers(v.window);
    }
    target.reset();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(v.window);
    glfwTerminate();
    (void)gl;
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
