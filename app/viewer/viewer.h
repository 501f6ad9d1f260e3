#pragma once
// cornrow-view's window: GLFW 3 + GLX, OpenGL 3.3 core, a Dear ImGui sidebar. It renders the scene
// with any of the four GPU modes into float framebuffers and shows them in the area the sidebar
// leaves; switching modes keeps the uploaded textures, and a new volume (dropped on the window or
// opened from the panel) replaces the old one as a whole. Everything it shows is a ViewState
// (view_state.h); the editors are GL-free models: the transfer function's points
// (transfer_editor.h), one editor for the intensity's and one for each overlay's, the 2D
// function's boxes (box_editor.h) over the histogram of value against gradient magnitude
// (histogram_2d.h), and the layer list (layer_list.h).
//
// Mouse: left-drag orbits, wheel zooms, right-drag adjusts the window (horizontal: width,
// vertical: centre), middle-drag pans; a left click without a drag picks the label under it
// where the frame has a label layer (label_pick.h), named in the panel's legend, which also
// shows, hides, isolates and recolours the labels. Keys: 1-4 axis2d, axis3d, view, ray; M cycles
// DVR, MIP, isosurface; L lighting; G gradient colour; + and - the step; J jitter; O opacity
// correction; P pre-integrated classification (DVR with opacity correction); D the split view
// (the mode, a second mode, their difference x10 as a heat map); R resets the camera; S writes the
// frame as a numbered PNG, W the whole window; C copies the `cornrow render` line of the view; Tab
// hides the sidebar; H help; Esc quits. While the mouse drags, frames render at half resolution;
// when nothing changes, nothing renders. A frame whose bricks stream is drawn over several turns.
//
// Tests drive it without an event loop: renderFrame() is one turn of it, and the rest of the
// public interface is what the panel's buttons do.

#include "app/options.h"
#include "app/viewer/box_editor.h"
#include "app/viewer/transfer_editor.h"
#include "app/viewer/view_layout.h"
#include "app/viewer/view_state.h"
#include "core/bricks/brick_order.h"
#include "core/error.h"
#include "core/image/image.h"
#include "core/scene/label_layer.h"
#include "core/scene/scene.h"
#include "core/volume/volume.h"

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

struct GLFWwindow;

namespace cornrow::app::viewer {

struct Histogram2D;
struct ValueHistogram;

class Viewer {
public:
    // Loads the volume and opens the window on the levers given (the window and the step may be
    // unset: the defaults then). Throws InputError for a volume that does not load, a mode the
    // viewer does not show, no display or no OpenGL 3.3.
    explicit Viewer(const ViewState& options);
    ~Viewer();
    Viewer(const Viewer&) = delete;
    Viewer& operator=(const Viewer&) = delete;

    // Runs until the window is closed (Esc); returns the exit code.
    int run();
    // One turn of the loop, without waiting: the events so far, the panel, the frame if anything
    // changed since the last one, the window shown.
    void renderFrame();

    GLFWwindow* window() const { return window_; }
    const ViewState& state() const { return state_; }
    // Sets what is shown; the next renderFrame draws it.
    void setState(const ViewState& state);

    // Replaces the volume (a volume spec, as --volume takes it): its scene data, renderer,
    // statistics, histogram, data range and default window, and its label data (the levers'
    // --labelmap and --lut, app/layer_inputs.h). A spec that fails to load, or whose label data
    // does not, keeps the current volume and shows the one-line error in the panel: false, with
    // error(). Where --labelmap or --lut change otherwise (setState, a view file), the next frame
    // loads the label data they name, with the same report where it fails.
    bool load(const std::string& spec);
    const core::Volume& volume() const;
    // The label layer's data, where the frame has one.
    const core::LabelData* labels() const;
    const core::IntensityWindow& dataRange() const;
    // The last error the panel shows (a file that did not load or save), or empty.
    const std::string& error() const { return error_; }

    // The transfer function's points through the editor's model; the frame renders again when
    // `edit` reports a change.
    using PointEdit = std::function<bool(TransferEditor&, TransferEditor::Points&)>;
    bool editTransferFunction(const PointEdit& edit);
    const TransferEditor& transferEditor() const { return editor_; }
    // The same for overlay i's function, through its own editor (false for no overlay i). Points
    // in data units keep standing over their window, which the overlay's --overlay-window then
    // holds.
    bool editOverlayTransferFunction(std::size_t i, const PointEdit& edit);
    // The 2D function's boxes through theirs; the last box deleted leaves the frame its 1D
    // function (no --tf2d). An edited function has no file: the copied line writes it inline.
    using BoxEdit = std::function<bool(BoxEditor&, BoxEditor::Boxes&)>;
    bool editTransferFunction2D(const BoxEdit& edit);
    const BoxEditor& boxEditor() const { return boxEditor_; }
    // The panel's "by gradient magnitude (2D)": on, a 2D function of one box (firstBox, in
    // box_editor.h) where the frame has none; off, none.
    void useTransferFunction2D(bool on);

