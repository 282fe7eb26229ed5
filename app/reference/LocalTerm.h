// The local (Phong) term of a hit (docs/scene-format.md, "Materials";
// docs/tracing-conventions.md, "Light transport"; design document §5.6).
//
//   ambient (.) scene.ambient + sum over lights of
//       V color (.) (diffuse max(0, N.L) + specular max(0, N.H)^shininess)
//
// N the normal turned against the ray, L toward the light's centre, H = normalize(L - D),
// both light terms 0 where N.L <= 0, V the fraction of the light the point sees. The
// caller scales it by the ray's power and the material's phong_factor.
#pragma once

#include "scene/Scene.h"

#include <functional>

namespace rt::reference {

struct ShadingPoint {
    glm::dvec3 position {0.0};
    glm::dvec3 normal {0.0}; // unit, turned against the arriving ray
    glm::dvec3 rayDirection {0.0}; // unit direction of the arriving ray
    glm::dvec3 diffuse {0.0}; // the material's diffuse colour, or its texture's colour here
};

// V for one light at the shading point, in [0, 1]; asked only for lights with N.L > 0.
using LightVisibility = std::function<double(const Light &)>;

glm::dvec3 localTerm(
    const Material &material, const ShadingPoint &point, const Scene &scene, const LightVisibility &visibility);

} // namespace rt::reference
