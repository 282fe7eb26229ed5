// Ray-plane intersection for a bounded parallelogram (design document §5.4).
//
// The plane spans point P + u w + v h for (u, v) in [0, 1]^2 with normal N = w x h. §5.4
// solves O + tD = P + u w + v h with triple products only (no normalisation, no division
// by |N|^2): t = (N.(P - O)) / (N.D), u = (((P - O) x D).h) / (N.D),
// v = -(((P - O) x D).w) / (N.D).
#pragma once

#include "reference/Ray.h"

#include <optional>

namespace rt::reference {

struct PlaneHit {
    double t = 0.0;
    double u = 0.0; // along width, 0 at point
    double v = 0.0; // along height, 0 at point
};

// The hit with t > 0 inside the parallelogram, edges and corners included
// (docs/tracing-conventions.md, "Surfaces and offsets"), or nothing; a ray parallel to
// the plane (N.D = 0) never hits it.
std::optional<PlaneHit> intersectPlane(
    const Ray &ray, const glm::dvec3 &point, const glm::dvec3 &width, const glm::dvec3 &height);

} // namespace rt::reference