    // What the panel's buttons do; each throws InputError naming the file.
    void saveTransferFunction(const std::filesystem::path& path) const;
    void loadTransferFunction(const std::filesystem::path& path);
    void saveViewState(const std::filesystem::path& path) const;
    void loadViewState(const std::filesystem::path& path);
    // The legend's colour edit: the table with label `id` in `colour` (straight, [0,1]) written
    // as a numbered JSON table in the screenshot folder (never overwritten) and named by --lut,
    // so that the saved view and the copied render line carry it.
    void recolourLabel(int id, glm::dvec3 colour);

    // A click on a pane at `cursor` (window pixels): the first label along its ray whose opacity
    // is at least kPickOpacity (label_pick.h) is selected, or none; nothing where the frame has
    // no label layer or the cursor is on no volume pane.
    void selectLabelAt(glm::dvec2 cursor);
    const std::optional<int>& selectedLabel() const { return selectedLabel_; }

    // C: the `cornrow render` arguments that reproduce the first pane (its transfer function and
    // each overlay's written to files in the screenshot folder where no preset names them, and an
    // --out beside them), printed on stdout as one shell line and put on the clipboard.
    std::vector<std::string> copyRenderCommand();

    // The first pane as last rendered, read back from the GPU; and its size.
    core::Image frameImage() const;
    glm::ivec2 renderSize() const { return renderSize_; }
    // The split view's PSNR between its two modes (dB), when it last rendered both.
    std::optional<double> splitPsnr() const { return splitPsnr_; }
    // S and W: written once the next frame is shown; the path of the last one written.
    void requestScreenshot() { screenshotRequested_ = true; }
    void requestWindowScreenshot() { windowScreenshotRequested_ = true; }
    const std::optional<std::filesystem::path>& lastScreenshot() const { return lastScreenshot_; }
    const std::optional<std::filesystem::path>& lastWindowScreenshot() const { return lastWindowScreenshot_; }

    // A bricked frame whose bricks stream draws for about this long a turn (the first pane; the
    // split view draws whole), showing what it has composited so far; the frame goes on in the
    // next turns, unless something changes, when a new one starts. While it does, streaming()
    // says how far it is; S and the PSNR wait for the whole frame.
    static constexpr double kStreamBudgetMs = 100.0;
    void setStreamBudgetMs(double ms) { streamBudgetMs_ = ms; }
    const std::optional<core::BrickCount>& streaming() const { return streaming_; }

    ViewLayout layout() const;
    float sidebarWidth() const { return sidebar_.width; }
    std::string title() const { return title_; }

private:
    struct Loaded;
    struct Gpu;
    struct Input {
        int button = -1;
        double x = 0.0, y = 0.0;
        glm::dvec2 press{0.0};  // where the button went down: a release there is a click
    };

    static Viewer& of(GLFWwindow* window);
    static void onKey(GLFWwindow* window, int key, int scancode, int action, int mods);
    static void onButton(GLFWwindow* window, int button, int action, int mods);
    static void onCursor(GLFWwindow* window, double x, double y);
    static void onScroll(GLFWwindow* window, double dx, double dy);
    static void onDrop(GLFWwindow* window, int count, const char** paths);

