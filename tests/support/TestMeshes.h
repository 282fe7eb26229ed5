// Closed meshes made in code for the triangle tests (the loader's OBJ files are its own
// module's): an octahedron, the product's icosphere (app/meshgen/Icosphere.h) and a
// torus, as indexed triangles; and the two ways the tests use them: as placed Triangles
// (what a tracer's intersection code is handed) or appended to a Scene as the loader
// would (a Mesh and its Triangles, world coordinates).
#pragma once

#include "scene/Scene.h"

#include <array>
#include <vector>

namespace rt::test {

// Vertices and triangles (indices, so that once placed a vertex is the same doubles in
// every triangle around it), counter-clockwise seen from outside. Closed: every edge is
// shared by exactly two triangles.
struct IndexedMesh {
    std::vector<glm::dvec3> vertices;
    std::vector<std::array<int, 3>> triangles;
};

IndexedMesh octahedron(); // vertices on the unit axes, +x -x +y -y +z -z
// app/meshgen's unit icosphere, `levels` subdivisions (20 * 4^levels triangles).
IndexedMesh icosphere(int levels);
// A torus around the y axis, ring radius R, tube radius r: 2 * rings * sides triangles.
IndexedMesh torus(double ringRadius, double tubeRadius, int rings, int sides);
// The torus's vertex normals (from the tube's centre circle), in torus()'s vertex order.
std::vector<glm::dvec3> torusNormals(int rings, int sides);

// Flat: every vertex normal is the triangle's geometric normal; smooth: a vertex's
// normal is its direction from the mesh's origin (a sphere's normal, for the octahedron
// and icospheres).
enum class Normals { Flat, Smooth };

// The mesh scaled by `scale` about its origin and moved to `center`, as Triangles of
// Scene::meshes' entry `meshIndex`.
std::vector<Triangle> placedTriangles(
    const IndexedMesh &mesh, const glm::dvec3 &center, double scale, Normals normals, int meshIndex = 0);

// Appends the triangles (their mesh index set to it) as Scene::meshes' next mesh, of
// `material`; `transform` is the Mesh's record of where its own coordinates went (the
// triangles are already in world coordinates, as the loader hands them over).
void addMesh(Scene &scene, std::vector<Triangle> triangles, int material, const Transform &transform = {});
// Appends the mesh, placed as placedTriangles() places it, as Scene::meshes' next mesh
// of `material` (its transform the placement).
void addMesh(
    Scene &scene, const IndexedMesh &mesh, const glm::dvec3 &center, double scale, int material, Normals normals);
// The same with one unit normal given per vertex (empty: flat).
void addMesh(Scene &scene, const IndexedMesh &mesh, const glm::dvec3 &center, double scale, int material,
    const std::vector<glm::dvec3> &vertexNormals);

} // namespace rt::test
