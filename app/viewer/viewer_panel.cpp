// cornrow-view's sidebar (app/viewer/viewer.h): the volume, the levers of the frame (their
// choices and slider ranges from the registry, read and set through each lever's own codec, so a
// widget holds what the flag would), the label layer's legend, the files, the measurements and
// the help; the layer list and the 2D transfer function are layer_panel.cpp's. Each widget
// measures what it needs, so that the next frame's sidebar fits its widest row.

#include "app/viewer/viewer.h"

#include "app/viewer/label_pick.h"
#include "app/viewer/viewer_internal.h"
#include "core/gl/frame_timer.h"
#include "core/scene/preintegration.h"
#include "levers/codecs.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace cornrow::app::viewer {

// A label's width is ImGui's own measure of it, so no label is ever cut off.
float textWidth(const char* text) { return ImGui::CalcTextSize(text, nullptr, true).x; }
float checkboxWidth(const char* label)
{
    return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + textWidth(label);
}
float buttonWidth(const char* label) { return textWidth(label) + 2.0f * ImGui::GetStyle().FramePadding.x; }

namespace {

// The legend shows this many rows and scrolls the rest (aal has 116 labels, some atlases hundreds).
constexpr int kLegendRows = 12;

std::vector<double> numbersOf(const std::string& text)
{
    std::vector<double> values;
    std::stringstream s(text);
    for (std::string item; std::getline(s, item, ',');)
        values.push_back(std::stod(item));
    return values;
}

}  // namespace

void Viewer::measureLabel(const char* label, float extra)
{
    metrics_.widestItemLabel = std::max(metrics_.widestItemLabel, ImGui::CalcTextSize(label, nullptr, true).x + extra);
}

void Viewer::measureRow(float width) { metrics_.widestRow = std::max(metrics_.widestRow, width); }

bool Viewer::checkbox(const char* label, bool* value)
{
    measureRow(checkboxWidth(label));
    return ImGui::Checkbox(label, value);
}

bool Viewer::button(const char* label)
{
    measureRow(buttonWidth(label));
    return ImGui::Button(label);
}

void Viewer::line(const std::string& text)
{
    measureRow(textWidth(text.c_str()));
    ImGui::TextUnformatted(text.c_str());
}

bool Viewer::leverCombo(const char* label, const std::string& flag, const std::string& unset)
{
    const levers::Lever& l = levers::lever(Command::View, flag);
    const std::vector<std::string> names = l.choicesFor(Command::View);
    const std::string current = l.text(state_).value_or(unset);
    measureLabel(label, 0.0f);
    bool change = false;
    if (ImGui::BeginCombo(label, current.c_str())) {
        for (const std::string& name : names)
            if (ImGui::Selectable(name.c_str(), name == current)) {
                l.parse(Command::View, flag, name)(state_);
                change = true;
            }
        ImGui::EndCombo();
    }
    return change;
}

bool Viewer::leverSliders(const std::string& flag, float indent)
{
    const levers::Lever& l = levers::lever(Command::View, flag);
    std::vector<double> values = numbersOf(l.text(state_).value_or("0"));
    bool change = false;
    for (std::size_t i = 0; i < l.sliders().size() && i < values.size(); ++i) {
        const levers::Slider& s = l.sliders()[i];
        measureLabel(s.label, indent);
        float v = static_cast<float>(values[i]);
        if (ImGui::SliderFloat(s.label, &v, static_cast<float>(s.lo), static_cast<float>(s.hi), s.hi > 16.0 ? "%.0f" : "%.3f",
                               s.logarithmic ? ImGuiSliderFlags_Logarithmic : 0)) {
            values[i] = v;
            change = true;
        }
    }
    if (change) {
        std::string text;
        for (double v : values)
            text += (text.empty() ? "" : ",") + levers::exactNumber(v);
        attempt([&] { l.parse(Command::View, flag, text)(state_); });
    }
    return change;
}

