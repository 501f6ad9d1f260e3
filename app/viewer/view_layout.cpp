// The viewer's layout (app/viewer/view_layout.h).

#include "app/viewer/view_layout.h"

#include <algorithm>
#include <cmath>

namespace cornrow::app::viewer {

SidebarSize sidebarSize(const SidebarMetrics& m, float windowWidth)
{
    const float frame = 2.0f * m.windowPadding + m.scrollbar;
    const float labelColumn = m.itemInnerSpacing + m.widestItemLabel;
    // A third of the window for the sidebar, as far as the sliders can shrink or grow to it.
    const float itemWidth = std::clamp(windowWidth / 3.0f - frame - labelColumn, kMinItemWidth, kMaxItemWidth);
    const float content = std::max(itemWidth + labelColumn, m.widestRow);
    return {std::ceil(frame + content), itemWidth};
}

ViewLayout layoutView(glm::ivec2 window, float sidebarWidth, bool collapsed, bool split)
{
    window = glm::max(window, glm::ivec2(1));
    ViewLayout layout;
    const int side = collapsed ? 0 : std::clamp(static_cast<int>(std::ceil(sidebarWidth)), 0, window.x - 1);
    layout.sidebar = {{0, 0}, {side, collapsed ? 0 : window.y}};
    layout.picture = {{side, 0}, {window.x - side, window.y}};
    const int panes = split ? 3 : 1;
    const int width = std::max(layout.picture.size.x / panes, 1);
    for (int i = 0; i < panes; ++i)
        layout.panes.push_back({{side + i * width, 0}, {width, window.y}});
    return layout;
}

}  // namespace cornrow::app::viewer
