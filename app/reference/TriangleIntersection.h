// Ray-triangle intersection in double precision: a plane hit plus three edge tests whose
// signs are exact, so that a closed mesh has no cracks (docs/tracing-conventions.md,
// "Triangles"). Independent of the GPU's watertight test (Woop, Benthin and Wald 2013,
// which shears into ray space in float): this one works in 3D with exact predicates.
//
// With the vertices taken relative to the ray's origin, a_i = v_i - O (each rounded once:
// the same doubles in every triangle that shares the vertex), the ray's line meets the
// triangle where the three edge functions
//     e_0 = D.(a_1 x a_2),  e_1 = D.(a_2 x a_0),  e_2 = D.(a_0 x a_1)
// (e_i faces vertex i) are all >= 0 or all <= 0. Each e_i is the determinant
// det(a_j, a_k, D), whose sign is computed exactly (a floating-point filter, then exact
// expansion arithmetic where the filter cannot tell): the edge a_j a_k that two triangles
// share gives them exactly opposite signs, so a ray through the edge (e = 0) hits both and
// one beside it lies on the inner side of exactly one (no gap, no double count), and a ray
// through a shared vertex hits every triangle around it that it does not see edge-on. In
// effect the test is exact for the vertices as rounded relative to O, which all triangles
// share: a closed mesh stays closed. The barycentric coordinates are b_i = e_i / (e_0 + e_1 + e_2);
// the distance is the plane's, t = N.(v_0 - O) / N.D with N = (v_1 - v_0) x (v_2 - v_0).
#pragma once

#include "reference/Ray.h"

#include <array>
#include <optional>

namespace rt::reference {

struct TriangleHit {
    double t = 0.0; // distance along the (unit) ray direction
    glm::dvec3 barycentric {0.0}; // weights of v_0, v_1, v_2: each in [0, 1], summing to 1 (within rounding)
};

// The hit with t > 0 inside the triangle, edges and corners included, or nothing. A miss,
// never a NaN, for a triangle of zero area and for a ray in the triangle's plane (seen
// edge-on: all e_i = 0, or N.D = 0 in double).
std::optional<TriangleHit> intersectTriangle(const Ray &ray, const std::array<glm::dvec3, 3> &vertices);

} // namespace rt::reference
