#include "window/OrbitCamera.h"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace rt {

namespace {

// Zoom snaps onto its goal once within this relative difference (0.1 %): an
// exponential approach would otherwise never arrive, and the picture never rest.
constexpr double zoomSnapLogRatio = 1e-3;

// A direction perpendicular to up, preferring the world's +Z (where scene cameras
// usually stand, so yaw 0 is the scene's own view for the common case).
glm::dvec3 horizontalReference(const glm::dvec3 &up)
{
    for (const glm::dvec3 &candidate : {glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0)}) {
        const glm::dvec3 flat = candidate - glm::dot(candidate, up) * up;
        if (glm::length(flat) > 1e-6)
            return glm::normalize(flat);
    }
    return glm::dvec3(0, 0, 1);
}

} // namespace

OrbitCamera::OrbitCamera(const Camera &camera)
    : m_target(camera.target)
    , m_up(glm::normalize(camera.up))
    , m_fovYDegrees(camera.fovYDegrees)
{
    m_south = horizontalReference(m_up);
    m_east = glm::cross(m_up, m_south);
    const glm::dvec3 offset = camera.position - camera.target;
    // The scene loader refuses a camera at its target; the floor keeps the math finite.
    m_distance = std::max(glm::length(offset), 1e-6);
    m_goalDistance = m_distance;
    m_minDistance = m_distance / zoomRange;
    m_maxDistance = m_distance * zoomRange;
    m_moveSpeed = m_distance * speedPerDistance;
    const glm::dvec3 direction = offset / m_distance;
    m_yaw = std::atan2(glm::dot(direction, m_east), glm::dot(direction, m_south));
    m_pitch = std::asin(std::clamp(glm::dot(direction, m_up), -1.0, 1.0));
}

glm::dvec3 OrbitCamera::offsetDirection() const
{
    return std::cos(m_pitch) * (std::cos(m_yaw) * m_south + std::sin(m_yaw) * m_east) + std::sin(m_pitch) * m_up;
}

glm::dvec3 OrbitCamera::position() const
{
    return m_target + m_distance * offsetDirection();
}

Camera OrbitCamera::camera() const
{
    return Camera {position(), m_target, m_up, m_fovYDegrees};
}

void OrbitCamera::orbit(double yawRadians, double pitchRadians)
{
    const double maxPitch = glm::radians(maxPitchDegrees);
    m_yaw = std::remainder(m_yaw + yawRadians, 2.0 * glm::pi<double>());
    m_pitch = std::clamp(m_pitch + pitchRadians, -maxPitch, maxPitch);
}

void OrbitCamera::orbitByPixels(double dx, double dy)
{
    orbit(-dx * radiansPerPixel, dy * radiansPerPixel);
}

void OrbitCamera::zoomBySteps(double steps)
{
    m_goalDistance = std::clamp(m_goalDistance * std::pow(wheelStepFactor, -steps), m_minDistance, m_maxDistance);
}

bool OrbitCamera::advance(double seconds)
{
    if (!isZooming())
        return false;
    // Exponential approach in log space: each notch takes the same time at any distance.
    const double remaining = std::log(m_goalDistance / m_distance);
    const double covered = remaining * (1.0 - std::exp(-seconds / zoomTimeConstantSeconds));
    if (std::abs(remaining - covered) < zoomSnapLogRatio)
        m_distance = m_goalDistance;
    else
        m_distance *= std::exp(covered);
    return isZooming();
}

void OrbitCamera::fly(const glm::dvec3 &direction, double seconds)
{
    const glm::dvec3 forward = -offsetDirection();
    const glm::dvec3 side = glm::cross(forward, m_up);
    // Pitch never reaches the poles through orbit(); a scene camera looking straight
    // down still gets a right vector.
    const glm::dvec3 right = glm::length(side) > 1e-9 ? glm::normalize(side) : m_east;
    // forward tilts with the pitch, so up and forward are not orthogonal: normalise the
    // sum, not the parts, for one speed in every direction.
    const glm::dvec3 world = direction.x * right + direction.y * m_up + direction.z * forward;
    if (glm::length(world) < 1e-9)
        return;
    m_target += glm::normalize(world) * (m_moveSpeed * seconds);
}

} // namespace rt
