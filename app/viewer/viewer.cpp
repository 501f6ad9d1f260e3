// cornrow-view's window (app/viewer/viewer.h): the GLFW window and its callbacks, the ImGui
// sidebar, the frames of the panes, and what the panel's buttons do. The logic that needs no GL
// lives beside it: view_state (the frames drawn, the JSON), view_layout (where things go),
// transfer_editor (the curve editor's hit testing and dragging), split_view (the heat map).

#include "app/viewer/viewer.h"

#include "app/render_command_line.h"
#include "app/viewer/split_view.h"
#include "core/scene/camera.h"
#include "core/error.h"
#include "core/gl/frame_timer.h"
#include "core/gl/framebuffer.h"
#include "core/gl/gl_info.h"
#include "core/image/image_io.h"
#include "core/image/image_metrics.h"
#include "core/scene/preintegration.h"
#include "core/volume/volume_statistics.h"
#include "datasets/volume_spec.h"
#include "reference/reference_renderer.h"
#include "renderer/renderer.h"
#include "renderer/scene_builder.h"

#include <GL/glew.h>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <future>
#include <iostream>

namespace cornrow::app::viewer {

namespace {

const char* kModeNames[] = {"axis2d", "axis3d", "view", "ray"};
const char* kCompositingNames[] = {"DVR", "MIP", "isosurface"};
constexpr std::size_t kFrameTimesKept = 30;

// The next free numbered file `prefix-NNNN.ext` in `dir`: nothing is ever overwritten.
std::filesystem::path nextFree(const std::filesystem::path& dir, const char* prefix, const char* extension)
{
    for (int n = 1;; ++n) {
        char name[96];
        std::snprintf(name, sizeof name, "%s-%04d.%s", prefix, n, extension);
        if (!std::filesystem::exists(dir / name))
            return dir / name;
    }
}

std::string modeLabel(Mode mode, const FrameOptions& frame)
{
    std::string label = std::string(renderer::toString(mode)) + " " +
                        kCompositingNames[static_cast<int>(frame.scene.compositing)];
    if (preintegrationApplies(frame))
        label += " pre-integrated";
    return label;
}

void copyInto(char* buffer, std::size_t size, const std::string& text)
{
    std::snprintf(buffer, size, "%s", text.c_str());
}

ImU32 colour(glm::vec3 c, float alpha = 1.0f) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, alpha)); }

}  // namespace

// What one volume brings: everything a new volume replaces. The scene data and the renderer
// refer to the volume, so the three live and die together.
struct Viewer::Loaded {
    Loaded(core::Volume v, std::string spec)
        : volume(std::move(v)), data(volume), stats(core::computeStatistics(volume, 256)), spec(std::move(spec)), renderer(volume)
    {
        for (std::size_t count : stats.histogram)
            histogram.push_back(std::log1p(static_cast<float>(count)));
        histogramMax = histogram.empty() ? 1.0f : std::max(*std::max_element(histogram.begin(), histogram.end()), 1e-6f);
    }
    core::Volume volume;
    renderer::SceneData data;
    core::VolumeStatistics stats;
    std::vector<float> histogram;  // log counts over [stats.min, stats.max], for the editor
    float histogramMax = 1.0f;
    std::string spec;
    renderer::Renderer renderer;
};

// The GL side of the panes, and the background PSNR against the reference.
struct Viewer::Gpu {
    std::unique_ptr<core::gl::Framebuffer> first, second, difference;
    std::future<double> psnr;
    renderer::SceneSettings referenceSettings;  // of the first pane's frame, for the PSNR
    core::Camera camera;
};

Viewer& Viewer::of(GLFWwindow* window) { return *static_cast<Viewer*>(glfwGetWindowUserPointer(window)); }

