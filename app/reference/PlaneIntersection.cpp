#include "reference/PlaneIntersection.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace rt::reference {

std::optional<PlaneHit> intersectPlane(
    const Ray &ray, const glm::dvec3 &point, const glm::dvec3 &width, const glm::dvec3 &height)
{
    // A ray parallel to the plane Pi never meets it: (w x h).D = 0 (§5.4).
    const glm::dvec3 normal = glm::cross(width, height);
    const double denominator = glm::dot(normal, ray.direction);
    if (denominator == 0.0)
        return std::nullopt;

    // Distance to the plane Pi: N.(P + ... ) + d = 0 and N.(O + tD) + d = 0 subtracted (§5.4).
    const glm::dvec3 toPoint = point - ray.origin;
    const double t = glm::dot(normal, toPoint) / denominator;
    // A nearly parallel ray may overflow t: no finite hit is no hit.
    if (!std::isfinite(t) || t <= 0.0)
        return std::nullopt;

    // Width and height constraints 0 <= u, v <= 1 on the face sigma (§5.4), by Cramer's rule
    // on O - P = u w + v h - t D written as triple products with (P - O) x D.
    const glm::dvec3 m = glm::cross(toPoint, ray.direction);
    const double u = glm::dot(m, height) / denominator;
    const double v = -glm::dot(m, width) / denominator;
    // Written as "inside" so that a NaN from an overflowing ray counts as outside.
    const bool inside = u >= 0.0 && u <= 1.0 && v >= 0.0 && v <= 1.0;
    if (!inside)
        return std::nullopt;
    return PlaneHit {t, u, v};
}

} // namespace rt::reference
