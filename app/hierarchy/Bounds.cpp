#include "hierarchy/Bounds.h"

namespace rt {

bool Bounds::contains(const Bounds &other) const
{
    return other.empty()
        || (lo.x <= other.lo.x && lo.y <= other.lo.y && lo.z <= other.lo.z && hi.x >= other.hi.x && hi.y >= other.hi.y
            && hi.z >= other.hi.z);
}

} // namespace rt
