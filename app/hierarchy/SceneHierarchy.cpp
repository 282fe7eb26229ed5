#include "hierarchy/SceneHierarchy.h"

namespace rt {

Bounds sphereBounds(const Sphere &sphere)
{
    Bounds b;
    b.grow(sphere.center - glm::dvec3(sphere.radius));
    b.grow(sphere.center + glm::dvec3(sphere.radius));
    return b;
}

Bounds planeBounds(const Plane &plane)
{
    Bounds b;
    b.grow(plane.point);
    b.grow(plane.point + plane.width);
    b.grow(plane.point + plane.height);
    b.grow(plane.point + plane.width + plane.height);
    return b;
}

Bounds boxBounds(const Box &box)
{
    Bounds b;
    b.grow(box.min);
    b.grow(box.max);
    return b;
}

Bounds triangleBounds(const TracedTriangle &triangle)
{
    Bounds b;
    for (const glm::dvec3 &vertex : triangle.vertices)
        b.grow(vertex);
    return b;
}

namespace {

// Appends the subtree over objects' bounds (of the given kind) and returns its leaf order:
// leaf position -> index into objects.
template<typename Object>
std::vector<int> appendSubtree(SceneHierarchy &scene, const std::vector<Object> &objects,
    Bounds (*boundsOf)(const Object &), PrimitiveKind kind, int leafSize)
{
    std::vector<Bounds> bounds;
    bounds.reserve(objects.size());
    for (const Object &object : objects)
        bounds.push_back(boundsOf(object));
    BoundingHierarchy subtree = buildHierarchy(bounds, leafSize);
    if (subtree.nodes.empty())
        return {};
    const int offset = static_cast<int>(scene.nodes.size());
    // The previous subtree's end (-1) now leads here.
    for (HierarchyNode &node : scene.nodes) {
        if (node.skip < 0)
            node.skip = offset;
    }
    for (HierarchyNode node : subtree.nodes) {
        node.skip = node.skip < 0 ? -1 : node.skip + offset;
        node.kind = static_cast<int>(kind);
        scene.nodes.push_back(node);
    }
    return std::move(subtree.order);
}

void layOutOctants(SceneHierarchy &hierarchy)
{
    hierarchy.octantLayouts.clear();
    hierarchy.octantLayouts.reserve(directionOctants * hierarchy.nodes.size());
    for (int octant = 0; octant < directionOctants; ++octant) {
        const std::vector<HierarchyNode> layout = orderedForOctant(hierarchy.nodes, octant);
        hierarchy.octantLayouts.insert(hierarchy.octantLayouts.end(), layout.begin(), layout.end());
    }
}

} // namespace

SceneHierarchy buildSceneHierarchy(const Scene &scene, ObjectKinds kinds, int leafSize)
{
    SceneHierarchy hierarchy;
    if (kinds.spheres)
        hierarchy.sphereOrder = appendSubtree(hierarchy, scene.spheres, sphereBounds, PrimitiveKind::Sphere, leafSize);
    if (kinds.planes)
        hierarchy.planeOrder = appendSubtree(hierarchy, scene.planes, planeBounds, PrimitiveKind::Plane, leafSize);
    if (kinds.boxes) {
        // The axis-aligned boxes only; their order maps back to scene.boxes.
        std::vector<Box> axisAligned;
        std::vector<int> sceneIndex;
        for (std::size_t b = 0; b < scene.boxes.size(); ++b) {
            if (!tracedAsTriangles(scene.boxes[b])) {
                axisAligned.push_back(scene.boxes[b]);
                sceneIndex.push_back(static_cast<int>(b));
            }
        }
        hierarchy.boxOrder = appendSubtree(hierarchy, axisAligned, boxBounds, PrimitiveKind::Box, leafSize);
        for (int &index : hierarchy.boxOrder)
            index = sceneIndex[static_cast<std::size_t>(index)];
    }
    hierarchy.triangles = tracedTriangles(scene);
    hierarchy.triangleOrder
        = appendSubtree(hierarchy, hierarchy.triangles, triangleBounds, PrimitiveKind::Triangle, leafSize);
    layOutOctants(hierarchy);
    return hierarchy;
}

namespace {

Bounds leafBounds(const HierarchyNode &leaf, const SceneHierarchy &hierarchy, const Scene &scene)
{
    Bounds bounds;
    for (int k = 0; k < leaf.count; ++k) {
        const std::size_t position = static_cast<std::size_t>(leaf.first) + static_cast<std::size_t>(k);
        switch (static_cast<PrimitiveKind>(leaf.kind)) {
        case PrimitiveKind::Sphere:
            bounds.grow(sphereBounds(scene.spheres.at(static_cast<std::size_t>(hierarchy.sphereOrder.at(position)))));
            break;
        case PrimitiveKind::Plane:
            bounds.grow(planeBounds(scene.planes.at(static_cast<std::size_t>(hierarchy.planeOrder.at(position)))));
            break;
        case PrimitiveKind::Box:
            bounds.grow(boxBounds(scene.boxes.at(static_cast<std::size_t>(hierarchy.boxOrder.at(position)))));
            break;
        case PrimitiveKind::Triangle:
            bounds.grow(
                triangleBounds(hierarchy.triangles.at(static_cast<std::size_t>(hierarchy.triangleOrder.at(position)))));
            break;
        }
    }
    return bounds;
}

} // namespace

void refitSceneHierarchy(SceneHierarchy &hierarchy, const Scene &scene)
{
    std::vector<HierarchyNode> &nodes = hierarchy.nodes;
    // Depth-first order puts every child after its parent: a walk from the back meets
    // the children first. An inner node's children are the next node and that one's skip.
    for (std::size_t i = nodes.size(); i-- > 0;) {
        HierarchyNode &node = nodes[i];
        if (node.count > 0) {
            node.bounds = leafBounds(node, hierarchy, scene);
            continue;
        }
        const HierarchyNode &lower = nodes.at(i + 1);
        Bounds bounds = lower.bounds;
        bounds.grow(nodes.at(static_cast<std::size_t>(lower.skip)).bounds);
        node.bounds = bounds;
    }
    layOutOctants(hierarchy);
}

} // namespace rt
