#include "reference/RayOffset.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>

namespace rt::reference {

namespace {
// The conventions' relative offset: 1e-4 of the hit point's camera-relative size, plus 1e-4
// absolute so that points near the camera still move clear of float rounding.
constexpr double relativeOffset = 1e-4;
} // namespace

double offsetDistance(const glm::dvec3 &point, const glm::dvec3 &cameraPosition)
{
    const glm::dvec3 p = glm::abs(point - cameraPosition);
    return relativeOffset * (1.0 + std::max({p.x, p.y, p.z}));
}

glm::dvec3 offsetRayOrigin(
    const glm::dvec3 &point, const glm::dvec3 &normal, const glm::dvec3 &direction, const glm::dvec3 &cameraPosition)
{
    const double side = glm::dot(direction, normal) >= 0.0 ? 1.0 : -1.0;
    return point + side * offsetDistance(point, cameraPosition) * normal;
}

} // namespace rt::reference
