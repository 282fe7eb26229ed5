#include "hierarchy/BoundingHierarchy.h"

#include "hierarchy/EmbreeHierarchy.h"

#include <algorithm>
#include <array>
#include <optional>
#include <stdexcept>

namespace rt {

namespace {

constexpr int binCount = 16;
// The SAH's cost of a node visit against one primitive test. Both are a slab test or
// about as long on this shader (hierarchy.glsl), so equal (measured: docs/performance.md).
constexpr double traversalCost = 1.0;
constexpr double intersectionCost = 1.0;
// Past this depth ranges are halved by index: the SAH can peel one primitive at a time
// off a pathological input, and the depth bounds the builder's recursion.
constexpr int maxSahDepth = 48;

struct Split {
    int axis = -1;
    int bin = 0; // primitives in bins [0, bin] go left
    double cost = 0.0;
};

class Builder {
public:
    Builder(const std::vector<Bounds> &primitives, int maxLeafSize)
        : m_primitives(primitives)
        , m_maxLeafSize(maxLeafSize)
    {
        m_centroids.reserve(primitives.size());
        for (const Bounds &b : primitives)
            m_centroids.push_back(b.centroid());
        m_hierarchy.order.resize(primitives.size());
        for (std::size_t i = 0; i < primitives.size(); ++i)
            m_hierarchy.order[i] = static_cast<int>(i);
        m_hierarchy.nodes.reserve(2 * primitives.size() / static_cast<std::size_t>(maxLeafSize) + 1);
    }

    BoundingHierarchy build()
    {
        if (!m_primitives.empty())
            buildRange(0, static_cast<int>(m_primitives.size()), 0);
        const int end = static_cast<int>(m_hierarchy.nodes.size());
        for (HierarchyNode &node : m_hierarchy.nodes) {
            if (node.skip == end)
                node.skip = -1;
        }
        return std::move(m_hierarchy);
    }

private:
    // Appends the subtree of order[begin, end) in depth-first order.
    void buildRange(int begin, int end, int depth)
    {
        const int index = static_cast<int>(m_hierarchy.nodes.size());
        m_hierarchy.nodes.emplace_back();
        Bounds bounds, centroidBounds;
        for (int i = begin; i < end; ++i) {
            bounds.grow(m_primitives[static_cast<std::size_t>(order(i))]);
            centroidBounds.grow(centroid(i));
        }
        m_hierarchy.nodes[static_cast<std::size_t>(index)].bounds = bounds;
        const int count = end - begin;
        const int middle = count > 1 ? partition(begin, end, depth, bounds, centroidBounds) : begin;
        m_hierarchy.nodes[static_cast<std::size_t>(index)].axis = m_lastAxis;
        if (middle == begin) {
            HierarchyNode &leaf = m_hierarchy.nodes[static_cast<std::size_t>(index)];
            leaf.first = begin;
            leaf.count = count;
        } else {
            buildRange(begin, middle, depth + 1);
            buildRange(middle, end, depth + 1);
        }
        m_hierarchy.nodes[static_cast<std::size_t>(index)].skip = static_cast<int>(m_hierarchy.nodes.size());
    }

    // Reorders order[begin, end) into two children and returns where the second starts,
    // or begin for a leaf.
    int partition(int begin, int end, int depth, const Bounds &bounds, const Bounds &centroidBounds)
    {
        const int count = end - begin;
        const glm::dvec3 extent = centroidBounds.hi - centroidBounds.lo;
        const bool separable = extent.x > 0.0 || extent.y > 0.0 || extent.z > 0.0;
        const Split split = separable && depth < maxSahDepth ? bestSplit(begin, end, bounds, centroidBounds) : Split {};
        const double leafCost = intersectionCost * count;
        if (count <= m_maxLeafSize && (split.axis < 0 || split.cost >= leafCost))
            return begin;
        if (split.axis < 0)
            return halveByIndex(begin, end, extent);
        m_lastAxis = split.axis;
        const double lo = centroidBounds.lo[split.axis];
        const double scale = binCount / extent[split.axis];
        const auto goesLeft = [&](int primitive) {
            return binOf(m_centroids[static_cast<std::size_t>(primitive)][split.axis], lo, scale) <= split.bin;
        };
        const auto middle
            = std::partition(m_hierarchy.order.begin() + begin, m_hierarchy.order.begin() + end, goesLeft);
        return static_cast<int>(middle - m_hierarchy.order.begin());
    }

