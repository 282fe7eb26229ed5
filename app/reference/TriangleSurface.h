// What a hit on a triangle shows (docs/tracing-conventions.md, "Triangles"): its geometric
// normal N_g, its shading normal N_s and its texture coordinates at barycentric (b0, b1, b2).
#pragma once

#include "reference/TextureLookup.h"
#include "scene/Scene.h"

namespace rt::reference {

// N_g = normalize((v1 - v0) x (v2 - v0)), the outward side (every Triangle has an area).
glm::dvec3 triangleGeometricNormal(const Triangle &triangle);

// N_s: the vertex normals interpolated and normalised, negated where that points away from
// N_g (N_s . N_g < 0), and N_g itself where the interpolation has no direction (normals that
// cancel, |b0 n0 + b1 n1 + b2 n2| = 0).
glm::dvec3 triangleShadingNormal(
    const Triangle &triangle, const glm::dvec3 &barycentric, const glm::dvec3 &geometricNormal);

// The vertex uvs interpolated.
TextureCoords triangleTextureCoords(const Triangle &triangle, const glm::dvec3 &barycentric);

} // namespace rt::reference
