// cornrow-view's window (app/viewer/viewer.h): the GLFW window, its loop and the panel's actions
// (volumes, transfer functions and view states to and from files, the copied render command). The
// other parts: viewer_input.cpp (keys and the mouse), viewer_panel.cpp (the sidebar),
// layer_panel.cpp (its layer list and 2D transfer function), transfer_canvas.cpp (the curve and
// box editors), viewer_frames.cpp (the panes' frames, the PSNR job, screenshots),
// picture_labels.cpp (what is drawn over the panes). The logic that needs no GL lives beside
// them: view_state (the frames drawn, the JSON), view_layout (where things go), transfer_editor
// and box_editor (the editors' hit testing and dragging), histogram_2d (what the box editor
// shows), layer_list (the overlays' list), split_view (the heat map), label_pick (the label under
// a click, the legend's edits as levers).

#include "app/viewer/viewer.h"

#include "app/layer_inputs.h"
#include "app/viewer/label_pick.h"
#include "app/viewer/viewer_internal.h"
#include "core/error.h"
#include "core/gl/gl_info.h"
#include "datasets/volume_spec.h"
#include "levers/codecs.h"

#include <GL/glew.h>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <iostream>

namespace cornrow::app::viewer {

namespace {

// `tf`'s points through `editor`: true, with `tf` the edited points, where `edit` changed them.
bool editPoints(core::TransferFunction& tf, TransferEditor& editor, const Viewer::PointEdit& edit)
{
    auto points = tf.points();
    if (!edit(editor, points))
        return false;
    tf = core::TransferFunction(points, "edited");
    return true;
}

// Whether a --tf names these points (a preset's, or a file's), as the copied line writes them.
bool namedByFlag(const core::TransferFunction& tf)
{
    try {
        levers::transferFunction("").format(tf);
        return true;
    } catch (const core::InputError&) {
        return false;
    }
}

}  // namespace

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
    std::string compositing = levers::nameOf(frame.scene.compositing);
    std::transform(compositing.begin(), compositing.end(), compositing.begin(), [](unsigned char c) { return std::toupper(c); });
    std::string label = std::string(renderer::toString(mode)) + " " + compositing;
    if (preintegrationApplies(frame))
        label += " pre-integrated";
    return label;
}

void copyInto(char* buffer, std::size_t size, const std::string& text)
{
    std::snprintf(buffer, size, "%s", text.c_str());
}

ImU32 colour(glm::vec3 c, float alpha) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, alpha)); }

const levers::Slider& sliderOf(const std::string& flag, std::size_t component)
{
    return levers::lever(Command::View, flag).sliders().at(component);
}

void nextChoice(ViewState& state, const std::string& flag)
{
    const levers::Lever& l = levers::lever(Command::View, flag);
    const std::vector<std::string> names = l.choicesFor(Command::View);
    const auto at = std::find(names.begin(), names.end(), l.text(state).value_or(""));
    const std::size_t next = at == names.end() ? 0 : static_cast<std::size_t>(at - names.begin() + 1) % names.size();
    l.parse(Command::View, flag, names[next])(state);
}

Viewer& Viewer::of(GLFWwindow* window) { return *static_cast<Viewer*>(glfwGetWindowUserPointer(window)); }

Viewer::Viewer(const ViewState& options) : screenshotDir_(options.viewer.screenshotDir), gpu_(std::make_unique<Gpu>())
{
    FrameOptions frame = options.frame;
    const auto& modes = viewerModes();
    if (std::find(modes.begin(), modes.end(), frame.mode) == modes.end())
        throw core::InputError("--mode " + std::string(renderer::toString(frame.mode)) +
                               ": the viewer shows axis2d, axis3d, view and ray (cornrow render draws the others)");
    // The volume and its labels before the window: a bad file is said without a window flashing up.
    auto volume = datasets::loadVolume(frame.volume, frame.volumeFrame);
    auto labels = loadLabels(frame, volume);
    auto overlays = loadOverlays(frame);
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
    loaded_ = std::make_unique<Loaded>(std::move(volume), frame.volume, std::move(labels), frame);
    loaded_->adoptOverlays(std::move(overlays), frame.overlays);

    // The frame as the flags describe it, with the step and the window made explicit for the panel.
    frame.sampling.step = frame.sampling.stepFor(frame.mode);
    frame.scene.window = frame.scene.window.value_or(
        frame.scene.transferFunction.dataWindow().value_or(loaded_->data->defaultWindow()));
    state_ = options;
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
    overlayEditors_.clear();
    boxEditor_.reset();
    changed();
}

const core::Volume& Viewer::volume() const { return loaded_->volume; }
const core::LabelData* Viewer::labels() const { return loaded_->labels ? &*loaded_->labels : nullptr; }
const core::IntensityWindow& Viewer::dataRange() const { return loaded_->data->dataRange(); }

