// Shadow-ray targets on a light (docs/tracing-conventions.md, "Soft shadows").
//
// A light of radius r > 0 is a sphere, seen from a shading point P as a disc of radius r
// centred on its centre C, perpendicular to w = normalize(C - P). Its m samples form a
// Vogel spiral on that disc in the orthonormal basis of Duff et al. 2017, so both tracers
// aim at the same points without random numbers. A light of radius 0 is its centre.
#pragma once

#include "scene/Scene.h"

#include <glm/vec3.hpp>

namespace rt::reference {

// Two unit vectors s, t with (s, t, w) orthonormal: Duff et al. 2017, "Building an
// orthonormal basis, revisited", branch-free and continuous except across w.z = 0.
struct DiscBasis {
    glm::dvec3 s {1.0, 0.0, 0.0};
    glm::dvec3 t {0.0, 1.0, 0.0};
};
DiscBasis discBasis(const glm::dvec3 &unitW);

// How many shadow rays the light takes: `samples` for r > 0, one to the centre for r = 0.
int shadowRayCount(const Light &light);

// Target of shadow ray k of shadowRayCount(light) from shading point P.
glm::dvec3 lightSamplePoint(const Light &light, const glm::dvec3 &shadingPoint, int k);

} // namespace rt::reference
