#include "core/bricks/brick_order.h"

#include <algorithm>
#include <cstdlib>

namespace cornrow::core {

std::vector<glm::ivec3> visibilityOrder(const std::array<std::vector<double>, 3>& planes, bool ortho,
                                        const glm::dvec3& eyeOrForward)
{
    glm::ivec3 n(0);
    for (int a = 0; a < 3; ++a)
        n[a] = std::max(static_cast<int>(planes[static_cast<std::size_t>(a)].size()) - 1, 0);
    // Per axis, a cell's index distance from the eye's cell: in perspective from the cell holding
    // the eye (-1 or n outside the grid); in ortho from the side the rays come in by (0 along an
    // axis the rays run across without crossing a face).
    const auto distance = [&](int a, int i) {
        if (ortho)
            return eyeOrForward[a] > 0.0 ? i : eyeOrForward[a] < 0.0 ? n[a] - 1 - i : 0;
        const auto& p = planes[static_cast<std::size_t>(a)];
        const int eye = static_cast<int>(std::upper_bound(p.begin(), p.end(), eyeOrForward[a]) - p.begin()) - 1;
        return std::abs(i - eye);
    };
    std::vector<std::pair<int, glm::ivec3>> cells;
    cells.reserve(static_cast<std::size_t>(n.x) * n.y * n.z);
    for (int z = 0; z < n.z; ++z)
        for (int y = 0; y < n.y; ++y)
            for (int x = 0; x < n.x; ++x)
                cells.emplace_back(distance(0, x) + distance(1, y) + distance(2, z), glm::ivec3(x, y, z));
    std::stable_sort(cells.begin(), cells.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<glm::ivec3> order;
    order.reserve(cells.size());
    for (const auto& c : cells)
        order.push_back(c.second);
    return order;
}

std::vector<BrickPart> visibleParts(const BrickLayout& layout, const std::array<std::vector<double>, 3>& planes,
                                    const Box& clip, const std::vector<bool>* visible, bool ortho,
                                    const glm::dvec3& eyeOrForward)
{
    std::vector<BrickPart> parts;
    for (const glm::ivec3& b : visibilityOrder(planes, ortho, eyeOrForward)) {
        if (visible && !(*visible)[layout.index(b)])
            continue;
        const Box owned = BrickLayout::ownedBox(planes, b);
        const Box part{glm::max(owned.min, clip.min), glm::min(owned.max, clip.max)};
        if (!part.empty())
            parts.push_back({b, part});
    }
    return parts;
}

}  // namespace cornrow::core
