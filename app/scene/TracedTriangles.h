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

// Scene::triangles, then boxTriangles of each box with a transform, in box order: the
// meshes' triangles shared with the scene (TriangleList), made into TracedTriangles one at
// a time where they are read, so that a million-triangle mesh is not held twice.
class TracedTriangleList {
public:
    TracedTriangleList() = default;
    explicit TracedTriangleList(const Scene &scene);

    std::size_t size() const { return m_meshTriangles.size() + m_boxTriangles.size(); }
    bool empty() const { return size() == 0; }
    TracedTriangle operator[](std::size_t i) const;
    TracedTriangle at(std::size_t i) const;
    // Only the corners' positions of triangle i.
    std::array<glm::dvec3, 3> vertices(std::size_t i) const
    {
        return i < m_meshTriangles.size() ? m_meshTriangles.vertices(i)
                                          : m_boxTriangles[i - m_meshTriangles.size()].vertices;
    }
    // Whether both were made from the same mesh triangles (TriangleList::sharesDataWith)
    // and the same transformed boxes.
    bool sameAs(const TracedTriangleList &other) const;

    class const_iterator {
    public:
        const_iterator(const TracedTriangleList *list, std::size_t index)
            : m_list(list)
            , m_index(index)
        {
        }
        TracedTriangle operator*() const { return (*m_list)[m_index]; }
        const_iterator &operator++()
        {
            ++m_index;
            return *this;
        }
        bool operator!=(const const_iterator &other) const { return m_index != other.m_index; }

    private:
        const TracedTriangleList *m_list;
        std::size_t m_index;
    };
    const_iterator begin() const { return {this, 0}; }
    const_iterator end() const { return {this, size()}; }

private:
    TriangleList m_meshTriangles;
    std::vector<int> m_meshMaterial, m_meshObject; // by mesh
    std::vector<TracedTriangle> m_boxTriangles;
};
// Whether a TracedTriangleList of the scene would not be empty, without making it.
bool hasTracedTriangles(const Scene &scene);

} // namespace rt
