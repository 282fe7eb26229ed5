// A bounding volume hierarchy over primitives given only by their bounds, built top down
// with the binned surface area heuristic (Wald 2007: 16 bins per axis over the
// centroids' extent, O(N log N)), and laid out for stackless traversal.
//
// Layout: nodes in depth-first order, so an inner node's first child is the very next
// node; each node also stores `skip`, the node after its whole subtree (-1 after the
// last). A traversal that enters a node goes to node + 1 (inner) or tests the leaf's
// primitives and goes to skip; one that misses it goes to skip. No stack: llvmpipe runs
// a per-lane stack as scattered memory (docs/performance.md), and a GPU saves the
// registers. The price is a fixed visiting order (the lower child first, for every ray:
// docs/performance.md measures it against per-direction orders).
#pragma once

#include "hierarchy/Bounds.h"

#include <cstddef>
#include <vector>

namespace rt {

struct HierarchyNode {
    Bounds bounds;
    int skip = -1; // the next node once this one's subtree is done or missed; -1: the end
    int first = 0; // leaf: its primitives are order[first .. first + count)
    int count = 0; // 0: an inner node
    int kind = 0; // leaf: the kind of its primitives (SceneHierarchy's PrimitiveKind)
    int axis = 0; // inner: the axis it was split on; its first child holds the lower centroids
};

struct BoundingHierarchy {
    std::vector<HierarchyNode> nodes; // depth-first; empty for no primitives
    std::vector<int> order; // leaf position -> index into the builder's input
};

// Leaves hold at most maxLeafSize primitives (1 .. 15, the count's bits on the GPU).
constexpr int maxHierarchyLeafSize = 15;

// Builds the hierarchy of `primitives` (each one's bounds): with Embree's builder
// (EmbreeHierarchy.h) from embreeMinimumPrimitives on, with the project's own below that or
// where Embree cannot build it. Throws std::invalid_argument for a leaf size outside
// 1 .. maxHierarchyLeafSize.
BoundingHierarchy buildHierarchy(const std::vector<Bounds> &primitives, int maxLeafSize);

// Below this many primitives the project's builder is as quick as starting Embree's
// threads (a scene's few dozen spheres, a transformed box's twelve triangles), and its
// tree the same from run to run.
constexpr std::size_t embreeMinimumPrimitives = 4096;

// The project's own builder, on one core: binned SAH, 16 bins per axis over the centroids.
// A leaf is made where the SAH finds splitting no cheaper (and the leaf small enough) or
// the centroids cannot be told apart (all at one point: then the range is halved by index,
// so leaves stay small).
BoundingHierarchy buildBinnedSahHierarchy(const std::vector<Bounds> &primitives, int maxLeafSize);

} // namespace rt
