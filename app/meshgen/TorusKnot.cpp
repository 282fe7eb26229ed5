#include "meshgen/TorusKnot.h"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>
#include <numeric>
#include <stdexcept>

namespace rt {

glm::dvec3 torusKnotPoint(int p, int q, double t)
{
    const double r = 2.0 + std::cos(q * t);
    return {r * std::cos(p * t), r * std::sin(p * t), -std::sin(q * t)};
}

glm::dvec3 torusKnotTangent(int p, int q, double t)
{
    const double r = 2.0 + std::cos(q * t), dr = -q * std::sin(q * t);
    return {dr * std::cos(p * t) - r * p * std::sin(p * t), dr * std::sin(p * t) + r * p * std::cos(p * t),
        -q * std::cos(q * t)};
}

GeneratedMesh torusKnot(const TorusKnotShape &shape)
{
    const int p = shape.p, q = shape.q, segments = shape.segments, sides = shape.sides;
    const double tubeRadius = shape.tubeRadius;
    if (p < 1 || q < 1 || std::gcd(p, q) != 1)
        throw std::invalid_argument("torus knot: p and q must be coprime and at least 1");
    if (!(tubeRadius > 0.0 && tubeRadius < 1.0))
        throw std::invalid_argument("torus knot: the tube radius must be in (0, 1)");
    if (segments < 3 || sides < 3 || static_cast<long long>(segments) * sides > (1LL << 24))
        throw std::invalid_argument("torus knot: segments and sides must be at least 3 and their product at most 2^24");

    GeneratedMesh mesh;
    mesh.description = "torus knot (" + std::to_string(p) + ", " + std::to_string(q) + "), tube radius "
        + meshNumberText(tubeRadius) + ", " + std::to_string(segments) + " segments x " + std::to_string(sides)
        + " sides: " + std::to_string(2LL * segments * sides) + " triangles, closed, smooth normals";
    const double twoPi = glm::two_pi<double>();
    for (int i = 0; i < segments; ++i) {
        const double t = twoPi * i / segments;
        const glm::dvec3 centre = torusKnotPoint(p, q, t);
        // A frame normal to the curve that depends on t alone, so that it closes up at
        // t = 2π: the binormal across the tangent and the point's direction from the
        // knot's centre (never parallel: the point is at least 1 from the z axis and the
        // tangent mostly goes around it).
        const glm::dvec3 tangent = glm::normalize(torusKnotTangent(p, q, t));
        const glm::dvec3 binormal = glm::normalize(glm::cross(tangent, centre));
        const glm::dvec3 normal = glm::cross(binormal, tangent);
        for (int j = 0; j < sides; ++j) {
            const double angle = twoPi * j / sides;
            const glm::dvec3 radial = std::cos(angle) * normal + std::sin(angle) * binormal;
            mesh.positions.push_back(centre + tubeRadius * radial);
            mesh.normals.push_back(radial);
        }
    }
    // Texture coordinates on a (segments + 1) x (sides + 1) grid: the last row and column
    // repeat the first positions with u = 1 or v = 1.
    for (int i = 0; i <= segments; ++i)
        for (int j = 0; j <= sides; ++j)
            mesh.uvs.emplace_back(static_cast<double>(i) / segments, static_cast<double>(j) / sides);

    auto corner = [&](int i, int j) {
        const int vertex = (i % segments) * sides + j % sides;
        return MeshCorner {vertex, vertex, i * (sides + 1) + j};
    };
    // Around the tube first, then along it: d/dangle x d/dt points out of the tube
    // (radial' x tangent = radial, since binormal = tangent x normal).
    for (int i = 0; i < segments; ++i) {
        for (int j = 0; j < sides; ++j) {
            mesh.faces.push_back({corner(i, j), corner(i, j + 1), corner(i + 1, j)});
            mesh.faces.push_back({corner(i + 1, j), corner(i, j + 1), corner(i + 1, j + 1)});
        }
    }
    return mesh;
}

} // namespace rt
