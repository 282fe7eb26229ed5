// A rounded cube: the superellipsoid |x|^n + |y|^n + |z|^n = 1 (n = 2 is the unit sphere;
// as n grows it tends to the cube [-1, 1]^3 with rounded edges and corners).
//
// Made from the cube's surface cut into a grid of `divisions` x `divisions` squares per
// side, each grid point pushed along its direction from the centre onto the surface:
// 12 · divisions² triangles, 6 · divisions² + 2 positions. Closed and convex; smooth
// normals (the surface's gradient); texture coordinates per cube side, 0 to 1 on each.
// Its volume is 8 Γ(1 + 1/n)³ / Γ(1 + 3/n).
#pragma once

#include "meshgen/GeneratedMesh.h"

namespace rt {

struct RoundedCubeShape {
    double exponent = 6.0; // n, >= 2
    int divisions = 16; // grid squares along a cube edge, >= 1
};

// Throws std::invalid_argument for an exponent below 2 (or not finite) or divisions < 1.
GeneratedMesh roundedCube(const RoundedCubeShape &shape);

} // namespace rt