bool Viewer::textLever(const char* label, std::string& value)
{
    // Set on Enter; while it is typed ImGui keeps the text in the field, so the buffer is made
    // afresh from the lever each frame (long enough for the list a legend edit writes, plus typing).
    std::vector<char> text(value.size() + 1024);
    copyInto(text.data(), text.size(), value);
    measureLabel(label, 0.0f);
    if (!ImGui::InputText(label, text.data(), text.size(), ImGuiInputTextFlags_EnterReturnsTrue))
        return false;
    value = text.data();
    return true;
}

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
    followOverlayLevers();  // the volumes of the layer list as it is now, before its rows read them
    const ImGuiStyle& style = ImGui::GetStyle();
    metrics_.itemInnerSpacing = style.ItemInnerSpacing.x;
    metrics_.windowPadding = style.WindowPadding.x;
    metrics_.scrollbar = style.ScrollbarSize;
    if (state_.viewer.panelCollapsed) {
        // Only the button that brings it back, over the picture's corner.
        ImGui::SetNextWindowPos(ImVec2(4, 4));
        ImGui::Begin("##expand", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                              ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBackground);
        if (ImGui::Button(">> panel (Tab)")) {
            state_.viewer.panelCollapsed = false;
            changed();
        }
        ImGui::End();
        return;
    }
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(sidebar_.width, ImGui::GetIO().DisplaySize.y));
    ImGui::Begin("cornrow", nullptr, ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                                         ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                         ImGuiWindowFlags_AlwaysVerticalScrollbar);
    ImGui::PushItemWidth(sidebar_.itemWidth);
    bool change = false;
    if (button("<< hide (Tab)")) {
        state_.viewer.panelCollapsed = true;
        change = true;
    }
    panelVolume();
    ImGui::Separator();
    change |= panelSampling();
    ImGui::Separator();
    panelTransferFunction();
    ImGui::Separator();
    change |= panelShading();
    change |= panelSplit();
    if (refusal_)
        ImGui::TextWrapped("cannot draw this frame: %s", refusal_->c_str());
    ImGui::Separator();
    // The layers' sections open by themselves where the frame uses them.
    change |= panelTransferFunction2D();
    ImGui::Separator();
    change |= panelLayers();
    ImGui::Separator();
    if (labels()) {
        change |= panelLabels();
        ImGui::Separator();
    }
    change |= panelCamera();
    ImGui::Separator();
    panelFiles();
    ImGui::Separator();
    panelMeasurements();
    ImGui::PopItemWidth();
    ImGui::End();
    if (change)
        changed();
}

