#pragma once
// What the parts of the Viewer share (viewer.cpp, viewer_input.cpp, viewer_panel.cpp,
// layer_panel.cpp, transfer_canvas.cpp, viewer_frames.cpp, picture_labels.cpp): what one volume
// brings, the GL side of the panes, and a few helpers. Not for use outside app/viewer/.

#include "app/viewer/viewer.h"

#include "app/viewer/histogram_2d.h"
#include "core/gl/framebuffer.h"
#include "core/scene/camera.h"
#include "core/scene/label_layer.h"
#include "core/volume/volume_statistics.h"
#include "renderer/renderer.h"
#include "renderer/scene_builder.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cornrow::app::viewer {

inline constexpr std::size_t kFrameTimesKept = 30;

// Log counts of a volume's values over its range [lo, hi], under a transfer-function canvas.
struct ValueHistogram {
    explicit ValueHistogram(const core::Volume& volume)
    {
        const core::VolumeStatistics stats = core::computeStatistics(volume, 256);
        lo = stats.min;
        hi = stats.max;
        for (std::size_t count : stats.histogram)
            counts.push_back(std::log1p(static_cast<float>(count)));
        max = counts.empty() ? 1.0f : std::max(*std::max_element(counts.begin(), counts.end()), 1e-6f);
    }
    std::vector<float> counts;
    float max = 1.0f;
    double lo = 0.0, hi = 0.0;
};

// What one volume brings: everything a new volume replaces. The scene data and the renderer
// refer to the volume, and the scene data to the label data, so they live and die together.
struct Viewer::Loaded {
    Loaded(core::Volume v, std::string spec, std::optional<core::LabelData> l, const FrameOptions& frame)
        : volume(std::move(v)), labels(std::move(l)), labelmap(frame.labelmap), labelTable(frame.labelTable),
          data(std::in_place, volume, labels ? &*labels : nullptr), histogram(volume), spec(std::move(spec)), renderer(volume)
    {
    }
    // The scene data again, for the layers held now; the scenes made of the old are gone with it
    // (the caller waits for the PSNR job first: its scene points into the old scene data).
    void remakeData()
    {
        data.reset();
        std::vector<const core::Volume*> shown;
        for (const auto& o : overlays)
            shown.push_back(o.get());
        data.emplace(volume, labels ? &*labels : nullptr, std::move(shown));
    }
    // Other label data (the levers name another label volume or table), or this data with
    // another table (a label recoloured): the scene data keeps the layers it made of the old, so
    // it is made again (and with it the gradients, when a lit frame next asks).
    void setLabels(std::optional<core::LabelData> next, const FrameOptions& frame)
    {
        labels = std::move(next);
        labelmap = frame.labelmap;
        labelTable = frame.labelTable;
        remakeData();
    }
    void setLabelTable(core::LabelTable table, const std::string& file)
    {
        labels->table = std::move(table);
        labelTable = file;
        remakeData();
    }
    // The overlays the levers name, in their order: a volume already loaded is kept (moved to its
    // new place), the others loaded (app/layer_inputs.h). Throws InputError as loadOverlays does,
    // leaving the overlays as they were.
    void setOverlays(const std::vector<std::string>& files);
    // Volumes loaded already, for `files` (before the window opened).
    void adoptOverlays(std::vector<core::Volume> volumes, const std::vector<std::string>& files);
    core::Volume volume;
    std::optional<core::LabelData> labels;  // where the frame has a label layer (app/layer_inputs.h)
    std::optional<std::string> labelmap, labelTable;  // the --labelmap and --lut they were loaded for
    // The overlays' volumes (each at its own address while loaded: the GPU keeps their textures by
    // it), the --overlay files they were loaded for and their histograms, in order.
    std::vector<std::unique_ptr<core::Volume>> overlays;
    std::vector<std::string> overlayFiles;
    std::vector<ValueHistogram> overlayHistograms;
    std::optional<renderer::SceneCache> data;  // always set: optional only to be made again (setLabels)
    ValueHistogram histogram;  // for the transfer function's canvas
    // For the 2D function's canvas, and the window and gradient filter it was made for (the
    // gradients are the volume's own, whenever the scene data is made again).
    Histogram2D histogram2D;
    std::optional<std::pair<core::IntensityWindow, gradients::GradientMethod>> histogram2DFor;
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


// The next free numbered file `prefix-NNNN.ext` in `dir`: nothing is ever overwritten.
std::filesystem::path nextFree(const std::filesystem::path& dir, const char* prefix, const char* extension);
// "ray DVR pre-integrated": the mode and its compositing as the title and the panes say them.
std::string modeLabel(Mode mode, const FrameOptions& frame);
void copyInto(char* buffer, std::size_t size, const std::string& text);
ImU32 colour(glm::vec3 c, float alpha = 1.0f);

// The sidebar's widths of a text, a checkbox with its label and a button (viewer_panel.cpp).
float textWidth(const char* text);
float checkboxWidth(const char* label);
float buttonWidth(const char* label);

// The viewer's levers, from the registry: a slider's range, the next of a choice's values.
const levers::Slider& sliderOf(const std::string& flag, std::size_t component = 0);
void nextChoice(ViewState& state, const std::string& flag);

}  // namespace cornrow::app::viewer
