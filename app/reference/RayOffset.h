// Where a ray that starts at a surface begins (docs/tracing-conventions.md, "Surfaces and offsets").
//
// Reflected, refracted and shadow rays start at P + side N eps(P): N the geometric normal,
// side the side of the surface the new ray travels into, and
// eps(P) = max(1e-4 (1 + max(|P.x|, |P.y|, |P.z|)), eps_S) in camera-relative coordinates,
// eps_S the surface's own least offset: 2^-20 R for a sphere of radius R, 0 for planes.
// Offsetting along the normal rather than the ray keeps a grazing ray off its own surface,
// and the scale is far above the float rounding of the GPU's hit points (~1e-7 relative;
// for a sphere ~8 ulps of R, which eps_S is twice) and far below any feature of a sample
// scene, so both tracers see the same first surface.
#pragma once

#include <glm/vec3.hpp>

namespace rt::reference {

// eps_S of a sphere: float knows its surface to some 8 ulps of R (the centre's and the hit
// point's rounding at the scale of R), which the 1e-4 (1 + |P|) term, scaled by the hit's
// distance from the camera, falls short of near the viewer of a huge sphere.
double sphereMinOffset(double radius);

// eps(P) for a hit point P in world coordinates, the camera's position and the surface's eps_S.
double offsetDistance(const glm::dvec3 &point, const glm::dvec3 &cameraPosition, double minOffset);

// The start of a ray leaving point P along `direction`: moved by eps(P) along unit normal N
// to the side `direction` goes into (N's own side where direction.N = 0, so pass the
// normal turned toward the arriving ray to keep a grazing ray on the side it came from).
glm::dvec3 offsetRayOrigin(const glm::dvec3 &point, const glm::dvec3 &normal, const glm::dvec3 &direction,
    const glm::dvec3 &cameraPosition, double minOffset);

} // namespace rt::reference