ViewLayout Viewer::layout() const
{
    int width = 1, height = 1;
    glfwGetWindowSize(window_, &width, &height);
    return layoutView({width, height}, sidebar_.width, state_.viewer.panelCollapsed, state_.viewer.split);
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
        // The label data the levers name comes with it (a --labelmap is placed in the world by
        // its own orientation, so it goes with any volume; else the volume's own labels).
        auto volume = datasets::loadVolume(spec);
        auto labels = loadLabels(state_.frame, volume);
        next = std::make_unique<Loaded>(std::move(volume), spec, std::move(labels), state_.frame);
    } catch (const std::exception& e) {
        // InputError is the usual (a file that is not a volume, an atlas that does not read);
        // anything else is said the same way: the viewer keeps the volume it has.
        error_ = e.what();
        std::cerr << "cornrow-view: " << error_ << "\n";
        return false;
    }
    waitForPsnr();  // it reads the old volume's gradients
    glfwMakeContextCurrent(window_);
    loaded_ = std::move(next);
    state_.frame.volume = spec;
    state_.frame.scene.window = state_.frame.scene.transferFunction.dataWindow().value_or(loaded_->data->defaultWindow());
    state_.frame.scene.iso.reset();  // in the old volume's units
    initial_.frame.volume = spec;
    initial_.frame.scene.window = state_.frame.scene.window;
    copyInto(volumePath_, sizeof volumePath_, spec);
    selectedLabel_.reset();
    pendingColour_.reset();
    error_.clear();
    note_ = "opened " + loaded_->volume.name();
    referencePsnr_.reset();
    changed();
    return true;
}

void Viewer::Loaded::adoptOverlays(std::vector<core::Volume> volumes, const std::vector<std::string>& files)
{
    overlays.clear();
    overlayHistograms.clear();
    for (core::Volume& v : volumes) {
        overlays.push_back(std::make_unique<core::Volume>(std::move(v)));
        overlayHistograms.emplace_back(*overlays.back());
    }
    overlayFiles = files;
    remakeData();
}

void Viewer::Loaded::setOverlays(const std::vector<std::string>& files)
{
    // Each file's volume: one loaded already and not yet taken (a file may be listed twice), else
    // loaded now. Nothing is moved until all have loaded, so a file that does not load leaves the
    // overlays as they were.
    struct Next {
        std::optional<std::size_t> kept;
        std::unique_ptr<core::Volume> volume;
        std::optional<ValueHistogram> histogram;
    };
    std::vector<Next> next(files.size());
    std::vector<bool> taken(overlays.size(), false);
    for (std::size_t i = 0; i < files.size(); ++i) {
        for (std::size_t k = 0; k < overlayFiles.size() && !next[i].kept; ++k)
            if (!taken[k] && overlayFiles[k] == files[i]) {
                taken[k] = true;
                next[i].kept = k;
            }
        if (next[i].kept)
            continue;
        levers::FrameOptions one;
        one.overlays = {files[i]};
        next[i].volume = std::make_unique<core::Volume>(std::move(loadOverlays(one).front()));
        next[i].histogram.emplace(*next[i].volume);
    }
    std::vector<std::unique_ptr<core::Volume>> volumes;
    std::vector<ValueHistogram> histograms;
    for (Next& n : next) {
        volumes.push_back(n.kept ? std::move(overlays[*n.kept]) : std::move(n.volume));
        histograms.push_back(n.kept ? std::move(overlayHistograms[*n.kept]) : std::move(*n.histogram));
    }
    // Textures are kept by a volume's address: those of the volumes let go go with them.
    renderer.textures().dropOverlays();
    overlays = std::move(volumes);
    overlayHistograms = std::move(histograms);
    overlayFiles = files;
    remakeData();
}

void Viewer::followOverlayLevers()
{
    Loaded& l = *loaded_;
    FrameOptions& f = state_.frame;
    if (f.overlays == l.overlayFiles)
        return;
    try {
        waitForPsnr();  // it reads the old scene data's overlays
        l.setOverlays(f.overlays);
    } catch (const std::exception& e) {
        // Said as a volume that does not load is; the levers go back to the overlays shown.
        error_ = e.what();
        std::cerr << "cornrow-view: " << error_ << "\n";
        const std::size_t n = l.overlayFiles.size();
        f.overlays = l.overlayFiles;
        f.scene.overlays.resize(n);
    }
}

void Viewer::followLabelLevers()
{
    Loaded& l = *loaded_;
    FrameOptions& f = state_.frame;
    if (f.labelmap == l.labelmap && f.labelTable == l.labelTable)
        return;
    try {
        auto next = loadLabels(f, l.volume);
        waitForPsnr();  // it reads the old scene data's label layer
        l.setLabels(std::move(next), f);
        selectedLabel_.reset();
        pendingColour_.reset();
    } catch (const std::exception& e) {
        // Said as a volume that does not load is; the levers go back to the labels shown, so that
        // the saved view and the copied line say what the picture does.
        error_ = e.what();
        std::cerr << "cornrow-view: " << error_ << "\n";
        f.labelmap = l.labelmap;
        f.labelTable = l.labelTable;
    }
}

