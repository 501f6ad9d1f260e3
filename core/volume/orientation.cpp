#include "core/volume/orientation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace cornrow::core {

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

// +x, -x, +y, -y, +z, -z.
constexpr std::array<char, 6> kLetters{'R', 'L', 'A', 'P', 'S', 'I'};

char letterOf(int axis, double component) { return kLetters[static_cast<std::size_t>(2 * axis + (component < 0.0 ? 1 : 0))]; }

int largestAxis(const glm::dvec3& v)
{
    const glm::dvec3 a = glm::abs(v);
    return a.x >= a.y && a.x >= a.z ? 0 : a.y >= a.z ? 1 : 2;
}

glm::dvec3 unitAxis(int axis, double sign)
{
    glm::dvec3 e(0.0);
    e[axis] = sign < 0.0 ? -1.0 : 1.0;
    return e;
}

}  // namespace

BoxAxes boxAxesOf(const glm::dmat4& indexToWorld)
{
    glm::dmat3 directions(indexToWorld);
    for (int c = 0; c < 3; ++c) {
        const double length = glm::length(directions[c]);
        if (!(length > 0.0) || !std::isfinite(length))
            return {};
        directions[c] /= length;
    }
    if (!(std::abs(glm::determinant(directions)) > 1e-9))
        return {};
    // The orthonormal polar factor by Newton's iteration Q <- (Q + Q^-T) / 2 (Higham 1986), which
    // converges quadratically and keeps the sign of the determinant.
    glm::dmat3 q = directions;
    for (int i = 0; i < 50; ++i) {
        const glm::dmat3 next = 0.5 * (q + glm::transpose(glm::inverse(q)));
        double change = 0.0;
        for (int c = 0; c < 3; ++c)
            change = std::max(change, glm::length(next[c] - q[c]));
        q = next;
        if (change < 1e-15)
            break;
    }
    BoxAxes box;
    box.axes = q;
    for (int c = 0; c < 3; ++c)
        box.shearDegrees = std::max(box.shearDegrees, std::acos(std::clamp(glm::dot(q[c], directions[c]), -1.0, 1.0)) * kDegrees);
    return box;
}

std::string axisCodes(const glm::dmat3& axes)
{
    std::string codes;
    for (int c = 0; c < 3; ++c) {
        const int axis = largestAxis(axes[c]);
        codes += letterOf(axis, axes[c][axis]);
    }
    return codes;
}

std::string directionLetters(const glm::dvec3& d)
{
    const double length = glm::length(d);
    if (!(length > 0.0))
        return {};
    std::array<int, 3> order{0, 1, 2};
    std::sort(order.begin(), order.end(), [&](int a, int b) { return std::abs(d[a]) > std::abs(d[b]); });
    std::string letters(1, letterOf(order[0], d[order[0]]));
    if (std::abs(d[order[1]]) >= std::sin(22.5 / kDegrees) * length)
        letters += letterOf(order[1], d[order[1]]);
    return letters;
}

EdgeLabels edgeLabels(const glm::dvec3& worldRight, const glm::dvec3& worldUp)
{
    return {directionLetters(-worldRight), directionLetters(worldRight), directionLetters(worldUp), directionLetters(-worldUp)};
}

const char* toString(View view)
{
    switch (view) {
    case View::Anterior: return "anterior";
    case View::Posterior: return "posterior";
    case View::Left: return "left";
    case View::Right: return "right";
    case View::Superior: return "superior";
    case View::Inferior: return "inferior";
    }
    return "?";
}

glm::dmat3 viewFrame(View view)
{
    // Columns: the image's right, its up, and the direction from the centre to the eye.
    const glm::dvec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
    switch (view) {
    case View::Anterior: return {-x, z, y};   // facing the subject: their right on the image's left
    case View::Posterior: return {x, z, -y};
    case View::Left: return {-y, z, -x};      // the subject's left side, the face towards the left
    case View::Right: return {y, z, x};
    case View::Superior: return {x, y, z};    // from above, anterior up, the subject's right on the right
    case View::Inferior: return {-x, y, -z};  // from the feet, anterior up
    }
    return glm::dmat3(1.0);
}

const char* toString(SlicePlane plane)
{
    switch (plane) {
    case SlicePlane::Sagittal: return "sagittal";
    case SlicePlane::Coronal: return "coronal";
    case SlicePlane::Axial: return "axial";
    }
    return "?";
}

SliceFrame sliceFrame(const glm::dmat3& boxAxes, glm::dvec3 extent, SlicePlane plane, double position, Convention convention)
{
    const double lateral = convention == Convention::Radiological ? -1.0 : 1.0;  // the image's right: L or R
    glm::dvec3 right(0.0), up(0.0);
    switch (plane) {
    case SlicePlane::Axial: right = {lateral, 0, 0}; up = {0, 1, 0}; break;
    case SlicePlane::Coronal: right = {lateral, 0, 0}; up = {0, 0, 1}; break;
    case SlicePlane::Sagittal: right = {0, -1, 0}; up = {0, 0, 1}; break;  // anterior on the left
    }
    const glm::dvec3 normal = unitAxis(static_cast<int>(plane), 1.0);
    // Each world direction in box coordinates, then the box axis nearest to it: the normal's
    // first, then the image's right among the other two, and up the one left.
    const glm::dmat3 toBox = glm::transpose(boxAxes);
    const glm::dvec3 normalInBox = toBox * normal, rightInBox = toBox * right, upInBox = toBox * up;
    const int normalAxis = largestAxis(normalInBox);
    const int a = (normalAxis + 1) % 3, b = (normalAxis + 2) % 3;
    const int rightAxis = std::abs(rightInBox[a]) >= std::abs(rightInBox[b]) ? a : b;
    const int upAxis = 3 - normalAxis - rightAxis;

    SliceFrame f;
    const double normalSign = normalInBox[normalAxis] < 0.0 ? -1.0 : 1.0;
    const double rightSign = rightInBox[rightAxis] < 0.0 ? -1.0 : 1.0;
    const double upSign = upInBox[upAxis] < 0.0 ? -1.0 : 1.0;
    const double p = std::clamp(position, 0.0, 1.0);
    f.origin[normalAxis] = normalSign > 0.0 ? p : 1.0 - p;
    f.origin[rightAxis] = rightSign > 0.0 ? 0.0 : 1.0;
    f.origin[upAxis] = upSign > 0.0 ? 0.0 : 1.0;
    f.u = unitAxis(rightAxis, rightSign);
    f.v = unitAxis(upAxis, upSign);
    f.size = {extent[rightAxis], extent[upAxis]};
    f.worldRight = boxAxes * f.u;
    f.worldUp = boxAxes * f.v;
    return f;
}

}  // namespace cornrow::core
