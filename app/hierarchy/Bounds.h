// Axis-aligned bounds in double precision, the unit the bounding hierarchy is made of.
#pragma once

#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include <limits>

namespace rt {

struct Bounds {
    // Empty: growing it by anything gives that thing's bounds.
    glm::dvec3 lo {std::numeric_limits<double>::infinity()};
    glm::dvec3 hi {-std::numeric_limits<double>::infinity()};

    // Inline: the hierarchy's build calls these once per primitive per level (a million
    // triangles: some 10^8 calls).
    void grow(const glm::dvec3 &point)
    {
        lo = glm::min(lo, point);
        hi = glm::max(hi, point);
    }
    void grow(const Bounds &other)
    {
        lo = glm::min(lo, other.lo);
        hi = glm::max(hi, other.hi);
    }
    bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
    glm::dvec3 centroid() const { return 0.5 * (lo + hi); }
    // Half the surface area (the SAH only compares areas); 0 for empty bounds.
    double halfArea() const
    {
        if (empty())
            return 0.0;
        const glm::dvec3 e = hi - lo;
        return e.x * e.y + e.y * e.z + e.z * e.x;
    }
    bool contains(const Bounds &other) const;
};

} // namespace rt