void Viewer::recolourLabel(int id, glm::dvec3 colour)
{
    Loaded& l = *loaded_;
    if (!l.labels || !l.labels->table.find(id))
        throw core::InputError("label " + std::to_string(id) + ": not in the frame's label table");
    const auto file = std::filesystem::absolute(nextFree(screenshotDir_, "cornrow-view-labels", "json")).lexically_normal();
    core::LabelTable table = recoloured(l.labels->table, id, colour, file.string());
    writeLabelTableJson(file, table);
    waitForPsnr();  // it reads the old scene data's label layer
    l.setLabelTable(std::move(table), file.string());
    state_.frame.labelTable = file.string();
    note_ = "label colours: " + file.string();
    changed();
}

bool Viewer::editTransferFunction(const PointEdit& edit)
{
    if (!editPoints(state_.frame.scene.transferFunction, editor_, edit))
        return false;
    changed();
    return true;
}

TransferEditor& Viewer::overlayEditor(std::size_t i)
{
    if (overlayEditors_.size() <= i)
        overlayEditors_.resize(i + 1);
    return overlayEditors_[i];
}

bool Viewer::editOverlayTransferFunction(std::size_t i, const PointEdit& edit)
{
    if (i >= state_.frame.scene.overlays.size())
        return false;
    renderer::OverlaySettings& o = state_.frame.scene.overlays[i];
    const std::optional<core::IntensityWindow> own = o.transferFunction.dataWindow();
    if (!editPoints(o.transferFunction, overlayEditor(i), edit))
        return false;
    if (own && !o.window)
        o.window = own;  // the edited points have no window of their own
    changed();
    return true;
}

bool Viewer::editTransferFunction2D(const BoxEdit& edit)
{
    std::optional<core::TransferFunction2D>& tf = state_.frame.scene.transferFunction2D;
    BoxEditor::Boxes boxes = tf ? tf->boxes() : BoxEditor::Boxes{};
    if (!edit(boxEditor_, boxes))
        return false;
    if (boxes.empty()) {
        tf.reset();
        boxEditor_.reset();
    } else {
        // The editor keeps every box valid, so this does not throw.
        tf = core::TransferFunction2D(std::move(boxes), "the edited boxes");
    }
    changed();
    return true;
}

void Viewer::useTransferFunction2D(bool on)
{
    std::optional<core::TransferFunction2D>& tf = state_.frame.scene.transferFunction2D;
    if (on == tf.has_value())
        return;
    boxEditor_.reset();
    if (on)
        tf = core::TransferFunction2D({firstBox(state_.frame.scene.transferFunction)}, "the first box");
    else
        tf.reset();
    changed();
}

const Histogram2D& Viewer::histogram2D()
{
    Loaded& l = *loaded_;
    const auto key = std::pair(*state_.frame.scene.window, state_.frame.scene.gradientFilter);
    if (l.histogram2DFor != key) {
        l.histogram2D = valueGradientHistogram(l.volume, key.first, l.data->gradients(key.second));
        l.histogram2DFor = key;
    }
    return l.histogram2D;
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
        next.frame.scene.window.value_or(next.frame.scene.transferFunction.dataWindow().value_or(loaded_->data->defaultWindow()));
    next.frame.sampling.step = next.frame.sampling.stepFor(next.frame.mode);
    setState(next);
}

std::vector<std::string> Viewer::copyRenderCommand()
{
    FrameOptions frame = renderedFrame(state_, state_.frame.mode, renderSize_);
    // Paths that exist are made absolute, so that the line runs from any folder.
    std::error_code ec;
    if (std::filesystem::exists(frame.volume, ec))
        frame.volume = std::filesystem::absolute(frame.volume).lexically_normal().string();
    for (std::optional<std::string>* file : {&frame.labelmap, &frame.labelTable})
        if (*file && std::filesystem::exists(**file, ec))
            *file = std::filesystem::absolute(**file).lexically_normal().string();
    for (std::string& file : frame.overlays)
        if (std::filesystem::exists(file, ec))
            file = std::filesystem::absolute(file).lexically_normal().string();
    const auto out = std::filesystem::absolute(nextFree(screenshotDir_, "cornrow-command", "png")).lexically_normal();
    // Points no --tf or --overlay-tf names (they were edited) go to files beside the picture.
    const auto writeBeside = [&](core::TransferFunction& tf, const std::string& suffix) {
        if (namedByFlag(tf))
            return;
        const auto file = out.parent_path() / (out.stem().string() + suffix + ".json");
        tf.writeJsonFile(file);
        tf = core::TransferFunction(tf.points(), file.string());
    };
    writeBeside(frame.scene.transferFunction, "");
    for (std::size_t i = 0; i < frame.scene.overlays.size(); ++i)
        writeBeside(frame.scene.overlays[i].transferFunction, "-overlay-" + std::to_string(i + 1));
    std::vector<std::string> args = levers::renderCommandLine(frame);
    args.insert(args.end(), {"--out", out.string()});
    const std::string line = "cornrow render " + levers::shellLine(args);
    std::cout << line << "\n";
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

    updatePsnr();

    show(layout, framebuffer);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    writeRequestedScreenshots(framebuffer);
    glfwSwapBuffers(window_);
}

}  // namespace cornrow::app::viewer
