#include "reference/TriangleSurface.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace rt::reference {

glm::dvec3 triangleGeometricNormal(const Triangle &triangle)
{
    const std::array<glm::dvec3, 3> &v = triangle.vertices;
    return glm::normalize(glm::cross(v[1] - v[0], v[2] - v[0]));
}

glm::dvec3 triangleShadingNormal(
    const Triangle &triangle, const glm::dvec3 &barycentric, const glm::dvec3 &geometricNormal)
{
    // A flat triangle's three (unit) normals are one: that one itself, unrounded.
    const std::array<glm::dvec3, 3> &n = triangle.normals;
    const bool flat = n[0] == n[1] && n[1] == n[2];
    glm::dvec3 shading = n[0];
    if (!flat) {
        // Normals that cancel (opposite vertex normals, halfway between) give no direction.
        const glm::dvec3 interpolated = barycentric.x * n[0] + barycentric.y * n[1] + barycentric.z * n[2];
        const double length = glm::length(interpolated);
        const bool hasDirection = length > 0.0 && std::isfinite(length);
        if (!hasDirection)
            return geometricNormal;
        shading = interpolated / length;
    }

    // Turned to N_g's side: a vertex normal against the winding (or bent past the surface)
    // would light the face from behind and send reflections into it.
    return glm::dot(shading, geometricNormal) < 0.0 ? -shading : shading;
}

TextureCoords triangleTextureCoords(const Triangle &triangle, const glm::dvec3 &barycentric)
{
    const std::array<glm::dvec2, 3> &uv = triangle.uvs;
    const glm::dvec2 p = barycentric.x * uv[0] + barycentric.y * uv[1] + barycentric.z * uv[2];
    return {p.x, p.y};
}

} // namespace rt::reference
