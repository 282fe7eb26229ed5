#include "reference/SphereIntersection.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <utility>

namespace rt::reference {

std::optional<SphereRoots> sphereRoots(const Ray &ray, const glm::dvec3 &center, double radius)
{
    // Compute the quadratic's coefficients (§5.3) with the sphere's centre as origin.
    const glm::dvec3 f = ray.origin - center;
    const glm::dvec3 &d = ray.direction;
    const double a = glm::dot(d, d);
    const double b = 2.0 * glm::dot(d, f);
    const double c = glm::dot(f, f) - radius * radius;

    // Compute the discriminant as 4a (R + |v|)(R - |v|), v the centre's perpendicular to
    // the line: b^2 - 4ac is the difference of two nearly equal numbers for a small or
    // distant sphere (b^2 ~ 4ac ~ 4|f|^4) and keeps only the digits |f|^2 has beyond R^2,
    // while |v| is found without that cancellation (pbrt-v4, Sphere::BasicIntersect).
    const glm::dvec3 v = f - (b / (2.0 * a)) * d;
    const double distanceToLine = glm::length(v);
    const double discriminant = 4.0 * a * (radius + distanceToLine) * (radius - distanceToLine);
    if (discriminant < 0.0)
        return std::nullopt;

    // Compute the roots as q / a and c / q with q = -(b + sign(b) sqrt(discriminant)) / 2:
    // q adds two numbers of one sign, so the root the textbook form gets as a small
    // difference -b -+ sqrt(discriminant) (the near hit of a distant sphere) comes from c / q
    // instead, and both roots keep full relative precision.
    const double rootDiscriminant = std::sqrt(discriminant);
    const double q = b < 0.0 ? -0.5 * (b - rootDiscriminant) : -0.5 * (b + rootDiscriminant);
    double t0 = q / a;
    // q = 0 only when b = 0 and the ray's line touches the sphere at its foot point:
    // both roots are then 0 (c = 0), which c / q would give as 0 / 0.
    double t1 = q != 0.0 ? c / q : t0;
    if (t0 > t1)
        std::swap(t0, t1);
    return SphereRoots {t0, t1};
}

std::optional<double> intersectSphere(const Ray &ray, const glm::dvec3 &center, double radius)
{
    // Keep the nearest root in front of the origin: t0 from outside, t1 from inside (§5.3).
    const std::optional<SphereRoots> roots = sphereRoots(ray, center, radius);
    if (!roots)
        return std::nullopt;
    if (roots->t0 > 0.0)
        return roots->t0;
    if (roots->t1 > 0.0)
        return roots->t1;
    return std::nullopt;
}

} // namespace rt::reference
