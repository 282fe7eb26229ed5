// Ray-sphere intersection (design document §5.3) in the robust form of pbrt-v4.
//
// §5.3 solves |O + tD - C|^2 = R^2, a t^2 + b t + c = 0 with a = D.D, b = 2 D.(O - C),
// c = |O - C|^2 - R^2, and keeps the nearest root with t > 0 (the far one when the
// origin is inside, c < 0). Written as the textbook (-b +- sqrt(b^2 - 4ac)) / 2a it loses
// digits twice; see SphereIntersection.cpp for the two rewrites that keep them.
#pragma once

#include "reference/Ray.h"

#include <optional>

namespace rt::reference {

// Both roots of the sphere's quadratic along the ray, t0 <= t1 (equal for a tangent ray).
struct SphereRoots {
    double t0 = 0.0;
    double t1 = 0.0;
};

// The roots, or nothing when the ray's line misses the sphere (negative discriminant).
std::optional<SphereRoots> sphereRoots(const Ray &ray, const glm::dvec3 &center, double radius);

// The distance to the nearest hit with t > 0, or nothing.
std::optional<double> intersectSphere(const Ray &ray, const glm::dvec3 &center, double radius);

} // namespace rt::reference