    void turn();
    // The sidebar (viewer_panel.cpp), a section a function; those that change the frame say so.
    void panel();
    void panelVolume();
    bool panelSampling();
    void panelTransferFunction();
    bool panelTransferFunction2D();  // layer_panel.cpp, as the two below
    bool panelLayers();
    // Overlay i's row; a button that changes the list sets `reorder`, done after the rows.
    bool panelOverlay(std::size_t i, std::function<bool()>& reorder);
    bool panelShading();
    bool panelSplit();
    bool panelCamera();
    bool panelLabels();
    void panelFiles();
    void panelMeasurements();
    // Widgets of levers, from the registry: a combo of a choice's names (`unset`: what an unset
    // optional lever shows), the sliders of a lever's numbers.
    bool leverCombo(const char* label, const std::string& flag, const std::string& unset = "");
    bool leverSliders(const std::string& flag, float indent);
    bool textLever(const char* label, std::string& value);  // a text lever's field, set on Enter
    bool checkbox(const char* label, bool* value);
    bool button(const char* label);
    void line(const std::string& text);
    bool windowSliders(core::IntensityWindow& window, const core::IntensityWindow& range);
    // A transfer function's canvas (transfer_canvas.cpp): `tf` over `window` on its volume's
    // histogram, the mouse through `edit` to `editor`; the intensity's and each overlay's.
    void transferCanvas(const core::TransferFunction& tf, const core::IntensityWindow& window, const ValueHistogram& histogram,
                        TransferEditor& editor, const std::function<bool(const PointEdit&)>& edit);
    void boxCanvas();  // the 2D function's boxes over histogram2D()
    // The histogram of the intensity through the window against its gradient magnitude, made
    // again when the window or the gradient filter changes.
    const Histogram2D& histogram2D();
    TransferEditor& overlayEditor(std::size_t i);
    void fileRow(const char* label, char* path, std::size_t size, const char* save, const char* load,
                 const std::function<void(const std::filesystem::path&)>& onSave,
                 const std::function<void(const std::filesystem::path&)>& onLoad);
    void pictureLabels(const ViewLayout& layout);
    void render(glm::ivec2 paneSize);
    void continueFrame();                          // the next bricks of the frame streaming_
    // The first pane's frame, or the part of it `span` names (streaming_ then says how far it
    // is): its time.
    double drawFirstPane(const FrameOptions& first, const core::Scene& scene, core::BrickSpan span);
    void refuseFrame(const core::SceneError& e);  // said in the panel, the pane cleared
    void finishTurn(const FrameOptions& first);    // the frame time and the title
    void show(const ViewLayout& layout, glm::ivec2 framebuffer);
    void writeRequestedScreenshots(glm::ivec2 framebuffer);
    void updatePsnr();  // starts a requested PSNR job, collects a finished one
    void followLabelLevers();  // the label data the levers name, where they changed since it was loaded
    void followOverlayLevers();  // the same for the overlays' volumes
    void changed() { dirty_ = true; }
    void attempt(const std::function<void()>& action);  // an InputError goes to error_
    void measureLabel(const char* label, float extra);  // the sidebar's widest item label
    void measureRow(float width);                       // the sidebar's widest row
    void setTransferFunction(core::TransferFunction tf);
    void waitForPsnr();

    GLFWwindow* window_ = nullptr;
    std::filesystem::path screenshotDir_;
    std::unique_ptr<Loaded> loaded_;
    std::unique_ptr<Gpu> gpu_;
    ViewState state_, initial_;
    TransferEditor editor_;
    std::vector<TransferEditor> overlayEditors_;  // by overlay index; forgotten when the list changes
    BoxEditor boxEditor_;
    Input input_;
    bool dirty_ = true, dragging_ = false;
    glm::ivec2 renderSize_{0}, renderedPane_{0};
    SidebarMetrics metrics_;
    SidebarSize sidebar_;
    std::string error_, note_, title_;
    std::optional<double> splitPsnr_, frameMs_, preintegrationMs_;
    std::optional<core::FilterChoice> filter_;  // the first pane's last frame's (--filter auto chooses)
    std::optional<std::string> refusal_;  // why the current frame cannot be drawn
    std::optional<core::BrickCount> streaming_;  // the first pane's frame, while it is drawn in turns
    double streamBudgetMs_ = kStreamBudgetMs, streamedMs_ = 0.0;
    std::vector<double> frameTimes_;      // the last 30
    bool screenshotRequested_ = false, windowScreenshotRequested_ = false;
    std::optional<std::filesystem::path> lastScreenshot_, lastWindowScreenshot_;
    bool psnrRequested_ = false;
    std::optional<double> referencePsnr_;
    // The panel's text fields.
    char volumePath_[1024] = "", tfPath_[1024] = "", viewPath_[1024] = "", labelFilter_[128] = "", overlayPath_[1024] = "";
    // The label picked last, and whether the legend is yet to scroll to it.
    std::optional<int> selectedLabel_;
    bool scrollToSelected_ = false;
    // A colour being chosen in the legend's picker: applied (a file written) once the mouse is up.
    std::optional<std::pair<int, glm::vec3>> pendingColour_;
};

}  // namespace cornrow::app::viewer