// The volume: its name and size, a spec typed here or a file dropped on the window.
void Viewer::panelVolume()
{
    const core::Volume& volume = loaded_->volume;
    char dims[160];
    std::snprintf(dims, sizeof dims, "%dx%dx%d %s", volume.dims().x, volume.dims().y, volume.dims().z,
                  std::string(core::toString(volume.type())).c_str());
    ImGui::TextWrapped("%s", volume.name().c_str());  // wrapped, not measured: a long name must not widen the sidebar
    ImGui::TextUnformatted(dims);
    measureLabel("volume", 0.0f);
    const bool entered = ImGui::InputText("volume", volumePath_, sizeof volumePath_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (button("open") || entered)
        load(volumePath_);
    if (!error_.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
        ImGui::TextWrapped("%s", error_.c_str());
        ImGui::PopStyleColor();
    }
}

// The mode, the compositing, the step and the window (its sliders span the data's range).
bool Viewer::panelSampling()
{
    FrameOptions& f = state_.frame;
    bool change = leverCombo("mode", "--mode");
    change |= leverCombo("compositing", "--compositing");
    change |= leverSliders("--step", 0.0f);
    const core::IntensityWindow range = dataRange();
    change |= windowSliders(*f.scene.window, range);
    if (f.scene.compositing == core::Compositing::Iso) {
        float iso = static_cast<float>(f.scene.iso.value_or(f.scene.window->centre));
        measureLabel("iso value", 0.0f);
        if (ImGui::SliderFloat("iso value", &iso, static_cast<float>(range.lower()), static_cast<float>(range.upper()))) {
            f.scene.iso = iso;
            change = true;
        }
    }
    return change;
}

// A window's centre and width, over a volume's range of values.
bool Viewer::windowSliders(core::IntensityWindow& window, const core::IntensityWindow& range)
{
    float centre = static_cast<float>(window.centre), width = static_cast<float>(window.width);
    const float lo = static_cast<float>(range.lower()), hi = static_cast<float>(range.upper());
    bool change = false;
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
    return change;
}

// The transfer function: a preset, or the points edited on the canvas over the histogram.
void Viewer::panelTransferFunction()
{
    static const auto presets = core::TransferFunction::presetNames();
    const std::string& tfName = state_.frame.scene.transferFunction.name();
    line("transfer function");
    measureLabel("preset", 0.0f);
    if (ImGui::BeginCombo("preset", tfName.c_str())) {
        for (const auto& name : presets)
            if (ImGui::Selectable(name.c_str(), name == tfName))
                setTransferFunction(core::TransferFunction::preset(name));
        ImGui::EndCombo();
    }
    transferCanvas(state_.frame.scene.transferFunction, *state_.frame.scene.window, loaded_->histogram, editor_,
                   [&](const PointEdit& edit) { return editTransferFunction(edit); });
    fileRow("tf file", tfPath_, sizeof tfPath_, "save tf", "load tf", [&](const auto& p) { saveTransferFunction(p); },
            [&](const auto& p) { loadTransferFunction(p); });
}

// Lighting and its terms, gradient colours, opacity correction, pre-integration, jitter.
bool Viewer::panelShading()
{
    FrameOptions& f = state_.frame;
    core::Lighting& light = f.scene.lighting;
    bool change = checkbox("lighting (L)", &light.enabled);
    measureRow(ImGui::GetTreeNodeToLabelSpacing() + textWidth("lighting parameters"));
    if (light.enabled && ImGui::TreeNode("lighting parameters")) {
        change |= leverSliders("--shading", ImGui::GetStyle().IndentSpacing);
        ImGui::TreePop();
    }
    change |= checkbox("gradient colour (G)", &f.scene.showGradients);
    change |= checkbox("opacity correction (O)", &f.scene.opacityCorrection);
    bool preintegrated = f.scene.classification == core::Classification::Preintegrated;
    change |= checkbox("pre-integrated (P)", &preintegrated);
    f.scene.classification = preintegrated ? core::Classification::Preintegrated : core::Classification::Post;
    if (preintegrated && !preintegrationApplies(f))
        ImGui::TextWrapped("(for DVR with opacity correction: post-classification now)");
    else if (preintegrated && preintegrationMs_)
        ImGui::TextWrapped("table built in %.1f ms", *preintegrationMs_);
    change |= leverCombo("filter", "--filter");
    if (filter_)
        ImGui::TextWrapped("%s filter: %s", filter_->exact ? "exact" : "hardware", filter_->reason.c_str());
    change |= checkbox("jitter (J)", &f.sampling.jitter);
    return change;
}

// The split view: its second mode, and why it has no difference to show, or the PSNR between.
bool Viewer::panelSplit()
{
    bool change = checkbox("split view (D)", &state_.viewer.split);
    if (!state_.viewer.split)
        return change;
    change |= leverCombo("second mode", "--second-mode", std::string(renderer::toString(secondMode(state_))));
    if (const std::string refusal = splitRefusal(state_); !refusal.empty())
        ImGui::TextWrapped("%s", refusal.c_str());
    else if (splitPsnr_)
        ImGui::Text("PSNR between the two: %.2f dB", *splitPsnr_);
    return change;
}

// The label layer: its style and levers, the label picked last, and the legend, each label of the
// table (through a filter) with its checkbox, colour and "isolate". Every edit is a lever, so the
// view file and the copied render line carry it: what is shown is --show-labels (a list of ids,
// label_pick.h's showList), a colour a table file named by --lut (recolourLabel).
bool Viewer::panelLabels()
{
    // A colour is chosen by dragging in the picker (or typed in it): the table file is written
    // once, when nothing is held any more, not at every step of the drag. Before the table is read
    // below: this replaces it.
    if (pendingColour_ && !ImGui::IsAnyItemActive()) {
        // Copied out of the optional before it is reset (and not as a structured binding, which
        // clang 14's lambdas cannot capture).
        const auto pending = *pendingColour_;
        pendingColour_.reset();
        attempt([&] { recolourLabel(pending.first, glm::dvec3(pending.second)); });
    }
    const core::LabelData& data = *labels();
    const core::LabelTable& table = data.table;
    renderer::LabelSettings& settings = state_.frame.scene.labels;
    measureRow(ImGui::GetTreeNodeToLabelSpacing() + textWidth("labels"));
    if (!ImGui::CollapsingHeader("labels", ImGuiTreeNodeFlags_DefaultOpen))
        return false;
    // Wrapped, not measured: a long file name must not widen the sidebar.
    ImGui::TextWrapped("%zu labels, %s", table.labels().size(), table.source().c_str());
    bool change = leverCombo("label style", "--label-style");
    if (settings.style == core::LabelStyle::Surface && !data.ofTheVolume)
        change |= leverSliders("--label-context", 0.0f);
    change |= textLever("show labels", settings.show);
    change |= textLever("label opacity", settings.opacity);
    const core::Label* selected = selectedLabel_ ? table.find(*selectedLabel_) : nullptr;
    if (selected)
        ImGui::TextWrapped("selected: %s (id %d)", selected->name.c_str(), selected->id);
    else
        ImGui::TextWrapped("click the picture to select a label");

    // What the list shows now; a list the table refuses shows none checked (the refusal says why),
    // and the next toggle writes a list of its own.
    std::vector<bool> shown;
    try {
        shown = core::selectLabels(table, settings.show);
    } catch (const core::InputError&) {
        shown.assign(static_cast<std::size_t>(table.maxId()) + 1, false);
    }
    bool showChanged = false;
    const ImGuiStyle& style = ImGui::GetStyle();
    measureRow(buttonWidth("show all") + style.ItemSpacing.x + buttonWidth("hide all"));
    if (ImGui::Button("show all")) {
        shown.assign(shown.size(), true);
        showChanged = true;
    }
    ImGui::SameLine();
    if (ImGui::Button("hide all")) {
        shown.assign(shown.size(), false);
        showChanged = true;
    }
    measureLabel("filter", 0.0f);
    ImGui::InputText("filter", labelFilter_, sizeof labelFilter_);
    std::vector<const core::Label*> rows;
    for (const core::Label& l : table.labels())
        if (labelMatches(l, labelFilter_))
            rows.push_back(&l);
    if (rows.empty())
        ImGui::TextUnformatted("no label matches");

    // A row: its checkbox and colour (two frame squares), "isolate", and the name, at least this
    // wide before the list's own scrollbar clips it.
    const float rowHeight = ImGui::GetFrameHeightWithSpacing();
    measureRow(2.0f * ImGui::GetFrameHeight() + buttonWidth("isolate") + textWidth("Precentral_L (1)") +
               3.0f * style.ItemSpacing.x + 2.0f * style.WindowPadding.x + style.ScrollbarSize);
    const int visible = std::min(static_cast<int>(rows.size()), kLegendRows);
    if (!rows.empty() &&
        ImGui::BeginChild("##legend", ImVec2(0.0f, visible * rowHeight + 2.0f * style.WindowPadding.y), true)) {
        if (scrollToSelected_) {
            const auto at = std::find_if(rows.begin(), rows.end(), [&](const core::Label* l) { return l == selected; });
            if (at != rows.end())
                ImGui::SetScrollY((static_cast<float>(at - rows.begin()) - 0.5f * (visible - 1)) * rowHeight);
            scrollToSelected_ = false;
        }
        ImGuiListClipper clipper;
        clipper.Begin(static_cast<int>(rows.size()), rowHeight);
        while (clipper.Step())
            for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
                const core::Label& l = *rows[static_cast<std::size_t>(i)];
                ImGui::PushID(l.id);
                bool on = shown[static_cast<std::size_t>(l.id)];
                if (ImGui::Checkbox("##shown", &on)) {
                    shown[static_cast<std::size_t>(l.id)] = on;
                    showChanged = true;
                }
                ImGui::SameLine();
                glm::vec3 c = pendingColour_ && pendingColour_->first == l.id ? pendingColour_->second : glm::vec3(l.colour);
                if (ImGui::ColorEdit3("##colour", &c.x, ImGuiColorEditFlags_NoInputs | ImGuiColorEditFlags_NoLabel))
                    pendingColour_ = std::pair(l.id, c);
                ImGui::SameLine();
                if (ImGui::Button("isolate")) {
                    shown.assign(shown.size(), false);
                    shown[static_cast<std::size_t>(l.id)] = true;
                    showChanged = true;
                }
                ImGui::SameLine();
                const std::string name = l.name + " (" + std::to_string(l.id) + ")";
                if (ImGui::Selectable(name.c_str(), &l == selected))
                    selectedLabel_ = l.id;
                ImGui::PopID();
            }
    }
    if (!rows.empty())
        ImGui::EndChild();
    if (showChanged) {
        settings.show = showList(table, shown);
        change = true;
    }
    return change;
}

