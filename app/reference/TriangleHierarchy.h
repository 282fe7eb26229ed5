// The scene's triangles in a bounding hierarchy of their own: the nearest hit and the shadow
// test over a mesh of 10^5 triangles in some tens of triangle tests per ray, where brute
// force takes them all.
//
// The tree is the project's bounds-only builder (rt::buildHierarchy, the binned SAH);
// the traversal is this tracer's own, in double precision, with a stack, nearer child
// first. It answers exactly what brute force over intersectTriangle in index order answers
// (tests/test_reference_triangle_hierarchy.cpp checks it): its boxes are padded so that no
// rounding of the box test or of the triangle test's v - O can drop a triangle that brute
// force would keep, and ties in t go to the lowest triangle index, as brute force's strict
// "nearer" keeps the first. (A box beyond the nearest hit so far is skipped by comparing
// distances: that is exact wherever a hit's t is known to better than the padding, which
// holds for every hit not within ~1e-7 radians of edge-on; nearer to edge-on, the plane's
// t is uncertain by u / cos(theta) of itself.)
#pragma once

#include "hierarchy/BoundingHierarchy.h"
#include "reference/TriangleIntersection.h"
#include "scene/Scene.h"

#include <optional>
#include <vector>

namespace rt::reference {

struct IndexedTriangleHit {
    int triangle = 0; // index into the triangles the hierarchy was built over
    TriangleHit hit;
};

class TriangleHierarchy {
public:
    // Keeps a reference to triangles, which must outlive the hierarchy.
    explicit TriangleHierarchy(const TriangleList &triangles);

    // The nearest triangle hit with 0 < t < maxDistance (on a tie in t, the lowest index), or nothing.
    std::optional<IndexedTriangleHit> closestHit(const Ray &ray, double maxDistance) const;

    // Whether some triangle is hit at 0 < t < maxDistance.
    bool anyHit(const Ray &ray, double maxDistance) const;

private:
    // Whether the ray's segment [0, maxDistance] may meet the node's (padded) box.
    bool entersNode(const HierarchyNode &node, const Ray &ray, const glm::dvec3 &inverseDirection, double rayPadding,
        double maxDistance) const;

    const TriangleList &m_triangles;
    BoundingHierarchy m_tree; // each node's bounds padded by its own share of the slack
};

} // namespace rt::reference
