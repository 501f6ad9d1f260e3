#pragma once
// Where the viewer's parts go in its window, GL-free: the sidebar at the left, as wide as its
// widest label needs at every window size (the sliders narrow instead), and the picture in what
// it leaves (the whole window when the sidebar is collapsed), split into three panes for the
// split view. Window pixels, origin at the top left.

#include <glm/glm.hpp>

#include <vector>

namespace cornrow::app::viewer {

struct PixelRect {
    glm::ivec2 origin{0};  // top left
    glm::ivec2 size{0};
};

// What the sidebar holds, measured with the panel's font (ImGui::CalcTextSize and its style).
struct SidebarMetrics {
    float widestItemLabel = 0.0f;  // the labels right of a slider, combo or text field
    float widestRow = 0.0f;        // rows that are their label: checkboxes with their box, buttons, tree nodes
    float itemInnerSpacing = 4.0f;
    float windowPadding = 8.0f;
    float scrollbar = 14.0f;       // always reserved: the panel scrolls when taller than the window
};

struct SidebarSize {
    float width = 0.0f;
    float itemWidth = 0.0f;  // of sliders, combos and fields
};

// Sliders get a share of the window between kMin and kMax; the labels always get their width.
inline constexpr float kMinItemWidth = 90.0f, kMaxItemWidth = 200.0f;
SidebarSize sidebarSize(const SidebarMetrics& metrics, float windowWidth);

struct ViewLayout {
    PixelRect sidebar;             // empty when collapsed
    PixelRect picture;             // what the sidebar leaves, at least 1x1
    std::vector<PixelRect> panes;  // 1, or 3 for the split view, side by side in the picture
};

ViewLayout layoutView(glm::ivec2 window, float sidebarWidth, bool collapsed, bool split);

}  // namespace cornrow::app::viewer
