#pragma once
// Patient orientation, GL-free: where a volume's box lies in world (RAS millimetre) space, the six
// named views, the letters (R/L, A/P, S/I) at an image's edges, and the planes of the 2D slice
// view in radiological or neurological convention. World space is NIfTI's: +x the subject's
// right, +y anterior, +z superior. The renderers draw the box centred at the origin along its own
// axes; the camera (camera.h) is placed in world space and expressed in the box's, so every mode
// and the reference draw in world coordinates without knowing it.
//
// Leaves out: shear. A sheared sform is drawn with the nearest rotation (its polar factor);
// `cornrow info` says how far the file's axes are from that.

#include <glm/glm.hpp>

#include <array>
#include <string>

namespace cornrow::core {

// The box's axes in world space: column i is the unit world direction of voxel axis i. Always
// orthonormal; its determinant is -1 for a mirrored storage order (LAS, say).
struct BoxAxes {
    glm::dmat3 axes{1.0};
    double shearDegrees = 0.0;  // largest angle between the file's axes and `axes`
};

// From an index-to-world matrix (columns scaled by the spacing, as NIfTI's sform): the columns'
// directions made orthonormal (the nearest rotation, by polar decomposition).
BoxAxes boxAxesOf(const glm::dmat4& indexToWorld);

// The three letters of the axis codes nibabel and FreeSurfer print: the world direction each
// voxel axis points to most, e.g. "RAS", "LAS", "LPI", "ASR".
std::string axisCodes(const glm::dmat3& axes);

// The letter of a world direction's largest component, followed by the second's when that is at
// least sin(22.5 deg) of the length (oblique views read "RA", "SL"...). Empty for a zero vector.
std::string directionLetters(const glm::dvec3& worldDirection);

// The letters of the world directions at an image's edges, given where the image's right and up
// point in world space.
struct EdgeLabels {
    std::string left, right, top, bottom;
};
EdgeLabels edgeLabels(const glm::dvec3& worldRight, const glm::dvec3& worldUp);

// The standard views of a 3D viewer: where the camera stands, looking at the volume's centre.
enum class View { Anterior, Posterior, Left, Right, Superior, Inferior };
inline constexpr std::array kAllViews{View::Anterior, View::Posterior, View::Left, View::Right, View::Superior, View::Inferior};
const char* toString(View view);

// The view's frame in world space: columns right, up and towards the eye (right-handed). Azimuth
// and elevation rotate from it as they rotate from the superior view, whose frame is the identity.
glm::dmat3 viewFrame(View view);

// How the 2D slice view puts the subject's right: radiological on the image's left (as if facing
// the subject, or looking up from the feet), neurological on the image's right. Sagittal slices
// show anterior on the left in both.
enum class Convention { Radiological, Neurological };

// The world axis a slice is perpendicular to: sagittal x, coronal y, axial z.
enum class SlicePlane { Sagittal = 0, Coronal = 1, Axial = 2 };
const char* toString(SlicePlane plane);

// One slice image's mapping into the volume: texture coordinate = origin + u * uv.x + v * uv.y for
// image uv in [0,1]^2 (x right, y up). The plane is perpendicular to the box axis nearest to the
// world axis (exact for volumes stored along world axes in any order or direction); `size` is its
// physical size in mm, across and up the image.
struct SliceFrame {
    glm::dvec3 origin{0.0}, u{0.0}, v{0.0};
    glm::dvec2 size{0.0};
    glm::dvec3 worldRight{0.0}, worldUp{0.0};  // for the edge letters
};

// `position` in [0,1] runs along the world axis's positive direction (left to right, posterior
// to anterior, inferior to superior).
SliceFrame sliceFrame(const glm::dmat3& boxAxes, glm::dvec3 extent, SlicePlane plane, double position,
                      Convention convention);

}  // namespace cornrow::core
