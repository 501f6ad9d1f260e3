// What cornrow-view draws over its panes (app/viewer/viewer.h): the orientation letters at each
// volume pane's edges, and in the split view each pane's mode and the difference's scale.

#include "app/viewer/viewer.h"

#include "app/viewer/split_view.h"
#include "app/viewer/viewer_internal.h"
#include "core/image/image_labels.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cornrow::app::viewer {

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
        const int volumePanes = state_.viewer.split ? 2 : 1;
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
            letter(letters.top, 0.5f, state_.viewer.split ? 0.08f : 0.0f);  // below the pane's own label
            letter(letters.bottom, 0.5f, 1.0f);
        }
    }
    if (!state_.viewer.split)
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

}  // namespace cornrow::app::viewer
