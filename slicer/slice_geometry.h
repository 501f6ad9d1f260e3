#pragma once
// Slice geometry, GL-free (after Tuvok/ImageVis3D: geometry apart from drawing). Which stack an
// axis-aligned slicer uses, where the planes lie, and the polygon where each plane cuts the proxy
// box (a rectangle for axis-aligned planes, 3 to 6 vertices for view-aligned ones), in the order
// in which they must be composited: front to back.

#include "core/box.h"

#include <glm/glm.hpp>

#include <vector>

namespace cornrow::slicer {

using Polygon = std::vector<glm::dvec3>;  // convex, vertices in order around it

// The axis whose component of `viewDirection` is largest in magnitude. Exactly at 45 degrees the
// tie goes to z, then x, then y, by a margin of 1e-9 so that rounding cannot flip the choice.
int chooseStackAxis(const glm::dvec3& viewDirection);

// Plane offsets along a unit normal: `count` planes spaced `spacing` apart, centred on `centre`
// (the offset of the box centre), ascending.
std::vector<double> centredOffsets(double centre, double spacing, int count);

// The convex polygon where the plane dot(x, normal) = offset cuts the box; empty if it misses
// or only touches an edge or corner. Vertices are in counter-clockwise order about `normal`.
Polygon intersectPlaneWithBox(const core::Box& box, const glm::dvec3& normal, double offset);

// The faces of `box` through which rays from the camera enter it (those facing the eye in
// perspective; those facing against the viewing direction in ortho), each cut to `cut`, as
// rectangles. None for an eye inside the box.
std::vector<Polygon> entryFaces(const core::Box& box, bool ortho, const glm::dvec3& eyeOrForward, const core::Box& cut);

// Extent of the box along a unit direction (the length a view-aligned stack has to cover).
double extentAlong(const core::Box& box, const glm::dvec3& direction);

// Triangles (a fan per polygon) in the polygons' order, as a flat list of vertices.
std::vector<glm::vec3> triangulate(const std::vector<Polygon>& polygons);

}  // namespace cornrow::slicer
