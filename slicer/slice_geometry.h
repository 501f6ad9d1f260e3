#pragma once
// Slice geometry, GL-free (after Tuvok/ImageVis3D: geometry apart from drawing). Which stack an
// axis-aligned slicer uses, where the planes lie, and the polygon where each plane cuts the proxy
// box (a rectangle for axis-aligned planes, 3 to 6 vertices for view-aligned ones), in the order
// in which they must be composited: front to back.

#include "core/box.h"
#include "core/bricks/brick_ranges.h"

#include <glm/glm.hpp>

#include <array>
#include <cstddef>
#include <initializer_list>
#include <vector>

namespace cornrow::slicer {

// A convex polygon, vertices in order around it. A plane cuts a box in at most six, so the
// vertices live inline: a plan of a hundred thousand per-brick polygons costs no allocation each.
class Polygon {
public:
    static constexpr std::size_t kCapacity = 6;

    Polygon() = default;
    Polygon(std::initializer_list<glm::dvec3> vertices)
    {
        for (const auto& v : vertices)
            push_back(v);
    }
    void push_back(const glm::dvec3& v) { vertices_.at(size_++) = v; }
    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    glm::dvec3& operator[](std::size_t i) { return vertices_[i]; }
    const glm::dvec3& operator[](std::size_t i) const { return vertices_[i]; }
    glm::dvec3* begin() { return vertices_.data(); }
    glm::dvec3* end() { return vertices_.data() + size_; }
    const glm::dvec3* begin() const { return vertices_.data(); }
    const glm::dvec3* end() const { return vertices_.data() + size_; }

private:
    std::array<glm::dvec3, kCapacity> vertices_{};
    std::size_t size_ = 0;
};

// The axis whose component of `viewDirection` is largest in magnitude. Exactly at 45 degrees the
// tie goes to z, then x, then y, by a margin of 1e-9 so that rounding cannot flip the choice.
int chooseStackAxis(const glm::dvec3& viewDirection);

// Plane offsets along a unit normal: `count` planes spaced `spacing` apart, centred on `centre`
// (the offset of the box centre), ascending.
std::vector<double> centredOffsets(double centre, double spacing, int count);

// The convex polygon where the plane dot(x, normal) = offset cuts the box; empty if it misses
// or only touches an edge or corner. Vertices are in counter-clockwise order about `normal`.
Polygon intersectPlaneWithBox(const core::Box& box, const glm::dvec3& normal, double offset);

// The faces of the visible cells of `grid` that bound the visible part (the cell across is empty
// or outside) and face the camera (`towards`; in perspective: the eye on their outer side; in
// ortho: facing against the viewing direction) or face away from it. Along every ray that meets a
// visible cell the nearest camera-facing one is where it enters the visible part, and the farthest
// facing away where it leaves it for good. All four corners lie on the grid, so neighbours meet
// without T-junctions.
std::vector<Polygon> visibleFaces(const core::VisibleGrid& grid, bool ortho, const glm::dvec3& eyeOrForward, bool towards);

// The faces of `box` through which rays from the camera enter it (those facing the eye in
// perspective; those facing against the viewing direction in ortho), each cut to `cut`, as
// rectangles. None for an eye inside the box.
std::vector<Polygon> entryFaces(const core::Box& box, bool ortho, const glm::dvec3& eyeOrForward, const core::Box& cut);

// Extent of the box along a unit direction (the length a view-aligned stack has to cover).
double extentAlong(const core::Box& box, const glm::dvec3& direction);

// Triangles (a fan per polygon) in the polygons' order, as a flat list of vertices.
std::vector<glm::vec3> triangulate(const std::vector<Polygon>& polygons);

}  // namespace cornrow::slicer
