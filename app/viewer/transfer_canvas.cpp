// cornrow-view's transfer-function canvases (app/viewer/viewer.h). The 1D one, the intensity's and
// each overlay's: the histogram under the window, the opacity curve and its points, the colour
// bar; clicks and drags go to the GL-free editor (transfer_editor.h). The 2D one: the histogram of
// value against gradient magnitude in grey, the boxes in their colours with their corners; clicks
// and drags go to the box editor (box_editor.h).

#include "app/viewer/viewer.h"

#include "app/viewer/viewer_internal.h"

#include <imgui.h>

#include <algorithm>

namespace cornrow::app::viewer {

void Viewer::transferCanvas(const core::TransferFunction& tf, const core::IntensityWindow& window, const ValueHistogram& histogram,
                            TransferEditor& editor, const std::function<bool(const PointEdit&)>& edit)
{
    const ImGuiStyle& style = ImGui::GetStyle();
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
        edit([&](TransferEditor& e, auto& points) { return e.press(points, mouse, radius); });
    else if (ImGui::IsItemActive() && editor.dragging() && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f))
        edit([&](TransferEditor& e, auto& points) { return e.drag(points, mouse); });
    if (editor.dragging() && !ImGui::IsMouseDown(ImGuiMouseButton_Left))
        editor.release();
    if (ImGui::IsItemClicked(ImGuiMouseButton_Right))
        edit([&](TransferEditor& e, auto& points) { return e.remove(points, mouse, radius); });

    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 end(origin.x + width, origin.y + height);
    draw->AddRectFilled(origin, end, IM_COL32(20, 20, 24, 255));
    // The histogram (log counts) of the values under the window, one bar per two pixels.
    const std::vector<float>& counts = histogram.counts;
    const double span = histogram.hi - histogram.lo;
    const int columns = std::max(static_cast<int>(width / 2.0f), 1);
    for (int c = 0; c < columns && !counts.empty(); ++c) {
        const double t = (c + 0.5) / columns;
        const double value = window.lower() + t * window.width;
        if (span > 0.0 && (value < histogram.lo || value > histogram.hi))
            continue;
        const double at = span > 0.0 ? (value - histogram.lo) / span : 0.0;
        const auto bin = std::min(static_cast<std::size_t>(at * static_cast<double>(counts.size())), counts.size() - 1);
        const float h = counts[bin] / histogram.max * height;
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
        const bool selected = editor.selected() == i;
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
    if (const auto i = editor.selected(); i && *i < points.size()) {
        float rgb[3] = {static_cast<float>(points[*i].rgba.r), static_cast<float>(points[*i].rgba.g),
                        static_cast<float>(points[*i].rgba.b)};
        measureLabel("colour", 0.0f);
        if (ImGui::ColorEdit3("colour", rgb))
            edit([&](TransferEditor& e, auto& p) { return e.setColour(p, glm::dvec3(rgb[0], rgb[1], rgb[2])); });
        ImGui::Text("point %zu: t %.3f  opacity %.3f", *i, points[*i].t, points[*i].rgba.a);
    }
}

void Viewer::boxCanvas()
{
    const ImGuiStyle& style = ImGui::GetStyle();
    const float width = std::max(ImGui::GetContentRegionAvail().x, 40.0f);
    const float height = std::min(width, 140.0f);
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("##box canvas", ImVec2(width, height), ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
    const auto toCanvas = [&](ImVec2 p) { return glm::dvec2((p.x - origin.x) / width, 1.0 - (p.y - origin.y) / height); };
    const auto toScreen = [&](double t, double g) {
        return ImVec2(origin.x + static_cast<float>(t) * width, origin.y + static_cast<float>(1.0 - g) * height);
    };
    // A corner's pick radius: 6 pixels, in canvas units of each axis.
    const glm::dvec2 radius(6.0 / width, 6.0 / height);
    const glm::dvec2 mouse = toCanvas(ImGui::GetIO().MousePos);
    if (ImGui::IsItemClicked(ImGuiMouseButton_Left))
        editTransferFunction2D([&](BoxEditor& e, auto& boxes) { return e.press(boxes, mouse, radius); });
    else if (ImGui::IsItemActive() && boxEditor_.dragging() && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f))
        editTransferFunction2D([&](BoxEditor& e, auto& boxes) { return e.drag(boxes, mouse); });
    if (boxEditor_.dragging() && !ImGui::IsMouseDown(ImGuiMouseButton_Left))
        boxEditor_.release();
    if (ImGui::IsItemClicked(ImGuiMouseButton_Right))
        editTransferFunction2D([&](BoxEditor& e, auto& boxes) { return e.remove(boxes, mouse); });

    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->AddRectFilled(origin, ImVec2(origin.x + width, origin.y + height), IM_COL32(20, 20, 24, 255));
    // The histogram, a grey rectangle a bin (the empty ones left dark).
    const Histogram2D& h = histogram2D();
    for (int g = 0; g < h.bins; ++g)
        for (int t = 0; t < h.bins; ++t)
            if (const float count = h.at(t, g); count > 0.0f) {
                const float grey = 0.15f + 0.75f * count / h.max;
                draw->AddRectFilled(toScreen(static_cast<double>(t) / h.bins, static_cast<double>(g + 1) / h.bins),
                                    toScreen(static_cast<double>(t + 1) / h.bins, static_cast<double>(g) / h.bins),
                                    colour(glm::vec3(grey)));
            }
    // The last box deleted takes the 2D function with it.
    const auto& tf = state_.frame.scene.transferFunction2D;
    if (!tf) {
        ImGui::TextWrapped("no boxes: the frame draws its 1D transfer function");
        return;
    }
    // Each box tinted by its colour, its outline where its weight is 1 dimmer (the soft edge
    // between), its corners as handles; the selected one in yellow.
    const BoxEditor::Boxes& boxes = tf->boxes();
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        const core::TransferBox& b = boxes[i];
        const bool selected = boxEditor_.selected() == i;
        const glm::vec3 c(b.rgba);
        const ImVec2 lo = toScreen(b.t.x, b.g.y), hi = toScreen(b.t.y, b.g.x);
        draw->AddRectFilled(lo, hi, colour(c, 0.15f + 0.35f * static_cast<float>(b.rgba.a)));
        const glm::dvec2 inset = 0.5 * b.soft * glm::dvec2(b.t.y - b.t.x, b.g.y - b.g.x);
        if (b.soft > 0.0)
            draw->AddRect(toScreen(b.t.x + inset.x, b.g.y - inset.y), toScreen(b.t.y - inset.x, b.g.x + inset.y), colour(c, 0.5f));
        const ImU32 outline = selected ? IM_COL32(255, 220, 0, 255) : colour(c);
        draw->AddRect(lo, hi, outline, 0.0f, 0, selected ? 2.0f : 1.0f);
        const float handle = selected ? 4.0f : 2.5f;
        for (const ImVec2 p : {lo, hi, ImVec2(lo.x, hi.y), ImVec2(hi.x, lo.y)})
            draw->AddRectFilled(ImVec2(p.x - handle, p.y - handle), ImVec2(p.x + handle, p.y + handle), outline);
    }
    ImGui::PushStyleColor(ImGuiCol_Text, style.Colors[ImGuiCol_TextDisabled]);
    if (h.empty())
        ImGui::TextWrapped("(no histogram: this volume's gradients are made brick by brick)");
    ImGui::TextWrapped("t across, gradient magnitude up. click: add a box, drag: move, its corners: resize, right-click: delete");
    ImGui::PopStyleColor();
    const auto i = boxEditor_.selected();
    if (!i || *i >= boxes.size())
        return;
    // A copy: an edit below replaces the boxes.
    const core::TransferBox b = boxes[*i];
    float rgb[3] = {static_cast<float>(b.rgba.r), static_cast<float>(b.rgba.g), static_cast<float>(b.rgba.b)};
    measureLabel("box colour", 0.0f);
    if (ImGui::ColorEdit3("box colour", rgb))
        editTransferFunction2D([&](BoxEditor& e, auto& bs) { return e.setColour(bs, glm::dvec3(rgb[0], rgb[1], rgb[2])); });
    float opacity = static_cast<float>(b.rgba.a), soft = static_cast<float>(b.soft);
    measureLabel("box opacity", 0.0f);
    if (ImGui::SliderFloat("box opacity", &opacity, 0.0f, 1.0f))
        editTransferFunction2D([&](BoxEditor& e, auto& bs) { return e.setOpacity(bs, opacity); });
    measureLabel("box softness", 0.0f);
    if (ImGui::SliderFloat("box softness", &soft, 0.0f, 1.0f))
        editTransferFunction2D([&](BoxEditor& e, auto& bs) { return e.setSoft(bs, soft); });
    ImGui::TextWrapped("box %zu: t %.3f..%.3f  g %.3f..%.3f", *i, b.t.x, b.t.y, b.g.x, b.g.y);
}

}  // namespace cornrow::app::viewer
