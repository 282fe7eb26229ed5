// A ray of the reference tracer: origin, unit direction and the points along it.
#pragma once

#include <glm/vec3.hpp>

namespace rt::reference {

struct Ray {
    glm::dvec3 origin {0.0};
    glm::dvec3 direction {0.0, 0.0, -1.0}; // unit length wherever the tracer makes a ray

    glm::dvec3 at(double t) const { return origin + t * direction; }
};

} // namespace rt::reference
