#include "core/camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cornrow::core {

Camera makeCamera(const CameraSettings& s, glm::dvec3 extent, glm::ivec2 imageSize)
{
    const double deg = std::numbers::pi / 180.0;
    const double az = s.azimuth * deg, el = s.elevation * deg;
    Camera c;
    c.projection = s.projection;
    // The camera's position on the unit sphere, and its up vector (+y rotated by the elevation).
    const glm::dvec3 towardsEye(std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el));
    c.forward = -towardsEye;
    c.up = glm::dvec3(-std::sin(az) * std::sin(el), std::cos(el), -std::cos(az) * std::sin(el));
    c.right = glm::cross(c.forward, c.up);
    const double radius = 0.5 * glm::length(extent);
    const double aspect = static_cast<double>(imageSize.x) / std::max(imageSize.y, 1);
    if (s.projection == Projection::Perspective) {
        const double fovY = kFieldOfViewDegrees * deg;
        const double fovX = 2.0 * std::atan(std::tan(fovY / 2.0) * aspect);
        const double fitting = radius / std::sin(std::min(fovX, fovY) / 2.0);
        const double distance = fitting / s.zoom;
        c.eye = towardsEye * distance;
        // Inside the volume the near plane still has to be in front of the eye.
        c.nearPlane = std::max(distance - radius, 1e-4 * radius);
        c.farPlane = distance + radius;
        c.projectionMatrix = glm::perspective(fovY, aspect, c.nearPlane, c.farPlane);
    } else {
        const double distance = 2.0 * radius;
        c.eye = towardsEye * distance;
        c.nearPlane = 0.5 * radius;
        c.farPlane = 3.5 * radius;
        const double halfWidth = 0.5 * extent.x / s.zoom, halfHeight = 0.5 * extent.y / s.zoom;
        c.projectionMatrix = glm::ortho(-halfWidth, halfWidth, -halfHeight, halfHeight, c.nearPlane, c.farPlane);
    }
    c.view = glm::lookAt(c.eye, glm::dvec3(0.0), c.up);
    return c;
}

double pixelsPerWorldUnit(const Camera& camera, double depth, glm::ivec2 imageSize)
{
    // The projection maps a world unit at this depth to P[0][0] / w (x) and P[1][1] / w (y) of
    // the half-image, w = depth in perspective and 1 in ortho.
    const double w = camera.projection == Projection::Perspective ? depth : 1.0;
    const glm::dmat4& p = camera.projectionMatrix;
    return std::max(0.5 * imageSize.x * std::abs(p[0][0]), 0.5 * imageSize.y * std::abs(p[1][1])) / w;
}

}  // namespace cornrow::core
