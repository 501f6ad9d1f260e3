#pragma once
// The camera of the command-line contract, GL-free. It is placed in world (RAS) space, looking at
// the volume's centre from a named view (orientation.h), and expressed in box space: the space
// every renderer draws in, the box of size dims x spacing centred at the origin along the voxel
// axes. Azimuth rotates about the named view's up, elevation about the camera's right; from the
// superior view of a box stored along the world axes, azimuth 0 and elevation 0 put the camera
// on +z looking towards -z with +x to the right and +y up.
//
// Framing: perspective fits the box's bounding sphere at zoom 1 and moves closer with zoom (a
// large zoom puts the camera inside the volume); ortho fits the box's projection at every view,
// widened to the image's aspect so pixels stay square, and scales with zoom. At an axis view
// whose image aspect equals the box's, ortho spans the box exactly. Pan shifts the image.

#include "core/volume/orientation.h"

#include <glm/glm.hpp>

namespace cornrow::core {

enum class Projection { Perspective, Ortho };

struct CameraSettings {
    Projection projection = Projection::Perspective;
    double azimuth = 0.0;    // degrees
    double elevation = 0.0;  // degrees
    double zoom = 1.0;
    View view = View::Anterior;
    glm::dvec2 pan{0.0};  // image widths right, image heights up
    bool operator==(const CameraSettings&) const = default;
};

// Every vector and matrix here is in box space.
struct Camera {
    Projection projection = Projection::Perspective;
    glm::dvec3 eye{0.0};      // position (ortho: a point on the near side, for depth)
    glm::dvec3 forward{0.0};  // unit, towards the centre
    glm::dvec3 right{0.0}, up{0.0};  // the image's right and up
    glm::dmat4 view{1.0};        // box -> eye
    glm::dmat4 projectionMatrix{1.0};  // eye -> clip
    double nearPlane = 0.0, farPlane = 0.0;
    glm::dmat3 boxAxes{1.0};  // box -> world directions (BoxAxes::axes)

    glm::dmat4 viewProjection() const { return projectionMatrix * view; }
    // A mirrored storage order (LAS) mirrors the view matrix: triangles wind the other way.
    bool mirrored() const { return glm::determinant(boxAxes) < 0.0; }
    glm::dvec3 worldRight() const { return boxAxes * right; }
    glm::dvec3 worldUp() const { return boxAxes * up; }
};

// Vertical field of view of the perspective camera.
inline constexpr double kFieldOfViewDegrees = 30.0;

// `boxAxes`: the box's orientation in world space (boxAxesOf); the identity for a box stored along
// the world axes, as generated volumes are.
Camera makeCamera(const CameraSettings& settings, glm::dvec3 boxExtent, glm::ivec2 imageSize,
                  const glm::dmat3& boxAxes = glm::dmat3(1.0));

// Image pixels per world unit across the view at `depth` (world units in front of the eye), the
// larger of the two image axes; ortho: the same at every depth.
double pixelsPerWorldUnit(const Camera& camera, double depth, glm::ivec2 imageSize);

}  // namespace cornrow::core