    // The SAH's cheapest plane between bins on any axis; axis -1 when every plane leaves
    // one side empty.
    Split bestSplit(int begin, int end, const Bounds &bounds, const Bounds &centroidBounds) const
    {
        Split best;
        const double parentArea = std::max(bounds.halfArea(), 1e-300);
        // The three axes' bins filled in one pass over the primitives (each primitive's
        // bounds and centroid read once, not once per axis), then swept axis by axis.
        std::array<bool, 3> usable {};
        std::array<double, 3> scale {};
        for (int axis = 0; axis < 3; ++axis) {
            const double extent = centroidBounds.hi[axis] - centroidBounds.lo[axis];
            usable[static_cast<std::size_t>(axis)] = extent > 0.0;
            scale[static_cast<std::size_t>(axis)] = extent > 0.0 ? binCount / extent : 0.0;
        }
        std::array<std::array<Bounds, binCount>, 3> binBounds;
        std::array<std::array<int, binCount>, 3> binCounts {};
        for (int i = begin; i < end; ++i) {
            const Bounds &primitive = m_primitives[static_cast<std::size_t>(order(i))];
            const glm::dvec3 &c = centroid(i);
            for (std::size_t axis = 0; axis < 3; ++axis) {
                if (!usable[axis])
                    continue;
                const auto bin = static_cast<std::size_t>(
                    binOf(c[static_cast<int>(axis)], centroidBounds.lo[static_cast<int>(axis)], scale[axis]));
                binBounds[axis][bin].grow(primitive);
                ++binCounts[axis][bin];
            }
        }
        for (std::size_t axis = 0; axis < 3; ++axis) {
            if (!usable[axis])
                continue;
            // Areas and counts right of each plane, swept from the right.
            std::array<double, binCount> rightArea {};
            std::array<int, binCount> rightCount {};
            Bounds right;
            int rightTotal = 0;
            for (std::size_t bin = binCount - 1; bin > 0; --bin) {
                right.grow(binBounds[axis][bin]);
                rightTotal += binCounts[axis][bin];
                rightArea[bin] = right.halfArea();
                rightCount[bin] = rightTotal;
            }
            Bounds left;
            int leftTotal = 0;
            for (std::size_t bin = 0; bin < binCount - 1; ++bin) {
                left.grow(binBounds[axis][bin]);
                leftTotal += binCounts[axis][bin];
                const int rightOf = rightCount[bin + 1];
                if (leftTotal == 0 || rightOf == 0)
                    continue;
                const double cost = traversalCost
                    + intersectionCost * (left.halfArea() * leftTotal + rightArea[bin + 1] * rightOf) / parentArea;
                if (best.axis < 0 || cost < best.cost)
                    best = {static_cast<int>(axis), static_cast<int>(bin), cost};
            }
        }
        return best;
    }

    // Centroids that cannot be told apart (or a pathologically deep SAH): two halves by
    // index along the widest axis, so the leaves still hold at most maxLeafSize.
    int halveByIndex(int begin, int end, const glm::dvec3 &extent)
    {
        const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
        m_lastAxis = axis;
        const int middle = begin + (end - begin) / 2;
        std::nth_element(m_hierarchy.order.begin() + begin, m_hierarchy.order.begin() + middle,
            m_hierarchy.order.begin() + end, [&](int a, int b) {
                return m_centroids[static_cast<std::size_t>(a)][axis] < m_centroids[static_cast<std::size_t>(b)][axis];
            });
        return middle;
    }

    static int binOf(double value, double lo, double scale)
    {
        return std::clamp(static_cast<int>((value - lo) * scale), 0, binCount - 1);
    }

    int order(int position) const { return m_hierarchy.order[static_cast<std::size_t>(position)]; }
    const glm::dvec3 &centroid(int position) const { return m_centroids[static_cast<std::size_t>(order(position))]; }

    const std::vector<Bounds> &m_primitives;
    const int m_maxLeafSize;
    int m_lastAxis = 0; // the axis partition split on
    std::vector<glm::dvec3> m_centroids;
    BoundingHierarchy m_hierarchy;
};

} // namespace

namespace {

void checkLeafSize(int maxLeafSize)
{
    if (maxLeafSize < 1 || maxLeafSize > maxHierarchyLeafSize)
        throw std::invalid_argument(
            "hierarchy leaves hold 1 to " + std::to_string(maxHierarchyLeafSize) + " primitives");
}

} // namespace

BoundingHierarchy buildBinnedSahHierarchy(const std::vector<Bounds> &primitives, int maxLeafSize)
{
    checkLeafSize(maxLeafSize);
    return Builder(primitives, maxLeafSize).build();
}

BoundingHierarchy buildHierarchy(const std::vector<Bounds> &primitives, int maxLeafSize)
{
    checkLeafSize(maxLeafSize);
    if (primitives.size() >= embreeMinimumPrimitives) {
        if (std::optional<BoundingHierarchy> built = buildHierarchyWithEmbree(primitives, maxLeafSize))
            return std::move(*built);
    }
    return Builder(primitives, maxLeafSize).build();
}

} // namespace rt
