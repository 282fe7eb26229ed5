#include "scene/Scene.h"

namespace rt {

std::array<Plane, 6> boxFaces(const Box &box)
{
    const glm::dvec3 lo = box.min, hi = box.max;
    const glm::dvec3 size = hi - lo;
    const glm::dvec3 dx {size.x, 0, 0}, dy {0, size.y, 0}, dz {0, 0, size.z};
    // Each face's width x height points out of the box.
    return {{
        {lo, dz, dy, box.material}, // -X: z x y = -x
        {glm::dvec3(hi.x, lo.y, lo.z), dy, dz, box.material}, // +X: y x z = +x
        {lo, dx, dz, box.material}, // -Y: x x z = -y
        {glm::dvec3(lo.x, hi.y, lo.z), dz, dx, box.material}, // +Y: z x x = +y
        {lo, dy, dx, box.material}, // -Z: y x x = -z
        {glm::dvec3(lo.x, lo.y, hi.z), dx, dy, box.material}, // +Z: x x y = +z
    }};
}

} // namespace rt
