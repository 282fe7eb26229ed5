// The triangles the GPU tracer meets on its triangle path (docs/tracing-conventions.md,
// "Triangles"): every mesh's, then twelve for each box with a transform (the reference
// traces such a box as its six faces, rt::boxFaces; the GPU as the two triangles of each).
#pragma once

#include "scene/Scene.h"

#include <array>
#include <vector>

namespace rt {

// A triangle with what the tracer needs beside its shape: the material and the object
// number (docs/views.md: spheres, then planes, then boxes, then meshes, one per mesh).
struct TracedTriangle {
    std::array<glm::dvec3, 3> vertices; // counter-clockwise around the outward side
    std::array<glm::dvec3, 3> normals; // unit vertex normals (all N_g for a flat face)
    std::array<glm::dvec2, 3> uvs;
    int material = 0;
    int object = 0;
};

// The box's six faces (boxFaces: its transform applied) as two triangles each, in face
// order, each face's (u, v) at its corners: point (0, 0), point + width (1, 0),
// point + width + height (1, 1), point + height (0, 1). width x height points out, so
// both triangles turn counter-clockwise around the outward side.
std::array<TracedTriangle, 12> boxTriangles(const Box &box, int object);

// Whether the box is traced as triangles on the GPU (it has a transform) rather than by
// the slab test (axis-aligned).
bool tracedAsTriangles(const Box &box);
int axisAlignedBoxCount(const Scene &scene);

// Scene::triangles, then boxTriangles of each box with a transform, in box order.
std::vector<TracedTriangle> tracedTriangles(const Scene &scene);
// Whether tracedTriangles is not empty, without making it.
bool hasTracedTriangles(const Scene &scene);

} // namespace rt
