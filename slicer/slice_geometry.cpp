#include "slicer/slice_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>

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
            Polygon face(4, glm::dvec3(0.0));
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
    Polygon points;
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
            points.push_back(a + (b - a) * (da / (da - db)));
        }
    // A plane through a corner meets several edges there: keep one point per place.
    const double tolerance = 1e-9 * std::max(glm::length(box.size()), 1e-30);
    Polygon unique;
    for (const auto& p : points)
        if (std::none_of(unique.begin(), unique.end(), [&](const glm::dvec3& q) { return glm::length(p - q) <= tolerance; }))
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
    std::sort(unique.begin(), unique.end(), [&](const glm::dvec3& a, const glm::dvec3& b) {
        return std::atan2(glm::dot(a - centre, v), glm::dot(a - centre, u)) <
               std::atan2(glm::dot(b - centre, v), glm::dot(b - centre, u));
    });
    return unique;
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
