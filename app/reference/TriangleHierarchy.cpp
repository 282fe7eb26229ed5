#include "reference/TriangleHierarchy.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>

namespace rt::reference {

namespace {

// At most 4 triangles a leaf (the SAH may stop splitting sooner): for two meshes of 8e4
// triangles each at 160 x 120, leaves of 2 or 8 were no faster, and the build outweighs the tracing.
constexpr int leafSize = 4;

// The boxes' slack, relative to the size of the coordinates involved. The triangle test
// sees each vertex as v - O rounded (an error of u |v - O| <= u (|v| + |O|), u = 2^-53)
// and the box test rounds (lo - O) / D likewise; 1e-9 of |v| + |O| is some 10^7 times
// either, and costs nothing measurable in boxes a ray needlessly enters.
constexpr double relativeSlack = 1e-9;

double largestMagnitude(const glm::dvec3 &v)
{
    const glm::dvec3 a = glm::abs(v);
    return std::max({a.x, a.y, a.z});
}

// A node's box grown by the slack of its own coordinates (the ray's share is added per ray).
Bounds padded(const Bounds &bounds)
{
    const double padding = relativeSlack * std::max(largestMagnitude(bounds.lo), largestMagnitude(bounds.hi));
    return {bounds.lo - padding, bounds.hi + padding};
}

} // namespace

TriangleHierarchy::TriangleHierarchy(const TriangleList &triangles)
    : m_triangles(triangles)
{
    std::vector<Bounds> bounds(triangles.size());
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        for (const glm::dvec3 &vertex : triangles.vertices(i))
            bounds[i].grow(vertex);
    }
    m_tree = buildHierarchy(bounds, leafSize);
    for (HierarchyNode &node : m_tree.nodes)
        node.bounds = padded(node.bounds);
}

bool TriangleHierarchy::entersNode(const HierarchyNode &node, const Ray &ray, const glm::dvec3 &inverseDirection,
    double rayPadding, double maxDistance) const
{
    // Slab test (Kay and Kajiya 1986). A NaN, from 0 * inf where the ray runs in a slab's
    // bounding plane, leaves the interval as it was: the box is entered, never wrongly missed.
    double near = 0.0, far = maxDistance;
    for (int axis = 0; axis < 3; ++axis) {
        double t0 = (node.bounds.lo[axis] - rayPadding - ray.origin[axis]) * inverseDirection[axis];
        double t1 = (node.bounds.hi[axis] + rayPadding - ray.origin[axis]) * inverseDirection[axis];
        if (t0 > t1)
            std::swap(t0, t1);
        near = t0 > near ? t0 : near;
        far = t1 < far ? t1 : far;
    }
    return near <= far;
}

std::optional<IndexedTriangleHit> TriangleHierarchy::closestHit(const Ray &ray, double maxDistance) const
{
    if (m_tree.nodes.empty())
        return std::nullopt;
    const glm::dvec3 inverseDirection = 1.0 / ray.direction;
    const double rayPadding = relativeSlack * largestMagnitude(ray.origin);

    std::optional<IndexedTriangleHit> nearest;
    double bound = maxDistance;
    std::vector<int> stack {0};
    while (!stack.empty()) {
        const int index = stack.back();
        stack.pop_back();
        const HierarchyNode &node = m_tree.nodes[static_cast<std::size_t>(index)];
        // Boxes entered beyond the nearest hit so far hold nothing nearer (an entry equal to
        // it may hold a tie with a lower index).
        if (!entersNode(node, ray, inverseDirection, rayPadding, bound))
            continue;

        if (node.count > 0) {
            for (int k = node.first; k < node.first + node.count; ++k) {
                const int triangle = m_tree.order[static_cast<std::size_t>(k)];
                const std::optional<TriangleHit> hit
                    = intersectTriangle(ray, m_triangles.vertices(static_cast<std::size_t>(triangle)));
                if (!hit)
                    continue;
                const bool nearer = hit->t < bound || (nearest && hit->t == bound && triangle < nearest->triangle);
                if (nearer) {
                    nearest = IndexedTriangleHit {triangle, *hit};
                    bound = hit->t;
                }
            }
            continue;
        }

        // Inner node: its first child holds the lower centroids on its split axis; the one
        // nearer the ray's start goes on top of the stack.
        const int lower = index + 1;
        const int upper = m_tree.nodes[static_cast<std::size_t>(lower)].skip;
        const bool upperFirst = ray.direction[node.axis] < 0.0;
        stack.push_back(upperFirst ? lower : upper);
        stack.push_back(upperFirst ? upper : lower);
    }
    return nearest;
}

bool TriangleHierarchy::anyHit(const Ray &ray, double maxDistance) const
{
    if (m_tree.nodes.empty())
        return false;
    const glm::dvec3 inverseDirection = 1.0 / ray.direction;
    const double rayPadding = relativeSlack * largestMagnitude(ray.origin);

    std::vector<int> stack {0};
    while (!stack.empty()) {
        const int index = stack.back();
        stack.pop_back();
        const HierarchyNode &node = m_tree.nodes[static_cast<std::size_t>(index)];
        if (!entersNode(node, ray, inverseDirection, rayPadding, maxDistance))
            continue;
        if (node.count > 0) {
            for (int k = node.first; k < node.first + node.count; ++k) {
                const int triangle = m_tree.order[static_cast<std::size_t>(k)];
                const std::optional<TriangleHit> hit
                    = intersectTriangle(ray, m_triangles.vertices(static_cast<std::size_t>(triangle)));
                if (hit && hit->t < maxDistance)
                    return true;
            }
            continue;
        }
        stack.push_back(index + 1);
        stack.push_back(m_tree.nodes[static_cast<std::size_t>(index) + 1].skip);
    }
    return false;
}

} // namespace rt::reference
