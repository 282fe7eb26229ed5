#include "reference/RayOffset.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>

namespace rt::reference {

namespace {
// The conventions' relative offset: 1e-4 of the hit point's camera-relative size, plus 1e-4
// absolute so that points near the camera still move clear of float rounding.
constexpr double relativeOffset = 1e-4;
// A sphere's eps_S relative to its radius: 16 unit roundoffs of a float, twice its ~8 ulps of R.
constexpr double sphereOffsetRelative = 0x1p-20;
} // namespace

double sphereMinOffset(double radius)
{
    return sphereOffsetRelative * radius;
}

double offsetDistance(const glm::dvec3 &point, const glm::dvec3 &cameraPosition, double minOffset)
{
    const glm::dvec3 p = glm::abs(point - cameraPosition);
    return std::max(relativeOffset * (1.0 + std::max({p.x, p.y, p.z})), minOffset);
}

glm::dvec3 offsetRayOrigin(const glm::dvec3 &point, const glm::dvec3 &normal, const glm::dvec3 &direction,
    const glm::dvec3 &cameraPosition, double minOffset)
{
    const double side = glm::dot(direction, normal) >= 0.0 ? 1.0 : -1.0;
    return point + side * offsetDistance(point, cameraPosition, minOffset) * normal;
}

} // namespace rt::reference
