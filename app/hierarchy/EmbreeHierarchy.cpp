#include "hierarchy/EmbreeHierarchy.h"

#include <embree3/rtcore.h>

#include <array>
#include <atomic>
#include <cstddef>
#include <cstring>

namespace rt {

namespace {

// Embree's tree in its thread-local memory, freed with the RTCBVH.
struct BuiltNode {
    bool leaf = false;
};
struct BuiltInner : BuiltNode {
    std::array<const BuiltNode *, 2> children {};
};
struct BuiltLeaf : BuiltNode {
    unsigned count = 0;
    std::array<unsigned, maxHierarchyLeafSize> primitives {};
};

// Counts the nodes Embree makes (userPtr), so that the layout is allocated once.
using NodeCount = std::atomic<std::size_t>;

void *createInner(RTCThreadLocalAllocator allocator, unsigned int, void *count)
{
    static_cast<NodeCount *>(count)->fetch_add(1, std::memory_order_relaxed);
    void *memory = rtcThreadLocalAlloc(allocator, sizeof(BuiltInner), alignof(BuiltInner));
    return new (memory) BuiltInner();
}

void setChildren(void *node, void **children, unsigned int count, void *)
{
    auto *inner = static_cast<BuiltInner *>(node);
    for (unsigned int i = 0; i < count && i < 2; ++i)
        inner->children[i] = static_cast<const BuiltNode *>(children[i]);
}

// The double bounds are recomputed from the primitives after the build: Embree's float
// ones are only its SAH's business.
void setBounds(void *, const RTCBounds **, unsigned int, void *)
{
}

void *createLeaf(RTCThreadLocalAllocator allocator, const RTCBuildPrimitive *primitives, size_t count, void *nodes)
{
    static_cast<NodeCount *>(nodes)->fetch_add(1, std::memory_order_relaxed);
    void *memory = rtcThreadLocalAlloc(allocator, sizeof(BuiltLeaf), alignof(BuiltLeaf));
    auto *leaf = new (memory) BuiltLeaf();
    leaf->leaf = true;
    leaf->count = static_cast<unsigned>(count);
    for (size_t i = 0; i < count && i < leaf->primitives.size(); ++i)
        leaf->primitives[i] = primitives[i].primID;
    return leaf;
}

// Embree's tree laid out depth first, first child first, with skip links and double bounds.
class DepthFirstLayout {
public:
    DepthFirstLayout(const std::vector<Bounds> &primitives, BoundingHierarchy &out)
        : m_primitives(primitives)
        , m_out(out)
    {
    }

    // False where the tree is not what was asked for (a leaf too large, a missing child).
    bool append(const BuiltNode *node, int maxLeafSize)
    {
        if (!node)
            return false;
        const int index = static_cast<int>(m_out.nodes.size());
        m_out.nodes.emplace_back();
        Bounds bounds;
        if (node->leaf) {
            const auto *leaf = static_cast<const BuiltLeaf *>(node);
            if (leaf->count < 1 || leaf->count > static_cast<unsigned>(maxLeafSize))
                return false;
            HierarchyNode &out = m_out.nodes[static_cast<std::size_t>(index)];
            out.first = static_cast<int>(m_out.order.size());
            out.count = static_cast<int>(leaf->count);
            for (unsigned k = 0; k < leaf->count; ++k) {
                m_out.order.push_back(static_cast<int>(leaf->primitives[k]));
                bounds.grow(m_primitives[leaf->primitives[k]]);
            }
        } else {
            const auto *inner = static_cast<const BuiltInner *>(node);
            const int lower = index + 1;
            if (!append(inner->children[0], maxLeafSize))
                return false;
            const int upper = static_cast<int>(m_out.nodes.size());
            if (!append(inner->children[1], maxLeafSize))
                return false;
            const Bounds &a = m_out.nodes[static_cast<std::size_t>(lower)].bounds;
            const Bounds &b = m_out.nodes[static_cast<std::size_t>(upper)].bounds;
            bounds = a;
            bounds.grow(b);
            // The axis along which the children's centres lie farthest apart.
            const glm::dvec3 apart = glm::abs(b.centroid() - a.centroid());
            m_out.nodes[static_cast<std::size_t>(index)].axis
                = apart.x >= apart.y && apart.x >= apart.z ? 0 : (apart.y >= apart.z ? 1 : 2);
        }
        HierarchyNode &out = m_out.nodes[static_cast<std::size_t>(index)];
        out.bounds = bounds;
        out.skip = static_cast<int>(m_out.nodes.size());
        return true;
    }

private:
    const std::vector<Bounds> &m_primitives;
    BoundingHierarchy &m_out;
};

// One device for the process: it starts Embree's threads once.
RTCDevice embreeDevice()
{
    static const RTCDevice device = rtcNewDevice(nullptr);
    return device;
}

} // namespace

std::optional<BoundingHierarchy> buildHierarchyWithEmbree(const std::vector<Bounds> &primitives, int maxLeafSize)
{
    BoundingHierarchy hierarchy;
    if (primitives.empty())
        return hierarchy;
    const RTCDevice device = embreeDevice();
    if (!device)
        return std::nullopt;
    std::vector<RTCBuildPrimitive> input(primitives.size());
    for (std::size_t i = 0; i < primitives.size(); ++i) {
        const Bounds &b = primitives[i];
        input[i] = {static_cast<float>(b.lo.x), static_cast<float>(b.lo.y), static_cast<float>(b.lo.z), 0,
            static_cast<float>(b.hi.x), static_cast<float>(b.hi.y), static_cast<float>(b.hi.z),
            static_cast<unsigned>(i)};
    }
    const RTCBVH bvh = rtcNewBVH(device);
    if (!bvh)
        return std::nullopt;
    RTCBuildArguments arguments = rtcDefaultBuildArguments();
    arguments.buildQuality = RTC_BUILD_QUALITY_MEDIUM; // binned SAH, no spatial splits
    arguments.maxBranchingFactor = 2;
    arguments.maxDepth = 64;
    arguments.maxLeafSize = static_cast<unsigned>(maxLeafSize);
    // Equal costs for a node visit and a primitive test, as the project's builder has them
    // (docs/performance.md).
    arguments.traversalCost = 1.0f;
    arguments.intersectionCost = 1.0f;
    arguments.bvh = bvh;
    arguments.primitives = input.data();
    arguments.primitiveCount = input.size();
    arguments.primitiveArrayCapacity = input.size();
    arguments.createNode = createInner;
    arguments.setNodeChildren = setChildren;
    arguments.setNodeBounds = setBounds;
    arguments.createLeaf = createLeaf;
    NodeCount nodeCount {0};
    arguments.userPtr = &nodeCount;
    const auto *root = static_cast<const BuiltNode *>(rtcBuildBVH(&arguments));
    bool laidOut = false;
    if (root && rtcGetDeviceError(device) == RTC_ERROR_NONE) {
        hierarchy.nodes.reserve(nodeCount.load());
        hierarchy.order.reserve(primitives.size());
        laidOut = DepthFirstLayout(primitives, hierarchy).append(root, maxLeafSize)
            && hierarchy.order.size() == primitives.size();
    }
    rtcReleaseBVH(bvh);
    if (!laidOut)
        return std::nullopt;
    const int end = static_cast<int>(hierarchy.nodes.size());
    for (HierarchyNode &node : hierarchy.nodes) {
        if (node.skip == end)
            node.skip = -1;
    }
    return hierarchy;
}

} // namespace rt
