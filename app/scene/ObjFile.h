// One Wavefront OBJ file read into triangles in its own coordinates (docs/scene-format.md,
// "Meshes"), through tinyobjloader's line reader.
//
// tinyobjloader reads what it cannot parse as 0 ("v x y z" is the origin) and checks no
// index; this module refuses those instead, naming the line: every number of a v, vn and
// vt line and every corner of an f line must be well formed, indices in range and not 0,
// coordinates finite, vertex normals finite and not zero. Faces are split into fans from
// their first corner; a face gives its triangles normals (and texture coordinates) only
// where it gives them at every one of its corners. Everything else of the file (points,
// lines, groups, objects, smoothing groups, materials) is ignored; .mtl files are never
// read. The scene loader applies the mesh's transform and drops zero-area triangles.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace rt {

// One corner of a triangle: indices into ObjMesh's arrays, -1 where the face gives none.
struct ObjCorner {
    int position = 0;
    int normal = -1;
    int uv = -1;
};

struct ObjTriangle {
    std::array<ObjCorner, 3> corners; // counter-clockwise around the outward side
    int line = 0; // the f line it comes from, for messages
};

struct ObjMesh {
    std::vector<glm::dvec3> positions;
    std::vector<glm::dvec3> normals; // finite and not zero, not normalised
    std::vector<glm::dvec2> uvs;
    std::vector<ObjTriangle> triangles; // never empty
};

// What is wrong with an OBJ file: at line (from 1), or with the whole file (line 0).
class ObjError : public std::runtime_error {
public:
    ObjError(int line, const std::string &problem);
    int line() const { return m_line; }

private:
    int m_line;
};

// OBJ text; triangleRoom is how many triangles the scene still has room for
// (limits::maxTriangles counts all its meshes together): a file with more is refused at the
// face that goes past it, before the rest is read. Throws ObjError.
ObjMesh parseObj(std::string_view text, int triangleRoom);

// The file at path, at most maxBytes long (a file that grew past it since it was measured
// is refused). Throws ObjError.
ObjMesh readObjFile(const std::string &path, std::int64_t maxBytes, int triangleRoom);

} // namespace rt