Viewer::Viewer(const ViewerOptions& options) : screenshotDir_(options.screenshotDir), gpu_(std::make_unique<Gpu>())
{
    FrameOptions frame = options.frame;
    if (std::find(kViewerModes.begin(), kViewerModes.end(), frame.mode) == kViewerModes.end())
        throw core::InputError("--mode " + std::string(renderer::toString(frame.mode)) +
                               ": the viewer shows axis2d, axis3d, view and ray (cornrow render draws the others)");
    // The volume before the window: a bad file is said without a window flashing up.
    auto volume = datasets::loadVolume(frame.volume);
    if (!glfwInit()) {
        const char* why = nullptr;
        glfwGetError(&why);
        throw core::InputError(std::string("no display (GLFW could not initialise: ") + (why ? why : "no reason given") +
                               "; is DISPLAY set?)");
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    window_ = glfwCreateWindow(frame.size.x, frame.size.y, "cornrow-view", nullptr, nullptr);
    if (!window_) {
        glfwTerminate();
        throw core::InputError("cannot open an OpenGL 3.3 core window");
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(1);
    core::gl::loadGlFunctions("glx");
    loaded_ = std::make_unique<Loaded>(std::move(volume), frame.volume);

    // The frame as the flags describe it, with the step and the window made explicit for the panel.
    frame.sampling.step = frame.sampling.stepFor(frame.mode);
    frame.scene.window = frame.scene.window.value_or(
        frame.scene.transferFunction.dataWindow().value_or(loaded_->data.defaultWindow()));
    state_.frame = frame;
    initial_ = state_;
    copyInto(volumePath_, sizeof volumePath_, frame.volume);
    copyInto(tfPath_, sizeof tfPath_, (screenshotDir_ / "cornrow-view-tf.json").string());
    copyInto(viewPath_, sizeof viewPath_, (screenshotDir_ / "cornrow-view-state.json").string());

    glfwSetWindowUserPointer(window_, this);
    // Ours first: ImGui installs its own and chains to these.
    glfwSetKeyCallback(window_, onKey);
    glfwSetMouseButtonCallback(window_, onButton);
    glfwSetCursorPosCallback(window_, onCursor);
    glfwSetScrollCallback(window_, onScroll);
    glfwSetDropCallback(window_, onDrop);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui_ImplGlfw_InitForOpenGL(window_, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");

    // One frame of the panel, not shown, measures its labels: the first frame shown has the
    // sidebar's final width and the picture its final size.
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    panel();
    ImGui::EndFrame();
}

Viewer::~Viewer()
{
    waitForPsnr();
    glfwMakeContextCurrent(window_);
    gpu_.reset();
    loaded_.reset();  // its textures and programs, while the context lives
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window_);
    glfwTerminate();
}

int Viewer::run()
{
    while (!glfwWindowShouldClose(window_)) {
        // Sleep until something happens; a pending frame or a running PSNR keeps the loop going.
        if (dirty_ || streaming_ || gpu_->psnr.valid())
            glfwWaitEventsTimeout(dirty_ || streaming_ ? 0.0 : 0.1);
        else
            glfwWaitEventsTimeout(0.25);
        turn();
    }
    return 0;
}

void Viewer::renderFrame()
{
    glfwPollEvents();
    turn();
}

void Viewer::setState(const ViewState& state)
{
    state_ = state;
    editor_.reset();
    changed();
}

const core::Volume& Viewer::volume() const { return loaded_->volume; }
const core::IntensityWindow& Viewer::dataRange() const { return loaded_->data.dataRange(); }

ViewLayout Viewer::layout() const
{
    int width = 1, height = 1;
    glfwGetWindowSize(window_, &width, &height);
    return layoutView({width, height}, sidebar_.width, state_.panelCollapsed, state_.split);
}

void Viewer::waitForPsnr()
{
    if (gpu_ && gpu_->psnr.valid())
        gpu_->psnr.wait();
}

bool Viewer::load(const std::string& spec)
{
    std::unique_ptr<Loaded> next;
    try {
        next = std::make_unique<Loaded>(datasets::loadVolume(spec), spec);
    } catch (const std::exception& e) {
        // InputError is the usual (a file that is not a volume); anything else is said the same
        // way: the viewer keeps the volume it has.
        error_ = e.what();
        std::cerr << "cornrow-view: " << error_ << "\n";
        return false;
    }
    waitForPsnr();  // it reads the old volume's gradients
    glfwMakeContextCurrent(window_);
    loaded_ = std::move(next);
    state_.frame.volume = spec;
    state_.frame.scene.window = state_.frame.scene.transferFunction.dataWindow().value_or(loaded_->data.defaultWindow());
    state_.frame.scene.iso.reset();  // in the old volume's units
    initial_.frame.volume = spec;
    initial_.frame.scene.window = state_.frame.scene.window;
    copyInto(volumePath_, sizeof volumePath_, spec);
    error_.clear();
    note_ = "opened " + loaded_->volume.name();
    referencePsnr_.reset();
    changed();
    return true;
}

bool Viewer::editTransferFunction(const std::function<bool(TransferEditor&, TransferEditor::Points&)>& edit)
{
    auto points = state_.frame.scene.transferFunction.points();
    if (!edit(editor_, points))
        return false;
    state_.frame.scene.transferFunction = core::TransferFunction(points, "edited");
    changed();
    return true;
}

void Viewer::setTransferFunction(core::TransferFunction tf)
{
    if (tf.dataWindow())
        state_.frame.scene.window = *tf.dataWindow();  // a CT preset's Hounsfield window
    state_.frame.scene.transferFunction = std::move(tf);
    editor_.reset();
    changed();
}

void Viewer::saveTransferFunction(const std::filesystem::path& path) const
{
    state_.frame.scene.transferFunction.writeJsonFile(path);
}

void Viewer::loadTransferFunction(const std::filesystem::path& path)
{
    setTransferFunction(core::TransferFunction::fromJsonFile(path));
}

void Viewer::saveViewState(const std::filesystem::path& path) const { writeViewState(path, state_); }

void Viewer::loadViewState(const std::filesystem::path& path)
{
    ViewState next = readViewState(path, state_);
    if (next.frame.volume != loaded_->spec && !load(next.frame.volume))
        throw core::InputError(path.string() + ": its volume does not load: " + error_);
    next.frame.scene.window =
        next.frame.scene.window.value_or(next.frame.scene.transferFunction.dataWindow().value_or(loaded_->data.defaultWindow()));
    next.frame.sampling.step = next.frame.sampling.stepFor(next.frame.mode);
    setState(next);
}

std::vector<std::string> Viewer::renderCommandNotes() const
{
    return unreproducedSettings(renderedFrame(state_, state_.frame.mode, renderSize_));
}

std::vector<std::string> Viewer::copyRenderCommand()
{
    FrameOptions frame = renderedFrame(state_, state_.frame.mode, renderSize_);
    // Paths that exist are made absolute, so that the line runs from any folder.
    std::error_code ec;
    if (std::filesystem::exists(frame.volume, ec))
        frame.volume = std::filesystem::absolute(frame.volume).lexically_normal().string();
    const auto out = std::filesystem::absolute(nextFree(screenshotDir_, "cornrow-command", "png")).lexically_normal();
    std::vector<std::string> args;
    try {
        args = renderCommandLine(frame);
    } catch (const core::InputError&) {
        // No --tf names these points (they were edited): they go to a file beside the picture.
        auto tfFile = out;
        tfFile.replace_extension(".json");
        frame.scene.transferFunction.writeJsonFile(tfFile);
        frame.scene.transferFunction = core::TransferFunction(frame.scene.transferFunction.points(), tfFile.string());
        args = renderCommandLine(frame);
    }
    args.insert(args.end(), {"--out", out.string()});
    const std::string line = "cornrow render " + shellLine(args);
    std::cout << line << "\n";
    for (const auto& missing : renderCommandNotes())
        std::cout << "cornrow-view: note: the line does not reproduce " << missing << "\n";
    std::cout << std::flush;
    glfwSetClipboardString(window_, line.c_str());
    note_ = "copied: " + line;
    return args;
}

core::Image Viewer::frameImage() const
{
    if (!gpu_->first)
        return {};
    return gpu_->first->read();
}

void Viewer::attempt(const std::function<void()>& action)
{
    try {
        action();
        error_.clear();
    } catch (const core::InputError& e) {
        error_ = e.what();
    }
}

// ---- input ----

void Viewer::onKey(GLFWwindow* window, int key, int, int action, int)
{
    if (action != GLFW_PRESS && action != GLFW_REPEAT)
        return;
    if (ImGui::GetIO().WantCaptureKeyboard)
        return;
    Viewer& v = of(window);
    ViewState& s = v.state_;
    FrameOptions& f = s.frame;
    switch (key) {
    case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(window, GLFW_TRUE); return;
    case GLFW_KEY_1: f.mode = Mode::Axis2D; break;
    case GLFW_KEY_2: f.mode = Mode::Axis3D; break;
    case GLFW_KEY_3: f.mode = Mode::View; break;
    case GLFW_KEY_4: f.mode = Mode::Ray; break;
    case GLFW_KEY_M: f.scene.compositing = static_cast<core::Compositing>((static_cast<int>(f.scene.compositing) + 1) % 3); break;
    case GLFW_KEY_L: f.scene.lighting.enabled = !f.scene.lighting.enabled; break;
    case GLFW_KEY_G: f.scene.showGradients = !f.scene.showGradients; break;
    case GLFW_KEY_J: f.sampling.jitter = !f.sampling.jitter; break;
    case GLFW_KEY_O: f.scene.opacityCorrection = !f.scene.opacityCorrection; break;
    case GLFW_KEY_P:
        f.scene.classification = f.scene.classification == core::Classification::Preintegrated ? core::Classification::Post
                                                                                               : core::Classification::Preintegrated;
        break;
    case GLFW_KEY_H: s.help = !s.help; break;
    case GLFW_KEY_D: s.split = !s.split; break;
    case GLFW_KEY_TAB: s.panelCollapsed = !s.panelCollapsed; break;
    case GLFW_KEY_R: resetCamera(s, v.initial_); break;  // the camera only: not the mode, the function or the window
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD: f.sampling.step = std::max(*f.sampling.step / 2.0, 1.0 / 16); break;  // + : finer
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT: f.sampling.step = std::min(*f.sampling.step * 2.0, 4.0); break;
    case GLFW_KEY_S: v.screenshotRequested_ = true; return;
    case GLFW_KEY_W: v.windowScreenshotRequested_ = true; return;
    case GLFW_KEY_C: v.attempt([&] { v.copyRenderCommand(); }); return;
    default: return;
    }
    v.changed();
}

void Viewer::onButton(GLFWwindow* window, int button, int action, int)
{
    Viewer& v = of(window);
    if (ImGui::GetIO().WantCaptureMouse && action == GLFW_PRESS)
        return;
    if (action == GLFW_PRESS) {
        v.input_.button = button;
        glfwGetCursorPos(window, &v.input_.x, &v.input_.y);
        v.dragging_ = true;
    } else if (action == GLFW_RELEASE && button == v.input_.button) {
        v.input_.button = -1;
        v.dragging_ = false;
        v.changed();  // the full-resolution frame
    }
}

void Viewer::onCursor(GLFWwindow* window, double x, double y)
{
    Viewer& v = of(window);
    if (v.input_.button < 0)
        return;
    const double dx = x - v.input_.x, dy = y - v.input_.y;
    v.input_.x = x;
    v.input_.y = y;
    FrameOptions& f = v.state_.frame;
    const glm::dvec2 picture = glm::max(glm::dvec2(v.layout().picture.size), glm::dvec2(1.0));
    if (v.input_.button == GLFW_MOUSE_BUTTON_LEFT) {
        f.camera.azimuth -= dx * 0.4;
        f.camera.elevation = std::clamp(f.camera.elevation + dy * 0.4, -89.0, 89.0);
    } else if (v.input_.button == GLFW_MOUSE_BUTTON_RIGHT) {
        // As radiology viewers do: horizontal is the width, vertical the centre.
        const double span = std::max(v.dataRange().width, 1e-12);
        f.scene.window->width = std::max(0.0, f.scene.window->width + dx / picture.x * span);
        f.scene.window->centre -= dy / picture.y * span;
    } else if (v.input_.button == GLFW_MOUSE_BUTTON_MIDDLE) {
        v.state_.frame.camera.pan += glm::dvec2(dx / picture.x, -dy / picture.y);
    }
    v.changed();
}

void Viewer::onScroll(GLFWwindow* window, double, double dy)
{
    if (ImGui::GetIO().WantCaptureMouse)
        return;
    Viewer& v = of(window);
    v.state_.frame.camera.zoom = std::clamp(v.state_.frame.camera.zoom * std::pow(1.15, dy), 0.1, 100.0);
    v.changed();
}

void Viewer::onDrop(GLFWwindow* window, int count, const char** paths)
{
    // The first path is the volume; more than one volume at a time is not a thing the viewer shows.
    if (count > 0)
        of(window).load(paths[0]);
}

// ---- the sidebar ----

void Viewer::measureLabel(const char* label, float extra)
{
    metrics_.widestItemLabel = std::max(metrics_.widestItemLabel, ImGui::CalcTextSize(label, nullptr, true).x + extra);
}

void Viewer::measureRow(float width) { metrics_.widestRow = std::max(metrics_.widestRow, width); }

namespace {

// The sidebar's widgets: each measures what it needs for the next frame's width. A label's
// width is ImGui's own measure of it, so no label is ever cut off.
float textWidth(const char* text) { return ImGui::CalcTextSize(text, nullptr, true).x; }
float checkboxWidth(const char* label)
{
    return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + textWidth(label);
}
float buttonWidth(const char* label) { return textWidth(label) + 2.0f * ImGui::GetStyle().FramePadding.x; }

}  // namespace

void Viewer::fileRow(const char* label, char* path, std::size_t size, const char* save, const char* load,
                     const std::function<void(const std::filesystem::path&)>& onSave,
                     const std::function<void(const std::filesystem::path&)>& onLoad)
{
    measureLabel(label, 0.0f);
    ImGui::InputText(label, path, size);
    measureRow(buttonWidth(save) + ImGui::GetStyle().ItemSpacing.x + buttonWidth(load));
    if (ImGui::Button(save))
        attempt([&] {
            onSave(path);
            note_ = std::string("wrote ") + path;
        });
    ImGui::SameLine();
    if (ImGui::Button(load))
        attempt([&] {
            onLoad(path);
            note_ = std::string("read ") + path;
        });
}

void Viewer::panel()
{
    ViewState& s = state_;
    FrameOptions& f = s.frame;
    const ImGuiStyle& style = ImGui::GetStyle();
    metrics_.itemInnerSpacing = style.ItemInnerSpacing.x;
    metrics_.windowPadding = style.WindowPadding.x;
    metrics_.scrollbar = style.ScrollbarSize;
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    bool change = false;
    const auto checkbox = [&](const char* label, bool* value) {
        measureRow(checkboxWidth(label));
        change |= ImGui::Checkbox(label, value);
    };
    const auto button = [&](const char* label) {
        measureRow(buttonWidth(label));
        return ImGui::Button(label);
    };
    const auto line = [&](const std::string& text) {
        measureRow(textWidth(text.c_str()));
        ImGui::TextUnformatted(text.c_str());
    };

    if (s.panelCollapsed) {
        // Only the button that brings it back, over the picture's corner.
        ImGui::SetNextWindowPos(ImVec2(4, 4));
        ImGui::Begin("##expand", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                              ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBackground);
        if (ImGui::Button(">> panel (Tab)")) {
            s.panelCollapsed = false;
            change = true;
        }
        ImGui::End();
        if (change)
            changed();
        return;
    }
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(sidebar_.width, display.y));
    ImGui::Begin("cornrow", nullptr, ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                                         ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                         ImGuiWindowFlags_AlwaysVerticalScrollbar);
    ImGui::PushItemWidth(sidebar_.itemWidth);
    if (button("<< hide (Tab)")) {
        s.panelCollapsed = true;
        change = true;
    }
    const core::Volume& volume = loaded_->volume;
    char dims[160];
    std::snprintf(dims, sizeof dims, "%dx%dx%d %s", volume.dims().x, volume.dims().y, volume.dims().z,
                  std::string(core::toString(volume.type())).c_str());
    ImGui::TextWrapped("%s", volume.name().c_str());  // wrapped, not measured: a long name must not widen the sidebar
    ImGui::TextUnformatted(dims);

    // The volume: a spec typed here or a file dropped on the window.
    measureLabel("volume", 0.0f);
    const bool entered = ImGui::InputText("volume", volumePath_, sizeof volumePath_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (button("open") || entered)
        load(volumePath_);
    if (!error_.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
        ImGui::TextWrapped("%s", error_.c_str());
        ImGui::PopStyleColor();
    }
    ImGui::Separator();

    int mode = static_cast<int>(f.mode);
    measureLabel("mode", 0.0f);
    change |= ImGui::Combo("mode", &mode, kModeNames, 4);
    f.mode = static_cast<Mode>(mode);
    int compositing = static_cast<int>(f.scene.compositing);
    measureLabel("compositing", 0.0f);
    change |= ImGui::Combo("compositing", &compositing, kCompositingNames, 3);
    f.scene.compositing = static_cast<core::Compositing>(compositing);
    float step = static_cast<float>(*f.sampling.step);
    measureLabel("step (voxels)", 0.0f);
    if (ImGui::SliderFloat("step (voxels)", &step, 1.0f / 16, 4.0f, "%.3f", ImGuiSliderFlags_Logarithmic)) {
        f.sampling.step = step;
        change = true;
    }
    const core::IntensityWindow range = dataRange();
    core::IntensityWindow& window = *f.scene.window;
    float centre = static_cast<float>(window.centre), width = static_cast<float>(window.width);
    const float lo = static_cast<float>(range.lower()), hi = static_cast<float>(range.upper());
    measureLabel("window centre", 0.0f);
    if (ImGui::SliderFloat("window centre", &centre, lo, hi)) {
        window.centre = centre;
        change = true;
    }
    measureLabel("window width", 0.0f);
    if (ImGui::SliderFloat("window width", &width, 0.0f, hi - lo)) {
        window.width = width;
        change = true;
    }
    if (f.scene.compositing == core::Compositing::Iso) {
        float iso = static_cast<float>(f.scene.iso.value_or(window.centre));
        measureLabel("iso value", 0.0f);
        if (ImGui::SliderFloat("iso value", &iso, lo, hi)) {
            f.scene.iso = iso;
            change = true;
        }
    }
    ImGui::Separator();

    // The transfer function: a preset, or the points edited on the canvas over the histogram.
    static const auto presets = core::TransferFunction::presetNames();
    const std::string& tfName = f.scene.transferFunction.name();
    line("transfer function");
    measureLabel("preset", 0.0f);
    if (ImGui::BeginCombo("preset", tfName.c_str())) {
        for (const auto& name : presets)
            if (ImGui::Selectable(name.c_str(), name == tfName))
                setTransferFunction(core::TransferFunction::preset(name));
        ImGui::EndCombo();
    }
    transferCanvas();
    fileRow("tf file", tfPath_, sizeof tfPath_, "save tf", "load tf", [&](const auto& p) { saveTransferFunction(p); },
            [&](const auto& p) { loadTransferFunction(p); });
    ImGui::Separator();

    core::Lighting& light = f.scene.lighting;
    checkbox("lighting (L)", &light.enabled);
    measureRow(ImGui::GetTreeNodeToLabelSpacing() + textWidth("lighting parameters"));
    if (light.enabled && ImGui::TreeNode("lighting parameters")) {
        float terms[4] = {static_cast<float>(light.ambient), static_cast<float>(light.diffuse),
                          static_cast<float>(light.specular), static_cast<float>(light.shininess)};
        const float indent = style.IndentSpacing;
        for (const char* label : {"ambient", "diffuse", "specular", "shininess"})
            measureLabel(label, indent);
        change |= ImGui::SliderFloat("ambient", &terms[0], 0.0f, 1.0f);
        change |= ImGui::SliderFloat("diffuse", &terms[1], 0.0f, 1.0f);
        change |= ImGui::SliderFloat("specular", &terms[2], 0.0f, 1.0f);
        change |= ImGui::SliderFloat("shininess", &terms[3], 1.0f, 128.0f, "%.0f", ImGuiSliderFlags_Logarithmic);
        light.ambient = terms[0];
        light.diffuse = terms[1];
        light.specular = terms[2];
        light.shininess = terms[3];
        ImGui::TreePop();
    }
    checkbox("gradient colour (G)", &f.scene.showGradients);
    checkbox("opacity correction (O)", &f.scene.opacityCorrection);
    bool preintegrated = f.scene.classification == core::Classification::Preintegrated;
    checkbox("pre-integrated (P)", &preintegrated);
    f.scene.classification = preintegrated ? core::Classification::Preintegrated : core::Classification::Post;
    if (preintegrated && !preintegrationApplies(f))
        ImGui::TextWrapped("(for DVR with opacity correction: post-classification now)");
    else if (preintegrated && preintegrationMs_)
        ImGui::TextWrapped("table %dx%d, built in %.1f ms", core::kPreintegrationTableSize, core::kPreintegrationTableSize,
                           *preintegrationMs_);
    checkbox("jitter (J)", &f.sampling.jitter);
    checkbox("split view (D)", &s.split);
    if (s.split) {
        int second = static_cast<int>(secondMode(s));
        measureLabel("second mode", 0.0f);
        if (ImGui::Combo("second mode", &second, kModeNames, 4)) {
            s.second = static_cast<Mode>(second);
            change = true;
        }
        if (const std::string refusal = splitRefusal(s); !refusal.empty())
            ImGui::TextWrapped("%s", refusal.c_str());
        else if (splitPsnr_)
            ImGui::Text("PSNR between the two: %.2f dB", *splitPsnr_);
    }
    if (refusal_)
        ImGui::TextWrapped("cannot draw this frame: %s", refusal_->c_str());
    ImGui::Separator();

    // The camera, as the flags of `cornrow render` would set it.
    static const auto kViews = [] {
        std::array<const char*, core::kAllViews.size()> names{};
        for (std::size_t i = 0; i < names.size(); ++i)
            names[i] = core::toString(core::kAllViews[i]);
        return names;
    }();
    int view = static_cast<int>(std::find(core::kAllViews.begin(), core::kAllViews.end(), f.camera.view) - core::kAllViews.begin());
    measureLabel("view", 0.0f);
    if (ImGui::Combo("view", &view, kViews.data(), static_cast<int>(kViews.size()))) {
        f.camera.view = core::kAllViews[static_cast<std::size_t>(view)];
        f.camera.azimuth = f.camera.elevation = 0.0;  // the named view itself
        change = true;
    }
    // Wrapped, not measured: a long number must not widen the sidebar.
    ImGui::TextWrapped("azimuth %.1f  elevation %.1f", f.camera.azimuth, f.camera.elevation);
    ImGui::TextWrapped("zoom %.3g  pan %.2f, %.2f", f.camera.zoom, f.camera.pan.x, f.camera.pan.y);
    if (button("reset camera (R)")) {
        resetCamera(s, initial_);
        change = true;
    }
    ImGui::Separator();

    fileRow("view file", viewPath_, sizeof viewPath_, "save view", "load view", [&](const auto& p) { saveViewState(p); },
            [&](const auto& p) { loadViewState(p); });
    if (button("copy render command (C)"))
        attempt([&] { copyRenderCommand(); });
    if (button("screenshot (S)"))
        screenshotRequested_ = true;
    if (button("window screenshot (W)"))
        windowScreenshotRequested_ = true;
    if (!note_.empty())
        ImGui::TextWrapped("%s", note_.c_str());
    ImGui::Separator();

    if (frameMs_) {
        const double median = core::gl::percentile(frameTimes_, 0.5);
        ImGui::Text("frame %.1f ms (median of %zu)", median, frameTimes_.size());
    }
    if (streaming_)
        ImGui::Text("streaming bricks: %zu of %zu drawn", streaming_->next, streaming_->drawn);
    if (gpu_->psnr.valid()) {
        ImGui::TextUnformatted("PSNR against the reference: computing...");
    } else {
        if (button("PSNR vs reference"))
            psnrRequested_ = true;
        if (referencePsnr_)
            ImGui::Text("PSNR %.2f dB (for the view when asked)", *referencePsnr_);
    }
    if (s.help)
        ImGui::TextWrapped("1-4 mode  M compositing  L light  G gradients  +/- step  J jitter  O opacity correction  "
                           "P pre-integration  D split  R reset camera  S screenshot  W window screenshot  C render "
                           "command  Tab panel  H help  Esc quit. Mouse: left orbit, wheel zoom, right window, middle pan. "
                           "Drop a volume file on the window to open it.");
    else
        line("H: help");
    ImGui::PopItemWidth();
    ImGui::End();
    if (change)
        changed();
}

void Viewer::transferCanvas()
{
    const ImGuiStyle& style = ImGui::GetStyle();
    const core::TransferFunction& tf = state_.frame.scene.transferFunction;
    const float width = std::max(ImGui::GetContentRegionAvail().x, 40.0f);
    const float height = 110.0f, bar = 10.0f;
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("##transfer canvas", ImVec2(width, height), ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
    const auto toCanvas = [&](ImVec2 p) { return glm::dvec2((p.x - origin.x) / width, 1.0 - (p.y - origin.y) / height); };
    const auto toScreen = [&](double t, double a) {
        return ImVec2(origin.x + static_cast<float>(t) * width, origin.y + static_cast<float>(1.0 - a) * height);
    };
    // A handle's pick radius: 6 pixels, in canvas units of each axis.
    const glm::dvec2 radius(6.0 / width, 6.0 / height);
    const glm::dvec2 mouse = toCanvas(ImGui::GetIO().MousePos);
    if (ImGui::IsItemClicked(ImGuiMouseButton_Left))
        editTransferFunction([&](TransferEditor& e, auto& points) { return e.press(points, mouse, radius); });
    else if (ImGui::IsItemActive() && editor_.dragging() && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f))
        editTransferFunction([&](TransferEditor& e, auto& points) { return e.drag(points, mouse); });
    if (editor_.dragging() && !ImGui::IsMouseDown(ImGuiMouseButton_Left))
        editor_.release();
    if (ImGui::IsItemClicked(ImGuiMouseButton_Right))
        editTransferFunction([&](TransferEditor& e, auto& points) { return e.remove(points, mouse, radius); });

    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 end(origin.x + width, origin.y + height);
    draw->AddRectFilled(origin, end, IM_COL32(20, 20, 24, 255));
    // The histogram (log counts) of the values under the window, one bar per two pixels.
    const Loaded& l = *loaded_;
    const core::IntensityWindow& window = *state_.frame.scene.window;
    const double span = l.stats.max - l.stats.min;
    const int columns = std::max(static_cast<int>(width / 2.0f), 1);
    for (int c = 0; c < columns && !l.histogram.empty(); ++c) {
        const double t = (c + 0.5) / columns;
        const double value = window.lower() + t * window.width;
        if (span > 0.0 && (value < l.stats.min || value > l.stats.max))
            continue;
        const double at = span > 0.0 ? (value - l.stats.min) / span : 0.0;
        const auto bin = std::min(static_cast<std::size_t>(at * static_cast<double>(l.histogram.size())), l.histogram.size() - 1);
        const float h = l.histogram[bin] / l.histogramMax * height;
        const float x0 = origin.x + width * static_cast<float>(c) / static_cast<float>(columns);
        const float x1 = origin.x + width * static_cast<float>(c + 1) / static_cast<float>(columns);
        draw->AddRectFilled(ImVec2(x0, end.y - h), ImVec2(x1, end.y), IM_COL32(85, 85, 100, 255));
    }
    // The opacity curve: constant outside the points, linear between them.
    const auto& points = tf.points();
    std::vector<ImVec2> curve{toScreen(0.0, points.front().rgba.a)};
    for (const auto& p : points)
        curve.push_back(toScreen(p.t, p.rgba.a));
    curve.push_back(toScreen(1.0, points.back().rgba.a));
    draw->AddPolyline(curve.data(), static_cast<int>(curve.size()), IM_COL32(255, 255, 255, 230), 0, 1.5f);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const ImVec2 p = toScreen(points[i].t, points[i].rgba.a);
        const bool selected = editor_.selected() == i;
        draw->AddCircleFilled(p, selected ? 6.0f : 4.5f, colour(glm::vec3(points[i].rgba)));
        draw->AddCircle(p, selected ? 6.0f : 4.5f, selected ? IM_COL32(255, 220, 0, 255) : IM_COL32(255, 255, 255, 255), 0,
                        selected ? 2.0f : 1.0f);
    }
    // Underneath: the colour (top half) and the colour times opacity over black (bottom half).
    const ImVec2 barOrigin = ImGui::GetCursorScreenPos();
    for (int c = 0; c < columns; ++c) {
        const glm::dvec4 rgba = tf.evaluate((c + 0.5) / columns);
        const float x0 = barOrigin.x + width * static_cast<float>(c) / static_cast<float>(columns);
        const float x1 = barOrigin.x + width * static_cast<float>(c + 1) / static_cast<float>(columns);
        draw->AddRectFilled(ImVec2(x0, barOrigin.y), ImVec2(x1, barOrigin.y + bar / 2), colour(glm::vec3(rgba)));
        draw->AddRectFilled(ImVec2(x0, barOrigin.y + bar / 2), ImVec2(x1, barOrigin.y + bar), colour(glm::vec3(rgba * rgba.a)));
    }
    ImGui::Dummy(ImVec2(width, bar));
    ImGui::PushStyleColor(ImGuiCol_Text, style.Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped("click: add, drag: move, right-click: delete");
    ImGui::PopStyleColor();
    if (const auto i = editor_.selected(); i && *i < points.size()) {
        float rgb[3] = {static_cast<float>(points[*i].rgba.r), static_cast<float>(points[*i].rgba.g),
                        static_cast<float>(points[*i].rgba.b)};
        measureLabel("colour", 0.0f);
        if (ImGui::ColorEdit3("colour", rgb))
            editTransferFunction([&](TransferEditor& e, auto& p) { return e.setColour(p, glm::dvec3(rgb[0], rgb[1], rgb[2])); });
        ImGui::Text("point %zu: t %.3f  opacity %.3f", *i, points[*i].t, points[*i].rgba.a);
    }
}

// ---- the picture ----

void Viewer::pictureLabels(const ViewLayout& layout)
{
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    const auto label = [&](const PixelRect& pane, const std::string& text) {
        const ImVec2 at(static_cast<float>(pane.origin.x) + 6.0f, static_cast<float>(pane.origin.y) + 6.0f);
        const float wrap = std::max(static_cast<float>(pane.size.x) - 12.0f, 20.0f);
        const ImVec2 size = ImGui::CalcTextSize(text.c_str(), nullptr, false, wrap);
        draw->AddRectFilled(ImVec2(at.x - 3, at.y - 2), ImVec2(at.x + size.x + 3, at.y + size.y + 2), IM_COL32(0, 0, 0, 170));
        draw->AddText(ImGui::GetFont(), ImGui::GetFontSize(), at, IM_COL32(255, 255, 255, 255), text.c_str(), nullptr, wrap);
    };
    // The orientation letters of the world directions at each volume pane's edges.
    if (gpu_->first) {
        const core::EdgeLabels letters = core::edgeLabels(gpu_->camera.worldRight(), gpu_->camera.worldUp());
        const int volumePanes = state_.split ? 2 : 1;
        for (int i = 0; i < volumePanes && i < static_cast<int>(layout.panes.size()); ++i) {
            const PixelRect& pane = layout.panes[static_cast<std::size_t>(i)];
            const glm::vec2 o(pane.origin), size(pane.size);
            const auto letter = [&](const std::string& text, float fx, float fy) {
                const ImVec2 extent = ImGui::CalcTextSize(text.c_str());
                const ImVec2 at(o.x + 4.0f + fx * (size.x - extent.x - 8.0f), o.y + 4.0f + fy * (size.y - extent.y - 8.0f));
                draw->AddText(ImVec2(at.x + 1, at.y + 1), IM_COL32(0, 0, 0, 255), text.c_str());
                draw->AddText(at, IM_COL32(255, 255, 160, 255), text.c_str());
            };
            letter(letters.left, 0.0f, 0.5f);
            letter(letters.right, 1.0f, 0.5f);
            letter(letters.top, 0.5f, state_.split ? 0.08f : 0.0f);  // below the pane's own label
            letter(letters.bottom, 0.5f, 1.0f);
        }
    }
    if (!state_.split)
        return;
    const FrameOptions first = renderedFrame(state_, state_.frame.mode, renderSize_);
    label(layout.panes[0], modeLabel(state_.frame.mode, first));
    const Mode second = secondMode(state_);
    label(layout.panes[1], modeLabel(second, renderedFrame(state_, second, renderSize_)));
    const std::string refusal = splitRefusal(state_);
    char text[96] = "difference x10";
    if (refusal.empty() && splitPsnr_)
        std::snprintf(text, sizeof text, std::isinf(*splitPsnr_) ? "difference x10, PSNR inf (equal)" : "difference x10, PSNR %.2f dB",
                      *splitPsnr_);
    label(layout.panes[2], refusal.empty() ? text : "no difference: " + refusal);
    if (!refusal.empty())
        return;
    // The heat map's scale: |luminance difference| from 0 to 1/gain, where the map saturates.
    const PixelRect& pane = layout.panes[2];
    const float barWidth = std::min(static_cast<float>(pane.size.x) - 24.0f, 220.0f);
    if (barWidth < 40.0f)
        return;
    const float lineHeight = ImGui::GetTextLineHeight();
    const ImVec2 barOrigin(static_cast<float>(pane.origin.x) + 12.0f,
                           static_cast<float>(pane.origin.y + pane.size.y) - 12.0f - lineHeight - 12.0f);
    const char* title = ImGui::CalcTextSize("|luminance difference|").x <= barWidth ? "|luminance difference|" : "|difference|";
    draw->AddRectFilled(ImVec2(barOrigin.x - 6, barOrigin.y - lineHeight - 6), ImVec2(barOrigin.x + barWidth + 6, barOrigin.y + 12 + lineHeight + 4),
                        IM_COL32(0, 0, 0, 170));
    draw->AddText(ImVec2(barOrigin.x, barOrigin.y - lineHeight - 3), IM_COL32(255, 255, 255, 255), title);
    constexpr int kSegments = 48;
    for (int i = 0; i < kSegments; ++i) {
        const float x0 = barOrigin.x + barWidth * static_cast<float>(i) / kSegments;
        const float x1 = barOrigin.x + barWidth * static_cast<float>(i + 1) / kSegments;
        draw->AddRectFilledMultiColor(ImVec2(x0, barOrigin.y), ImVec2(x1, barOrigin.y + 10),
                                      colour(heatColour(static_cast<float>(i) / kSegments)),
                                      colour(heatColour(static_cast<float>(i + 1) / kSegments)),
                                      colour(heatColour(static_cast<float>(i + 1) / kSegments)),
                                      colour(heatColour(static_cast<float>(i) / kSegments)));
    }
    const float saturation = 1.0f / kDifferenceGain;
    char half[32], full[32];
    std::snprintf(half, sizeof half, "%.3g", 0.5 * saturation);
    std::snprintf(full, sizeof full, "%.3g+", static_cast<double>(saturation));
    const std::pair<float, std::string> ticks[] = {{0.0f, "0"}, {0.5f, half}, {1.0f, full}};
    for (const auto& [at, tick] : ticks) {
        const float x = barOrigin.x + at * barWidth;
        draw->AddLine(ImVec2(x, barOrigin.y + 10), ImVec2(x, barOrigin.y + 13), IM_COL32(255, 255, 255, 255));
        const float w = ImGui::CalcTextSize(tick.c_str()).x;
        draw->AddText(ImVec2(std::clamp(x - w / 2, barOrigin.x - 4, barOrigin.x + barWidth + 4 - w), barOrigin.y + 13),
                      IM_COL32(255, 255, 255, 255), tick.c_str());
    }
}

void Viewer::render(glm::ivec2 paneSize)
{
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
        const core::Scene scene = renderer::buildScene(l.data, first.mode, first.scene, first.sampling);
        g.camera = cameraFor(first);
        g.referenceSettings = first.scene;
        g.referenceSettings.showGradients = false;  // the reference shades; it shows no gradient colours
        // A bricked frame draws its bricks for streamBudgetMs_ a turn (the rest in the turns
        // after: continueFrame), so the window keeps answering while they stream. The split
        // view's difference needs both panes whole.
        ms = drawFirstPane(first, scene, s.split ? core::BrickSpan{} : core::BrickSpan{0, streamBudgetMs_});
        if (s.split && splitRefusal(s).empty()) {
            const FrameOptions other = renderedFrame(s, secondMode(s), renderSize_);
            const core::Scene secondScene = renderer::buildScene(l.data, other.mode, other.scene, other.sampling);
            l.renderer.draw(other.mode, secondScene, cameraFor(other), other.sampling, *g.second);
            const core::Image a = g.first->read(), b = g.second->read();
            const core::Image map = differenceHeatMap(a, b);
            splitPsnr_ = framePsnr(a, b);
            glBindTexture(GL_TEXTURE_2D, g.difference->colorTexture());
            glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, renderSize_.x, renderSize_.y, GL_RGBA, GL_FLOAT, map.pixels().data());
            glBindTexture(GL_TEXTURE_2D, 0);
        } else if (s.split) {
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
        const core::Scene scene = renderer::buildScene(loaded_->data, first.mode, first.scene, first.sampling);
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
                  modeLabel(s.frame.mode, first).c_str(), s.split ? " (split)" : "", renderSize_.x, renderSize_.y, streamedMs_,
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

void Viewer::turn()
{
    glfwMakeContextCurrent(window_);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    sidebar_ = sidebarSize(metrics_, ImGui::GetIO().DisplaySize.x);
    panel();
    // The panel may have changed the split or the sidebar: the layout after it.
    const ViewLayout layout = this->layout();
    glm::ivec2 framebuffer(1);
    glfwGetFramebufferSize(window_, &framebuffer.x, &framebuffer.y);
    framebuffer = glm::max(framebuffer, glm::ivec2(1));
    int windowWidth = 1;
    glfwGetWindowSize(window_, &windowWidth, nullptr);
    const double scale = static_cast<double>(framebuffer.x) / std::max(windowWidth, 1);
    const glm::ivec2 paneSize = glm::max(glm::ivec2(glm::dvec2(layout.panes[0].size) * scale), glm::ivec2(1));
    if (dirty_ || paneSize != renderedPane_) {
        render(paneSize);
        renderedPane_ = paneSize;
        dirty_ = false;
    } else if (streaming_) {
        continueFrame();
    }
    pictureLabels(layout);
    ImGui::Render();

    // The PSNR request: the reference of this scene and view, on another thread, from the frame
    // read back once (never every frame).
    Gpu& g = *gpu_;
    // (Of a whole frame: a request waits while bricks stream.)
    // What the reference cannot draw (a lit volume whose gradients do not fit memory) is said in
    // the panel.
    if (psnrRequested_ && !streaming_) {
        if (!g.psnr.valid() && g.first && !refusal_) {
            try {
                const core::Scene scene = renderer::buildScene(loaded_->data, Mode::Reference, g.referenceSettings, {});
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

    show(layout, framebuffer);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    writeRequestedScreenshots(framebuffer);
    glfwSwapBuffers(window_);
}

}  // namespace cornrow::app::viewer
