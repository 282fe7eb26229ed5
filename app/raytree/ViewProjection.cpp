#include "raytree/ViewProjection.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace rt {

ViewProjection::ViewProjection(const Camera &camera, double width, double height)
    : m_position(camera.position)
    , m_forward(glm::normalize(camera.target - camera.position))
    , m_right(glm::normalize(glm::cross(m_forward, camera.up)))
    , m_up(glm::cross(m_right, m_forward))
    , m_width(width)
    , m_height(height)
    , m_tanHalfFov(std::tan(glm::radians(camera.fovYDegrees) / 2.0))
{
}

double ViewProjection::depth(const glm::dvec3 &point) const
{
    return glm::dot(point - m_position, m_forward);
}

std::optional<glm::dvec2> ViewProjection::project(const glm::dvec3 &point) const
{
    if (!(depth(point) >= nearDistance))
        return std::nullopt;
    return imagePoint(point);
}

glm::dvec2 ViewProjection::imagePoint(const glm::dvec3 &point) const
{
    // CameraRays::ray solved for (i + ox, j + oy): the point's image-plane coordinates at
    // distance 1 along F are x = (P - E).R / z and y = (P - E).U / z.
    const double z = depth(point);
    const glm::dvec3 v = point - m_position;
    const double x = glm::dot(v, m_right) / z;
    const double y = glm::dot(v, m_up) / z;
    const double aspect = m_width / m_height;
    return glm::dvec2((x / (aspect * m_tanHalfFov) + 1.0) * m_width / 2.0, (1.0 - y / m_tanHalfFov) * m_height / 2.0);
}

std::optional<std::pair<glm::dvec2, glm::dvec2>> ViewProjection::projectSegment(
    const glm::dvec3 &a, const glm::dvec3 &b) const
{
    const double za = depth(a), zb = depth(b);
    if (za < nearDistance && zb < nearDistance)
        return std::nullopt;
    // Clip the end behind the near plane to the point where the segment crosses it.
    glm::dvec3 from = a, to = b;
    if (za < nearDistance)
        from = a + (b - a) * ((nearDistance - za) / (zb - za));
    else if (zb < nearDistance)
        to = b + (a - b) * ((nearDistance - zb) / (za - zb));
    return std::make_pair(imagePoint(from), imagePoint(to));
}

} // namespace rt
