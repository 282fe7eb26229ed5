#include "SphereMesh.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <stdexcept>

namespace rt::bounce {

namespace {

constexpr double pi = 3.14159265358979323846;

} // namespace

glm::dvec3 spherePoint(double radius, double u, double v)
{
    return radius * glm::dvec3(std::sin(v) * std::cos(u), std::sin(v) * std::sin(u), std::cos(v));
}

glm::dvec3 sphereNormal(double u, double v)
{
    // Partial derivatives of P / r; their cross product is sin v * P / r.
    const glm::dvec3 dPdu(-std::sin(v) * std::sin(u), std::sin(v) * std::cos(u), 0.0);
    const glm::dvec3 dPdv(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), -std::sin(v));
    const glm::dvec3 n = glm::cross(dPdv, dPdu);
    // At the poles dP/du vanishes and so does the cross product; its direction tends to
    // +z at v = 0 and -z at v = pi.
    const double length = glm::length(n);
    if (length < 1e-12)
        return {0.0, 0.0, std::cos(v) > 0.0 ? 1.0 : -1.0};
    return n / length;
}

SphereMesh makeSphereMesh(float radius, int uSteps, int vSteps)
{
    if (uSteps < 3 || vSteps < 2)
        throw std::invalid_argument("a sphere mesh needs at least 3 u steps and 2 v steps");
    const double ustep = 2.0 * pi / uSteps;
    const double vstep = pi / vSteps;

    SphereMesh mesh;
    auto addVertex = [&](double u, double v) {
        mesh.positions.emplace_back(spherePoint(radius, u, v));
        mesh.normals.emplace_back(sphereNormal(u, v));
        return static_cast<int>(mesh.positions.size()) - 1;
    };

    // Vertices: the north pole, the rings v = vstep .. pi - vstep (uSteps points each,
    // the ring closing on itself), the south pole.
    const int north = addVertex(0.0, 0.0);
    for (int j = 1; j < vSteps; ++j) {
        for (int i = 0; i < uSteps; ++i)
            addVertex(i * ustep, j * vstep);
    }
    const int south = addVertex(0.0, pi);
    auto ring = [&](int j, int i) { return 1 + (j - 1) * uSteps + i % uSteps; };

    // Counter-clockwise from outside: first along +v, then along +u, because
    // dP/dv x dP/du points outward.
    for (int i = 0; i < uSteps; ++i) {
        mesh.poleTriangles.push_back({north, ring(1, i), ring(1, i + 1)});
        mesh.poleTriangles.push_back({ring(vSteps - 1, i), south, ring(vSteps - 1, i + 1)});
    }
    for (int j = 1; j + 1 < vSteps; ++j) {
        for (int i = 0; i < uSteps; ++i)
            mesh.bandQuads.push_back({ring(j, i), ring(j + 1, i), ring(j + 1, i + 1), ring(j, i + 1)});
    }
    return mesh;
}

} // namespace rt::bounce
