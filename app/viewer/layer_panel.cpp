// cornrow-view's layer sections of the sidebar (app/viewer/viewer.h): the layer list, the
// intensity first and then each overlay (shown or hidden, its operator, its place in the list,
// its window over its own values, its mask threshold or sum weight, its own transfer function and
// canvas), and the 2D transfer function (its boxes over the histogram of value against gradient
// magnitude) with Levoy's gradient opacity. Every edit is a lever (the list's through
// layer_list.h), so the saved view and the copied render line carry it.

#include "app/viewer/viewer.h"

#include "app/viewer/layer_list.h"
#include "app/viewer/viewer_internal.h"
#include "levers/registry.h"

#include <imgui.h>

#include <algorithm>

namespace cornrow::app::viewer {

bool Viewer::panelLayers()
{
    FrameOptions& f = state_.frame;
    const Loaded& l = *loaded_;
    measureRow(ImGui::GetTreeNodeToLabelSpacing() + textWidth("layers"));
    if (!ImGui::CollapsingHeader("layers", f.overlays.empty() ? 0 : ImGuiTreeNodeFlags_DefaultOpen))
        return false;
    // Wrapped, not measured: a long file name must not widen the sidebar.
    ImGui::TextWrapped("1. %s: the intensity (its transfer function above)", l.volume.name().c_str());
    bool change = false;
    std::function<bool()> reorder;
    // The panel followed the levers before it began, so these agree but where a load failed.
    const std::size_t n = std::min({f.overlays.size(), f.scene.overlays.size(), l.overlays.size(), l.overlayHistograms.size()});
    for (std::size_t i = 0; i < n; ++i) {
        ImGui::PushID(static_cast<int>(i));
        ImGui::Separator();
        change |= panelOverlay(i, reorder);
        ImGui::PopID();
    }
    if (reorder && reorder()) {
        overlayEditors_.clear();  // their selections were of the old places
        change = true;
    }
    ImGui::Separator();
    measureLabel("overlay file", 0.0f);
    const bool entered = ImGui::InputText("overlay file", overlayPath_, sizeof overlayPath_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (button("add overlay") || entered) {
        // Loaded before the next frame; one that does not load is said as a volume is.
        if (addOverlay(f, overlayPath_))
            change = true;
        else if (f.overlays.size() >= static_cast<std::size_t>(core::kMaxOverlays))
            error_ = "add overlay: a frame draws at most " + std::to_string(core::kMaxOverlays) + " overlays";
        else
            error_ = "add overlay: type the overlay's volume file first";
    }
    return change;
}

bool Viewer::panelOverlay(std::size_t i, std::function<bool()>& reorder)
{
    FrameOptions& f = state_.frame;
    renderer::OverlaySettings& o = f.scene.overlays[i];
    renderer::SceneCache& cache = loaded_->data->overlay(i);
    ImGui::TextWrapped("%zu. %s", i + 2, f.overlays[i].c_str());
    bool change = false;

    const ImGuiStyle& style = ImGui::GetStyle();
    measureRow(checkboxWidth("visible") + buttonWidth("up") + buttonWidth("down") + buttonWidth("remove") + 3.0f * style.ItemSpacing.x);
    bool visible = o.visible;
    if (ImGui::Checkbox("visible", &visible))
        change |= setOverlayVisible(f, i, visible);
    ImGui::SameLine();
    if (ImGui::Button("up"))
        reorder = [this, i] { return moveOverlayUp(state_.frame, i); };
    ImGui::SameLine();
    if (ImGui::Button("down"))
        reorder = [this, i] { return moveOverlayDown(state_.frame, i); };
    ImGui::SameLine();
    if (ImGui::Button("remove"))
        reorder = [this, i] { return removeOverlay(state_.frame, i); };

    // The operator's names are --overlay-op's; the lever sets the last overlay's, so it is read
    // into a list that ends at overlay i.
    const levers::Lever& opLever = levers::lever(Command::View, "--overlay-op");
    const std::string op = opLever.itemTexts(state_).at(i).value_or(opLever.declaration().defaultText);
    measureLabel("operator", 0.0f);
    if (ImGui::BeginCombo("operator", op.c_str())) {
        for (const std::string& name : opLever.choicesFor(Command::View))
            if (ImGui::Selectable(name.c_str(), name == op)) {
                ViewState upTo = state_;
                upTo.frame.overlays.resize(i + 1);
                upTo.frame.scene.overlays.resize(i + 1);
                opLever.parse(Command::View, "--overlay-op", name)(upTo);
                change |= setOverlayOperator(f, i, upTo.frame.scene.overlays[i].op);
            }
        ImGui::EndCombo();
    }

    // Its window over its own values (as the scene builder takes it where none is given).
    const core::IntensityWindow range = cache.dataRange();
    const std::optional<core::IntensityWindow>& own = o.transferFunction.dataWindow();
    if (own && !o.window) {
        ImGui::TextWrapped("window: its transfer function's (data units)");
    } else {
        core::IntensityWindow window = o.window.value_or(cache.defaultWindow());
        if (windowSliders(window, range)) {
            o.window = window;
            change = true;
        }
    }
    const core::IntensityWindow window = o.window.value_or(own.value_or(cache.defaultWindow()));
    if (o.op == core::OverlayOperator::Mask) {
        float threshold = static_cast<float>(o.threshold.value_or(window.centre));
        measureLabel("threshold", 0.0f);
        if (ImGui::SliderFloat("threshold", &threshold, static_cast<float>(range.lower()), static_cast<float>(range.upper()))) {
            o.threshold = threshold;
            change = true;
        }
        ImGui::TextWrapped("(mask: its own colours are not drawn)");
        return change;
    }
    if (o.op == core::OverlayOperator::Sum) {
        const levers::Slider& s = sliderOf("--overlay-weight");
        float weight = static_cast<float>(o.weight);
        measureLabel(s.label, 0.0f);
        if (ImGui::SliderFloat(s.label, &weight, static_cast<float>(s.lo), static_cast<float>(s.hi))) {
            o.weight = weight;
            change = true;
        }
    }

    static const auto presets = core::TransferFunction::presetNames();
    const std::string& tfName = o.transferFunction.name();
    measureLabel("preset", 0.0f);
    if (ImGui::BeginCombo("preset", tfName.c_str())) {
        for (const auto& name : presets)
            if (ImGui::Selectable(name.c_str(), name == tfName)) {
                o.transferFunction = core::TransferFunction::preset(name);
                if (o.transferFunction.dataWindow())
                    o.window.reset();  // it brings its own (both at once are refused)
                overlayEditor(i).reset();
                change = true;
            }
        ImGui::EndCombo();
    }
    transferCanvas(o.transferFunction, window, loaded_->overlayHistograms[i], overlayEditor(i),
                   [this, i](const PointEdit& edit) { return editOverlayTransferFunction(i, edit); });
    return change;
}

bool Viewer::panelTransferFunction2D()
{
    FrameOptions& f = state_.frame;
    measureRow(ImGui::GetTreeNodeToLabelSpacing() + textWidth("2D transfer function"));
    const bool used = f.scene.transferFunction2D || f.scene.gradientOpacity;
    if (!ImGui::CollapsingHeader("2D transfer function", used ? ImGuiTreeNodeFlags_DefaultOpen : 0))
        return false;
    bool on = f.scene.transferFunction2D.has_value();
    if (checkbox("by gradient magnitude (2D)", &on))
        useTransferFunction2D(on);  // says changed() itself
    bool change = checkbox("gradient opacity (Levoy)", &f.scene.gradientOpacity);
    // The scene builder refuses the rest (said as the frame's refusal); this says why beforehand.
    if ((f.scene.transferFunction2D || f.scene.gradientOpacity) &&
        (f.scene.compositing != core::Compositing::Dvr || preintegrationApplies(f)))
        ImGui::TextWrapped("(drawn in DVR with post-classification only)");
    if (f.scene.transferFunction2D)
        boxCanvas();
    return change;
}

}  // namespace cornrow::app::viewer