// The camera, as the flags of `cornrow render` would set it.
bool Viewer::panelCamera()
{
    core::CameraSettings& camera = state_.frame.camera;
    bool change = false;
    if (leverCombo("view", "--view")) {
        camera.azimuth = camera.elevation = 0.0;  // the named view itself
        change = true;
    }
    // Wrapped, not measured: a long number must not widen the sidebar.
    ImGui::TextWrapped("azimuth %.1f  elevation %.1f", camera.azimuth, camera.elevation);
    ImGui::TextWrapped("zoom %.3g  pan %.2f, %.2f", camera.zoom, camera.pan.x, camera.pan.y);
    if (button("reset camera (R)")) {
        resetCamera(state_, initial_);
        change = true;
    }
    return change;
}

void Viewer::panelFiles()
{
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
}

// The frame time, the bricks streaming, the PSNR against the reference, and the keys.
void Viewer::panelMeasurements()
{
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
    if (state_.viewer.help)
        ImGui::TextWrapped("1-4 mode  M compositing  L light  G gradients  +/- step  J jitter  O opacity correction  "
                           "P pre-integration  D split  R reset camera  S screenshot  W window screenshot  C render "
                           "command  Tab panel  H help  Esc quit. Mouse: left orbit, wheel zoom, right window, middle pan, "
                           "click a label to select it. Drop a volume file on the window to open it.");
    else
        line("H: help");
}

}  // namespace cornrow::app::viewer
