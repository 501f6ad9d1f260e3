#include "slicer/slice_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace cornrow::slicer {

int chooseStackAxis(const glm::dvec3& d)
{
    const glm::dvec3 a = glm::abs(d);
    constexpr double kTie = 1e-9;
    // Preference order on ties: z, x, y.
    int best = 2;
    for (int axis : {0, 1})
        if (a[axis] > a[best] + kTie)
            best = axis;
    return best;
}

std::vector<double> centredOffsets(double centre, double spacing, int count)
{
    std::vector<double> offsets(static_cast<std::size_t>(std::max(count, 0)));
    for (int k = 0; k < count; ++k)
        offsets[static_cast<std::size_t>(k)] = centre + (k - 0.5 * (count - 1)) * spacing;
    return offsets;
}

std::vector<Polygon> entryFaces(const core::Box& box, bool ortho, const glm::dvec3& eyeOrForward, const core::Box& cut)
{
    std::vector<Polygon> faces;
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
            const double at = side ? box.max[axis] : box.min[axis];
            const bool entry = ortho ? (side ? eyeOrForward[axis] < 0.0 : eyeOrForward[axis] > 0.0)
                                     : (side ? eyeOrForward[axis] > at : eyeOrForward[axis] < at);
            if (!entry || at < cut.min[axis] || at > cut.max[axis])
                continue;
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            const double u0 = std::max(box.min[u], cut.min[u]), u1 = std::min(box.max[u], cut.max[u]);
            const double v0 = std::max(box.min[v], cut.min[v]), v1 = std::min(box.max[v], cut.max[v]);
            if (!(u1 > u0 && v1 > v0))
                continue;
            Polygon face{glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0)};
            const double us[] = {u0, u1, u1, u0}, vs[] = {v0, v0, v1, v1};
            for (int k = 0; k < 4; ++k) {
                face[static_cast<std::size_t>(k)][axis] = at;
                face[static_cast<std::size_t>(k)][u] = us[k];
                face[static_cast<std::size_t>(k)][v] = vs[k];
            }
            faces.push_back(face);
        }
    return faces;
}

double extentAlong(const core::Box& box, const glm::dvec3& direction)
{
    return glm::dot(glm::abs(direction), box.size());
}

Polygon intersectPlaneWithBox(const core::Box& box, const glm::dvec3& normal, double offset)
{
    std::array<glm::dvec3, 8> corners;
    for (int i = 0; i < 8; ++i)
        corners[static_cast<std::size_t>(i)] = {i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y,
                                                i & 4 ? box.max.z : box.min.z};
    std::array<glm::dvec3, 12> points;
    std::size_t found = 0;
    // The 12 edges join corners that differ in one bit.
    for (int i = 0; i < 8; ++i)
        for (int bit : {1, 2, 4}) {
            const int j = i | bit;
            if (j == i)
                continue;
            const glm::dvec3 a = corners[static_cast<std::size_t>(i)], b = corners[static_cast<std::size_t>(j)];
            const double da = glm::dot(a, normal) - offset, db = glm::dot(b, normal) - offset;
            if ((da < 0.0) == (db < 0.0) && da != 0.0 && db != 0.0)
                continue;
            if (da == db)
                continue;  // the edge lies in the plane: its ends come from the other edges
            points[found++] = a + (b - a) * (da / (da - db));
        }
    // A plane through a corner meets several edges there: keep one point per place.
    const double tolerance = 1e-9 * std::max(glm::length(box.size()), 1e-30);
    Polygon unique;
    for (std::size_t k = 0; k < found; ++k)
        if (const glm::dvec3& p = points[k];
            unique.size() < Polygon::kCapacity &&
            std::none_of(unique.begin(), unique.end(), [&](const glm::dvec3& q) { return glm::length(p - q) <= tolerance; }))
            unique.push_back(p);
    if (unique.size() < 3)
        return {};
    glm::dvec3 centre(0.0);
    for (const auto& p : unique)
        centre += p;
    centre /= static_cast<double>(unique.size());
    // Order by angle about the normal, in a basis of the plane.
    const glm::dvec3 helper = std::abs(normal.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 u = glm::normalize(glm::cross(normal, helper));
    const glm::dvec3 v = glm::cross(normal, u);
    // At most six: an insertion sort on the angles, each computed once.
    std::array<double, Polygon::kCapacity> angle{};
    for (std::size_t k = 0; k < unique.size(); ++k)
        angle[k] = std::atan2(glm::dot(unique[k] - centre, v), glm::dot(unique[k] - centre, u));
    for (std::size_t k = 1; k < unique.size(); ++k)
        for (std::size_t m = k; m > 0 && angle[m] < angle[m - 1]; --m) {
            std::swap(angle[m], angle[m - 1]);
            std::swap(unique[m], unique[m - 1]);
        }
    return unique;
}

std::vector<Polygon> visibleFaces(const core::VisibleGrid& grid, bool ortho, const glm::dvec3& eyeOrForward, bool towards)
{
    const glm::ivec3 n(static_cast<int>(grid.planes[0].size()) - 1, static_cast<int>(grid.planes[1].size()) - 1,
                       static_cast<int>(grid.planes[2].size()) - 1);
    std::vector<Polygon> faces;
    if (grid.cells.empty())
        return faces;
    std::vector<bool> visible(static_cast<std::size_t>(n.x) * n.y * n.z, false);
    const auto index = [&](glm::ivec3 c) { return (static_cast<std::size_t>(c.z) * n.y + c.y) * n.x + c.x; };
    for (const glm::ivec3& c : grid.cells)
        visible[index(c)] = true;
    for (const glm::ivec3& c : grid.cells)
        for (int axis = 0; axis < 3; ++axis)
            for (int side = 0; side < 2; ++side) {
                glm::ivec3 across = c;
                across[axis] += side ? 1 : -1;
                if (across[axis] >= 0 && across[axis] < n[axis] && visible[index(across)])
                    continue;
                const auto coordinate = [&](int a, int s) {
                    return grid.planes[static_cast<std::size_t>(a)][static_cast<std::size_t>(c[a] + s)];
                };
                const double at = coordinate(axis, side);
                const bool facing = ortho ? (side ? eyeOrForward[axis] < 0.0 : eyeOrForward[axis] > 0.0)
                                          : (side ? eyeOrForward[axis] > at : eyeOrForward[axis] < at);
                if (facing != towards)
                    continue;
                const int u = (axis + 1) % 3, v = (axis + 2) % 3;
                Polygon face;
                for (const auto& [su, sv] : {std::pair{0, 0}, std::pair{1, 0}, std::pair{1, 1}, std::pair{0, 1}}) {
                    glm::dvec3 p(0.0);
                    p[axis] = at;
                    p[u] = coordinate(u, su);
                    p[v] = coordinate(v, sv);
                    face.push_back(p);
                }
                faces.push_back(face);
            }
    return faces;
}

std::vector<glm::vec3> triangulate(const std::vector<Polygon>& polygons)
{
    std::vector<glm::vec3> vertices;
    for (const Polygon& p : polygons)
        for (std::size_t i = 1; i + 1 < p.size(); ++i) {
            vertices.emplace_back(p[0]);
            vertices.emplace_back(p[i]);
            vertices.emplace_back(p[i + 1]);
        }
    return vertices;
}

}  // namespace cornrow::slicer
