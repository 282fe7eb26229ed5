#include "hierarchy/SceneHierarchy.h"

#include <algorithm>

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

Bounds triangleBounds(const std::array<glm::dvec3, 3> &vertices)
{
    Bounds b;
    for (const glm::dvec3 &vertex : vertices)
        b.grow(vertex);
    return b;
}

Bounds triangleBounds(const TracedTriangle &triangle)
{
    return triangleBounds(triangle.vertices);
}

namespace {

// Appends the subtree over the primitives' bounds (of the given kind) and returns its leaf
// order: leaf position -> index into them.
std::vector<int> appendSubtree(
    SceneHierarchy &scene, const std::vector<Bounds> &bounds, PrimitiveKind kind, int leafSize)
{
    BoundingHierarchy subtree = buildHierarchy(bounds, leafSize);
    if (subtree.nodes.empty())
        return {};
    const int offset = static_cast<int>(scene.nodes.size());
    // The previous subtree's end (-1) now leads here.
    for (HierarchyNode &node : scene.nodes) {
        if (node.skip < 0)
            node.skip = offset;
    }
    for (HierarchyNode &node : subtree.nodes) {
        node.skip = node.skip < 0 ? -1 : node.skip + offset;
        node.kind = static_cast<int>(kind);
    }
    // The first subtree (a mesh's million triangles, often the only one) is taken as it is.
    if (scene.nodes.empty())
        scene.nodes = std::move(subtree.nodes);
    else
        scene.nodes.insert(scene.nodes.end(), subtree.nodes.begin(), subtree.nodes.end());
    return std::move(subtree.order);
}

template<typename Object>
std::vector<int> appendSubtree(SceneHierarchy &scene, const std::vector<Object> &objects,
    Bounds (*boundsOf)(const Object &), PrimitiveKind kind, int leafSize)
{
    std::vector<Bounds> bounds;
    bounds.reserve(objects.size());
    for (const Object &object : objects)
        bounds.push_back(boundsOf(object));
    return appendSubtree(scene, bounds, kind, leafSize);
}

std::vector<int> appendTriangleSubtree(SceneHierarchy &scene, int leafSize)
{
    std::vector<Bounds> bounds(scene.triangles.size());
    for (std::size_t i = 0; i < bounds.size(); ++i)
        bounds[i] = triangleBounds(scene.triangles.vertices(i));
    return appendSubtree(scene, bounds, PrimitiveKind::Triangle, leafSize);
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
    hierarchy.triangles = TracedTriangleList(scene);
    hierarchy.triangleOrder = appendTriangleSubtree(hierarchy, leafSize);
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
            bounds.grow(triangleBounds(
                hierarchy.triangles.vertices(static_cast<std::size_t>(hierarchy.triangleOrder.at(position)))));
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
}

bool sameShapes(const Scene &built, const Scene &next)
{
    const auto sameSphere
        = [](const Sphere &a, const Sphere &b) { return a.center == b.center && a.radius == b.radius; };
    const auto samePlane = [](const Plane &a, const Plane &b) {
        return a.point == b.point && a.width == b.width && a.height == b.height;
    };
    const auto sameBox = [](const Box &a, const Box &b) {
        const bool sameTransform = a.transform.has_value() == b.transform.has_value()
            && (!a.transform
                || (a.transform->linear == b.transform->linear
                    && a.transform->translation == b.transform->translation));
        return a.min == b.min && a.max == b.max && sameTransform;
    };
    const auto sameMesh = [](const Mesh &a, const Mesh &b) {
        return a.firstTriangle == b.firstTriangle && a.triangleCount == b.triangleCount;
    };
    const bool sameTriangles
        = built.triangles.empty() ? next.triangles.empty() : built.triangles.sharesDataWith(next.triangles);
    return sameTriangles
        && std::equal(built.spheres.begin(), built.spheres.end(), next.spheres.begin(), next.spheres.end(), sameSphere)
        && std::equal(built.planes.begin(), built.planes.end(), next.planes.begin(), next.planes.end(), samePlane)
        && std::equal(built.boxes.begin(), built.boxes.end(), next.boxes.begin(), next.boxes.end(), sameBox)
        && std::equal(built.meshes.begin(), built.meshes.end(), next.meshes.begin(), next.meshes.end(), sameMesh);
}

bool sameObjects(const Scene &built, const Scene &next)
{
    const auto materialOf = [](const auto &object) { return object.material; };
    const auto sameMaterials = [&](const auto &a, const auto &b) {
        return std::equal(a.begin(), a.end(), b.begin(), b.end(),
            [&](const auto &x, const auto &y) { return materialOf(x) == materialOf(y); });
    };
    return sameShapes(built, next) && sameMaterials(built.spheres, next.spheres)
        && sameMaterials(built.planes, next.planes) && sameMaterials(built.boxes, next.boxes)
        && sameMaterials(built.meshes, next.meshes);
}

} // namespace rt
