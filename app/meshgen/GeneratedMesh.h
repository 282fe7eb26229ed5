// A generated triangle mesh as an OBJ file holds it: positions, normals and texture
// coordinates in their own lists, and each corner of a face naming one of each.
//
// Keeping the three lists apart is what lets a mesh be closed and still have seams: a
// position on a texture seam (the torus knot's tube where u wraps from 1 to 0) or on a
// crease (the rounded cube's flat sides meeting) is one position, shared by the faces on
// both sides, with a texture coordinate or a normal of its own on each side.
//
// Every face turns counter-clockwise seen from outside (OBJ's convention and the
// scene format's, docs/scene-format.md "Meshes"): (p1 - p0) x (p2 - p0) points out.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <string>
#include <vector>

namespace rt {

struct MeshCorner {
    int position = 0; // index into GeneratedMesh::positions
    int normal = 0; // index into GeneratedMesh::normals
    int uv = -1; // index into GeneratedMesh::uvs, -1 where the mesh has none
};

struct GeneratedMesh {
    std::string description; // one line for the OBJ file's header comment
    std::vector<glm::dvec3> positions;
    std::vector<glm::dvec3> normals; // unit
    std::vector<glm::dvec2> uvs; // empty where texture coordinates mean nothing
    std::vector<std::array<MeshCorner, 3>> faces;
};

// value as printf's %.<significantDigits>g writes it, but with a '.' whatever the locale
// (printf takes the decimal point from the locale, which a Qt program sets from the
// environment; raytrace --bench --mesh writes OBJ files too).
std::string meshNumberText(double value, int significantDigits = 7);

} // namespace rt
