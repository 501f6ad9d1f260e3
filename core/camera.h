#pragma once
// The camera of CLI.md, GL-free: it looks at the volume centre (the origin of world space, where
// the box of size dims x spacing is centred). Azimuth rotates about +y, elevation about the
// camera's x; at azimuth 0, elevation 0 the camera is on +z looking towards -z with +x to the
// right and +y up. Perspective fits the whole bounding box at zoom 1 and moves closer with zoom
// (a large zoom puts the camera inside the volume); ortho spans the box's x extent horizontally
// and its y extent vertically at zoom 1, at every view, and scales with zoom.

#include <glm/glm.hpp>

namespace cornrow::core {

enum class Projection { Perspective, Ortho };

struct CameraSettings {
    Projection projection = Projection::Perspective;
    double azimuth = 0.0;    // degrees
    double elevation = 0.0;  // degrees
    double zoom = 1.0;
};

struct Camera {
    Projection projection = Projection::Perspective;
    glm::dvec3 eye{0.0};      // world position (ortho: a point on the near side, for depth)
    glm::dvec3 forward{0.0};  // unit, towards the centre
    glm::dvec3 right{0.0}, up{0.0};
    glm::dmat4 view{1.0};        // world -> eye
    glm::dmat4 projectionMatrix{1.0};  // eye -> clip
    double nearPlane = 0.0, farPlane = 0.0;

    glm::dmat4 viewProjection() const { return projectionMatrix * view; }
};

// Vertical field of view of the perspective camera.
inline constexpr double kFieldOfViewDegrees = 30.0;

Camera makeCamera(const CameraSettings& settings, glm::dvec3 boxExtent, glm::ivec2 imageSize);

// Image pixels per world unit across the view at `depth` (world units in front of the eye), the
// larger of the two image axes; ortho: the same at every depth.
double pixelsPerWorldUnit(const Camera& camera, double depth, glm::ivec2 imageSize);

}  // namespace cornrow::core
