// The scene's bounding hierarchy: one subtree per kind of object (spheres, bounded
// planes, axis-aligned boxes, triangles), chained one after the other in the
// stackless layout of BoundingHierarchy, so every leaf holds objects of one kind and
// the shader tests a leaf with that kind's intersection routine only.
#pragma once

#include "hierarchy/BoundingHierarchy.h"
#include "scene/Scene.h"
#include "scene/TracedTriangles.h"

#include <vector>

namespace rt {

// A leaf's kind of object (HierarchyNode::kind), as glsl.frag's hierarchy.glsl reads it.
enum class PrimitiveKind : int { Sphere = 0, Plane = 1, Box = 2, Triangle = 3 };

// Primitives per leaf: measured fastest on llvmpipe for the scaling scenes
// (docs/performance.md, "The bounding hierarchy").
constexpr int sceneLeafSize = 4;

struct SceneHierarchy {
    std::vector<HierarchyNode> nodes; // depth-first, the kinds' subtrees chained by skip
    // Leaf position -> index into scene.spheres / planes / boxes, or triangles below: a
    // leaf's primitives are spheres[sphereOrder[first + k]] for k < count (for a sphere
    // leaf), and so on. Only axis-aligned boxes are in boxOrder: a box with a transform is
    // traced as its twelve triangles.
    std::vector<int> sphereOrder, planeOrder, boxOrder, triangleOrder;
    // The scene's traced triangles (meshes', then transformed boxes'), made once with the
    // tree: they do not move, and a camera move only re-packs them.
    TracedTriangleList triangles;
};

Bounds sphereBounds(const Sphere &sphere);
Bounds planeBounds(const Plane &plane);
Bounds boxBounds(const Box &box); // an axis-aligned box's
Bounds triangleBounds(const TracedTriangle &triangle);
Bounds triangleBounds(const std::array<glm::dvec3, 3> &vertices);

// A choice of kinds of object: those the hierarchy holds (the others are the shader's
// brute-force loops' job), or those packed for the loops. Triangles have no loop: they
// are always in the hierarchy (a kind with thousands of members in most scenes).
struct ObjectKinds {
    bool spheres = true, planes = true, boxes = true;
};

SceneHierarchy buildSceneHierarchy(const Scene &scene, ObjectKinds kinds = {}, int leafSize = sceneLeafSize);

// Whether a tree built over `built`'s objects is the one `next` would get: the same spheres,
// planes and boxes where they are and as large, and the same meshes' triangles (both
// scenes share them: TriangleList::sharesDataWith, as a reload whose meshes' files and
// transforms did not change gets them from the loader). Materials, lights, the camera and
// the rest may differ: a reload that edits a light or a material keeps the tree.
bool sameShapes(const Scene &built, const Scene &next);
// The same, and every object with the same material: the packed objects are the same too
// (for a camera at the same place).
bool sameObjects(const Scene &built, const Scene &next);

// The same tree with every node's bounds recomputed, bottom up, from the objects as they
// are now in scene (moved spheres; triangles as the tree holds them): a leaf's from its objects, an inner node's from
// its two children. The topology and the leaf order stay, so the tree stays correct (every object inside its leaf's and
// its ancestors' bounds) though no longer SAH-optimal; a moving scene refits it each frame instead of rebuilding. scene
// must be the one the hierarchy was built for, up to where its objects are.
void refitSceneHierarchy(SceneHierarchy &hierarchy, const Scene &scene);

} // namespace rt
