// Closed meshes made in code for the triangle tests (the loader's OBJ files are its own
// module's): an octahedron, subdivided icospheres and a torus, and how to put one into a
// Scene as the loader would (a Mesh and its Triangles, world coordinates).
#pragma once

#include "scene/Scene.h"

#include <array>
#include <vector>

namespace rt::test {

// Vertices and triangles (indices), counter-clockwise seen from outside.
struct IndexedMesh {
    std::vector<glm::dvec3> vertices;
    std::vector<std::array<int, 3>> triangles;
};

IndexedMesh octahedron(); // vertices on the unit axes
// An icosahedron subdivided `levels` times (20 * 4^levels triangles), every vertex pushed
// onto the unit sphere.
IndexedMesh icosphere(int levels);
// A torus around the y axis, ring radius R, tube radius r: 2 * rings * sides triangles.
IndexedMesh torus(double ringRadius, double tubeRadius, int rings, int sides);

enum class Normals { Flat, Smooth };

// Appends the mesh, scaled by `scale` and moved to `center`, as Scene::meshes' next mesh
// of `material`, its triangles in world coordinates as the loader makes them. Flat: every
// vertex normal is the triangle's geometric normal; smooth: a vertex's normal is its
// direction from the mesh's origin (a sphere's normal, for the octahedron and icospheres).
void addMesh(
    Scene &scene, const IndexedMesh &mesh, const glm::dvec3 &center, double scale, int material, Normals normals);
// The same with one unit normal given per vertex (empty: flat).
void addMesh(Scene &scene, const IndexedMesh &mesh, const glm::dvec3 &center, double scale, int material,
    const std::vector<glm::dvec3> &vertexNormals);
// The torus's vertex normals (from the tube's centre circle), in torus()'s vertex order.
std::vector<glm::dvec3> torusNormals(int rings, int sides);

} // namespace rt::test
