#include "core/scene/camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cornrow::core {

Camera makeCamera(const CameraSettings& s, glm::dvec3 extent, glm::ivec2 imageSize, const glm::dmat3& boxAxes)
{
    const double deg = std::numbers::pi / 180.0;
    const double az = s.azimuth * deg, el = s.elevation * deg;
    Camera c;
    c.projection = s.projection;
    c.boxAxes = boxAxes;
    // In the named view's frame: the camera's position on the unit sphere, and its up vector (+y
    // rotated by the elevation). Then into world space, then into box space.
    const glm::dvec3 towardsEyeInView(std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el));
    const glm::dvec3 upInView(-std::sin(az) * std::sin(el), std::cos(el), -std::cos(az) * std::sin(el));
    const glm::dmat3 frame = viewFrame(s.view);
    const glm::dvec3 towardsEyeWorld = frame * towardsEyeInView, upWorld = frame * upInView;
    const glm::dvec3 rightWorld = glm::cross(-towardsEyeWorld, upWorld);
    // boxAxes is orthonormal: its transpose takes world directions into the box. The image's
    // right is carried over, not recomputed as forward x up, which a mirrored box would flip.
    const glm::dmat3 toBox = glm::transpose(boxAxes);
    const glm::dvec3 towardsEye = toBox * towardsEyeWorld;
    c.forward = -towardsEye;
    c.up = toBox * upWorld;
    c.right = toBox * rightWorld;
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
        // The box's projection on the image's right and up, widened to the image's aspect.
        double halfWidth = 0.5 * glm::dot(glm::abs(c.right), extent);
        double halfHeight = 0.5 * glm::dot(glm::abs(c.up), extent);
        if (halfWidth < halfHeight * aspect)
            halfWidth = halfHeight * aspect;
        else
            halfHeight = halfWidth / aspect;
        halfWidth /= s.zoom;
        halfHeight /= s.zoom;
        c.projectionMatrix = glm::ortho(-halfWidth, halfWidth, -halfHeight, halfHeight, c.nearPlane, c.farPlane);
    }
    if (s.pan != glm::dvec2(0.0))
        c.projectionMatrix = glm::translate(glm::dmat4(1.0), glm::dvec3(2.0 * s.pan, 0.0)) * c.projectionMatrix;
    // World -> eye looks from the eye along forward with up up; box -> world rotates by boxAxes.
    c.view = glm::lookAt(towardsEyeWorld * glm::length(c.eye), glm::dvec3(0.0), upWorld) * glm::dmat4(boxAxes);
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
