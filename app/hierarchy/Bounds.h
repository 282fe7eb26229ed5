// Axis-aligned bounds in double precision, the unit the bounding hierarchy is made of.
#pragma once

#include <glm/vec3.hpp>

#include <limits>

namespace rt {

struct Bounds {
    // Empty: growing it by anything gives that thing's bounds.
    glm::dvec3 lo {std::numeric_limits<double>::infinity()};
    glm::dvec3 hi {-std::numeric_limits<double>::infinity()};

    void grow(const glm::dvec3 &point);
    void grow(const Bounds &other);
    bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
    glm::dvec3 centroid() const { return 0.5 * (lo + hi); }
    // Half the surface area (the SAH only compares areas); 0 for empty bounds.
    double halfArea() const;
    bool contains(const Bounds &other) const;
};

} // namespace rt
