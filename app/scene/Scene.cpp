#include "scene/Scene.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <utility>

namespace rt {

glm::dvec3 transformPoint(const Transform &transform, const glm::dvec3 &point)
{
    return transform.linear * point + transform.translation;
}

glm::dvec3 transformVector(const Transform &transform, const glm::dvec3 &vector)
{
    return transform.linear * vector;
}

glm::dvec3 transformNormal(const Transform &transform, const glm::dvec3 &normal)
{
    return glm::normalize(glm::transpose(glm::inverse(transform.linear)) * normal);
}

bool mirrors(const Transform &transform)
{
    return glm::determinant(transform.linear) < 0.0;
}

std::array<Plane, 6> boxFaces(const Box &box)
{
    const glm::dvec3 lo = box.min, hi = box.max;
    const glm::dvec3 size = hi - lo;
    const glm::dvec3 dx {size.x, 0, 0}, dy {0, size.y, 0}, dz {0, 0, size.z};
    // Each face's width x height points out of the box.
    std::array<Plane, 6> faces {{
        {lo, dz, dy, box.material}, // -X: z x y = -x
        {glm::dvec3(hi.x, lo.y, lo.z), dy, dz, box.material}, // +X: y x z = +x
        {lo, dx, dz, box.material}, // -Y: x x z = -y
        {glm::dvec3(lo.x, hi.y, lo.z), dz, dx, box.material}, // +Y: z x x = +y
        {lo, dy, dx, box.material}, // -Z: y x x = -z
        {glm::dvec3(lo.x, lo.y, hi.z), dx, dy, box.material}, // +Z: x x y = +z
    }};
    if (!box.transform)
        return faces;
    // An affine map takes each face (a parallelogram) to a parallelogram. A mirroring one
    // turns width x height inward, so the two sides swap (and with them u and v).
    const Transform &transform = *box.transform;
    const bool swapSides = mirrors(transform);
    for (Plane &face : faces) {
        face.point = transformPoint(transform, face.point);
        face.width = transformVector(transform, face.width);
        face.height = transformVector(transform, face.height);
        if (swapSides)
            std::swap(face.width, face.height);
    }
    return faces;
}

} // namespace rt
