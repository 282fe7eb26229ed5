// Where a ray that starts at a surface begins (docs/tracing-conventions.md, "Surfaces and offsets").
//
// Reflected, refracted and shadow rays start at P + side N eps(P): N the geometric normal,
// side the side of the surface the new ray travels into, and
// eps(P) = 1e-4 (1 + max(|P.x|, |P.y|, |P.z|)) in camera-relative coordinates. Offsetting
// along the normal rather than the ray keeps a grazing ray off its own surface, and the
// scale is far above the float rounding of the GPU's hit points (~1e-7 relative) and far
// below any feature of a sample scene, so both tracers see the same first surface.
#pragma once

#include <glm/vec3.hpp>

namespace rt::reference {

// eps(P) for a hit point P in world coordinates and the camera's position.
double offsetDistance(const glm::dvec3 &point, const glm::dvec3 &cameraPosition);

// The start of a ray leaving point P along `direction`: moved by eps(P) along unit normal N
// to the side `direction` goes into (N's own side where direction.N = 0, so pass the
// normal turned toward the arriving ray to keep a grazing ray on the side it came from).
glm::dvec3 offsetRayOrigin(
    const glm::dvec3 &point, const glm::dvec3 &normal, const glm::dvec3 &direction, const glm::dvec3 &cameraPosition);

} // namespace rt::reference
