#include "core/scene/label_layer.h"

#include "core/error.h"
#include "core/parallel.h"

#include <fnmatch.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <functional>

namespace cornrow::core {

namespace {

std::vector<std::string> items(const std::string& list)
{
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t comma = std::min(list.find(',', start), list.size());
        std::string item = list.substr(start, comma - start);
        item.erase(0, item.find_first_not_of(' '));
        item.erase(item.find_last_not_of(' ') + 1);
        if (!item.empty())
            out.push_back(item);
        start = comma + 1;
    }
    return out;
}

bool wholeNumber(const std::string& text)
{
    return !text.empty() && text.size() <= 6 && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// Calls `apply` for each label of `table` that `item` names: an id, a name or a shell pattern
// (names compare as fnmatch does, case-sensitively, as atlases spell them).
void forEachNamed(const LabelTable& table, const std::string& item,
                  const std::function<void(const Label&)>& apply)
{
    if (item == "*" || item == "all") {
        for (const Label& l : table.labels())
            apply(l);
        return;
    }
    if (wholeNumber(item)) {
        const Label* l = table.find(std::stoi(item));
        if (!l)
            throw InputError("label " + item + " is not in the table (" + table.source() + ")");
        apply(*l);
        return;
    }
    bool matched = false;
    for (const Label& l : table.labels())
        if (fnmatch(item.c_str(), l.name.c_str(), 0) == 0) {
            apply(l);
            matched = true;
        }
    if (!matched)
        throw InputError("no label of " + table.source() + " is named '" + item + "'");
}

}  // namespace

std::vector<bool> selectLabels(const LabelTable& table, const std::string& list)
{
    std::vector<bool> shown(static_cast<std::size_t>(table.maxId()) + 1);
    const std::vector<std::string> all = items(list);
    if (all.empty())
        throw InputError("expected ids, names or patterns, got '" + list + "'");
    for (const std::string& item : all) {
        const bool hide = item[0] == '!';
        forEachNamed(table, hide ? item.substr(1) : item, [&](const Label& l) { shown[l.id] = !hide; });
    }
    return shown;
}

std::vector<double> labelOpacities(const LabelTable& table, const std::string& list)
{
    std::vector<double> opacity(static_cast<std::size_t>(table.maxId()) + 1);
    for (const Label& l : table.labels())
        opacity[l.id] = l.opacity;
    for (const std::string& item : items(list)) {
        const std::size_t equals = item.rfind('=');
        char* end = nullptr;
        const std::string value = equals == std::string::npos ? "" : item.substr(equals + 1);
        const double a = value.empty() ? NAN : std::strtod(value.c_str(), &end);
        if (equals == std::string::npos || equals == 0 || !end || *end != '\0' || !(a >= 0.0 && a <= 1.0))
            throw InputError("expected NAME=A with an opacity A in [0, 1], got '" + item + "'");
        forEachNamed(table, item.substr(0, equals), [&](const Label& l) { opacity[l.id] = a; });
    }
    return opacity;
}

LabelSurface makeLabelSurface(const LabelMap& map, const std::vector<bool>& shown)
{
    const glm::ivec3 n = map.dims();
    const auto isShown = [&](int id) { return id > 0 && id < static_cast<int>(shown.size()) && shown[id]; };
    static std::atomic<std::uint64_t> made{0};
    LabelSurface s;
    s.generation = ++made;
    s.inside.resize(map.ids().size());
    s.nearestShown.resize(map.ids().size());
    parallelFor(0, n.z, [&](int z) {
        for (int y = 0; y < n.y; ++y)
            for (int x = 0; x < n.x; ++x) {
                const std::size_t i = map.index(x, y, z);
                const int id = map.ids()[i];
                if (isShown(id)) {
                    s.nearestShown[i] = static_cast<std::uint16_t>(id);
                    continue;
                }
                // The first shown neighbour, faces before edges before corners: the nearest.
                int best = 0, bestDistance = 4;
                for (int dz = -1; dz <= 1; ++dz)
                    for (int dy = -1; dy <= 1; ++dy)
                        for (int dx = -1; dx <= 1; ++dx) {
                            const int d = std::abs(dx) + std::abs(dy) + std::abs(dz);
                            const int u = x + dx, v = y + dy, w = z + dz;
                            if (d == 0 || d >= bestDistance || u < 0 || v < 0 || w < 0 || u >= n.x || v >= n.y || w >= n.z)
                                continue;
                            const int other = map.at(u, v, w);
                            if (isShown(other)) {
                                best = other;
                                bestDistance = d;
                            }
                        }
                s.nearestShown[i] = static_cast<std::uint16_t>(best);
            }
    });
    // The indicator, smoothed by [1 2 1] / 4 twice along each axis ([1 4 6 4 1] / 16), clamped at
    // the edges as the texture is.
    std::vector<float> field(map.ids().size()), pass(field.size());
    for (std::size_t i = 0; i < field.size(); ++i)
        field[i] = isShown(map.ids()[i]) ? 1.0f : 0.0f;
    const std::array<glm::ivec3, 6> axes{glm::ivec3(1, 0, 0), glm::ivec3(0, 1, 0), glm::ivec3(0, 0, 1),
                                         glm::ivec3(1, 0, 0), glm::ivec3(0, 1, 0), glm::ivec3(0, 0, 1)};
    for (const glm::ivec3& e : axes) {
        parallelFor(0, n.z, [&](int z) {
            for (int y = 0; y < n.y; ++y)
                for (int x = 0; x < n.x; ++x) {
                    const glm::ivec3 p(x, y, z);
                    const glm::ivec3 lo = glm::max(p - e, glm::ivec3(0)), hi = glm::min(p + e, n - 1);
                    pass[map.index(x, y, z)] = 0.25f * field[map.index(lo.x, lo.y, lo.z)] + 0.5f * field[map.index(x, y, z)] +
                                               0.25f * field[map.index(hi.x, hi.y, hi.z)];
                }
        });
        field.swap(pass);
    }
    for (std::size_t i = 0; i < field.size(); ++i) {
        const bool in = isShown(map.ids()[i]);
        // Only a voxel the smoothing would put on the wrong side is held: elsewhere the smooth field.
        const double f = field[i];
        const double v = in ? (f > 0.5 ? f : kInsideAtLeast) : (f < 0.5 ? f : 1.0 - kInsideAtLeast);
        s.inside[i] = static_cast<std::uint8_t>(std::lround(v * 255.0));
    }
    return s;
}

namespace {

glm::ivec3 nearestVoxel(const glm::dvec3& q, glm::ivec3 dims)
{
    glm::ivec3 v;
    for (int a = 0; a < 3; ++a)
        v[a] = std::clamp(static_cast<int>(std::floor(q[a] * dims[a])), 0, dims[a] - 1);
    return v;
}

}  // namespace

int LabelLayer::idAt(const glm::dvec3& p) const
{
    const glm::ivec3 v = nearestVoxel(labelCoordinate(p), map->dims());
    const std::size_t i = map->index(v.x, v.y, v.z);
    return style == LabelStyle::Surface ? surface->nearestShown[i] : map->ids()[i];
}

double LabelLayer::indicatorAt(const glm::dvec3& p) const
{
    const glm::ivec3 n = map->dims();
    const glm::dvec3 q = labelCoordinate(p);
    glm::ivec3 i0, i1;
    glm::dvec3 f;
    for (int a = 0; a < 3; ++a) {
        const double u = std::clamp(q[a] * n[a] - 0.5, 0.0, static_cast<double>(n[a] - 1));
        i0[a] = static_cast<int>(std::floor(u));
        i1[a] = std::min(i0[a] + 1, n[a] - 1);
        f[a] = u - i0[a];
    }
    const auto at = [&](int x, int y, int z) { return surface->inside[map->index(x, y, z)] / 255.0; };
    const auto lerp = [](double a, double b, double t) { return a + (b - a) * t; };
    const double y0 = lerp(lerp(at(i0.x, i0.y, i0.z), at(i1.x, i0.y, i0.z), f.x), lerp(at(i0.x, i1.y, i0.z), at(i1.x, i1.y, i0.z), f.x), f.y);
    const double y1 = lerp(lerp(at(i0.x, i0.y, i1.z), at(i1.x, i0.y, i1.z), f.x), lerp(at(i0.x, i1.y, i1.z), at(i1.x, i1.y, i1.z), f.x), f.y);
    return lerp(y0, y1, f.z);
}

glm::dvec3 LabelLayer::indicatorGradient(const glm::dvec3& p) const
{
    glm::dvec3 g;
    for (int a = 0; a < 3; ++a) {
        glm::dvec3 h(0.0);
        h[a] = gradientDelta[a];
        g[a] = (indicatorAt(p + h) - indicatorAt(p - h)) / (2.0 * gradientDistance);
    }
    return g;
}

glm::dmat4 boxToGrid(const Volume& intensity, glm::ivec3 dims, const glm::dmat4& indexToWorld)
{
    // p -> intensity voxel index (p n - 1/2) -> world -> the grid's voxel index -> its (j + 1/2) / m.
    const glm::dvec3 n(intensity.dims()), m(dims);
    glm::dmat4 toIndex(1.0);
    for (int a = 0; a < 3; ++a) {
        toIndex[a][a] = n[a];
        toIndex[3][a] = -0.5;
    }
    glm::dmat4 toBox(1.0);
    for (int a = 0; a < 3; ++a) {
        toBox[a][a] = 1.0 / m[a];
        toBox[3][a] = 0.5 / m[a];
    }
    return toBox * glm::inverse(indexToWorld) * intensity.indexToWorld() * toIndex;
}

glm::dmat4 boxToLabel(const Volume& intensity, const LabelMap& map)
{
    return boxToGrid(intensity, map.dims(), map.indexToWorld());
}

}  // namespace cornrow::core
