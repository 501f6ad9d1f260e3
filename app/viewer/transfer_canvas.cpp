// cornrow-view's transfer-function canvas (app/viewer/viewer.h): the histogram under the window,
// the opacity curve and its points, the colour bar; clicks and drags go to the GL-free editor
// (transfer_editor.h).

#include "app/viewer/viewer.h"

#include "app/viewer/viewer_internal.h"

#include <imgui.h>

#include <algorithm>

namespace cornrow::app::viewer {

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

}  // namespace cornrow::app::viewer
