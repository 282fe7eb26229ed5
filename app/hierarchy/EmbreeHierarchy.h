// The bounding hierarchy built by Embree's BVH builder (rtcBuildBVH, Embree 3): binned SAH
// over the primitives' bounds, on every core, into nodes of our own (two children, leaves
// of at most maxLeafSize), then laid out depth first with skip links as BoundingHierarchy
// lays out its own. Embree sees float bounds; every node's bounds are then recomputed in
// double from the primitives' own (Bounds), so a node contains its primitives exactly as
// the project's builder's do.
#pragma once

#include "hierarchy/BoundingHierarchy.h"

#include <optional>
#include <vector>

namespace rt {

// The hierarchy, or nothing where Embree could not build it (no device, out of memory, or
// its depth limit reached on a pathological input): the caller then builds its own.
std::optional<BoundingHierarchy> buildHierarchyWithEmbree(const std::vector<Bounds> &primitives, int maxLeafSize);

} // namespace rt
