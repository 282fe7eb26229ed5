// The unit icosphere: the regular icosahedron, each triangle split into four `level`
// times, every new vertex pushed out onto the sphere.
//
// 20 · 4^level triangles and 10 · 4^level + 2 vertices (Euler: V − E + F = 2 with
// E = 3F / 2). Closed; smooth normals (the normal at a vertex is the vertex itself); no
// texture coordinates (a sphere's (u, v) needs a seam, and nothing here textures one).
#pragma once

#include "meshgen/GeneratedMesh.h"

namespace rt {

// level in [0, maxIcosphereLevel]; throws std::invalid_argument otherwise.
constexpr int maxIcosphereLevel = 9; // 5 242 880 triangles, beyond rt::limits::maxTriangles
GeneratedMesh icosphere(int level);

} // namespace rt
