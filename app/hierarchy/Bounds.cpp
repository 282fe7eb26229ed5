#include "hierarchy/Bounds.h"

#include <glm/common.hpp>

namespace rt {

void Bounds::grow(const glm::dvec3 &point)
{
    lo = glm::min(lo, point);
    hi = glm::max(hi, point);
}

void Bounds::grow(const Bounds &other)
{
    lo = glm::min(lo, other.lo);
    hi = glm::max(hi, other.hi);
}

double Bounds::halfArea() const
{
    if (empty())
        return 0.0;
    const glm::dvec3 e = hi - lo;
    return e.x * e.y + e.y * e.z + e.z * e.x;
}

bool Bounds::contains(const Bounds &other) const
{
    return other.empty()
        || (lo.x <= other.lo.x && lo.y <= other.lo.y && lo.z <= other.lo.z && hi.x >= other.hi.x && hi.y >= other.hi.y
            && hi.z >= other.hi.z);
}

} // namespace rt
