#include "meshgen/RoundedCube.h"

#include <glm/geometric.hpp>

#include <array>
#include <cmath>
#include <map>
#include <stdexcept>

namespace rt {

namespace {

// One side of the cube: the outward axis, and the two axes its grid runs along, with
// across x up == outward so that the grid's squares turn counter-clockwise seen from
// outside.
struct CubeSide {
    glm::dvec3 outward, across, up;
};
const std::array<CubeSide, 6> cubeSides = {{
    {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},
    {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
    {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
    {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
    {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
    {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
}};

} // namespace

GeneratedMesh roundedCube(const RoundedCubeShape &shape)
{
    const double n = shape.exponent;
    const int k = shape.divisions;
    if (!(std::isfinite(n) && n >= 2.0))
        throw std::invalid_argument("rounded cube: the exponent must be at least 2");
    if (k < 1 || k > 1024)
        throw std::invalid_argument("rounded cube: the divisions must be 1 to 1024");

    GeneratedMesh mesh;
    mesh.description = "rounded cube |x|^n + |y|^n + |z|^n = 1, n = " + meshNumberText(n) + ", " + std::to_string(k)
        + " divisions: " + std::to_string(12LL * k * k) + " triangles, closed, smooth normals";

    // A grid point of the cube's surface, in integer coordinates -k .. k (every second
    // one), is one position wherever sides share it: the key is those integers.
    std::map<std::array<int, 3>, int> positionAt;
    auto position = [&](const glm::ivec3 &lattice) {
        const std::array<int, 3> key {lattice.x, lattice.y, lattice.z};
        const auto found = positionAt.find(key);
        if (found != positionAt.end())
            return found->second;
        const glm::dvec3 d = glm::dvec3(lattice) / static_cast<double>(k);
        // Along d from the centre onto the surface: d / (|dx|^n + |dy|^n + |dz|^n)^(1/n).
        const double norm
            = std::pow(std::pow(std::abs(d.x), n) + std::pow(std::abs(d.y), n) + std::pow(std::abs(d.z), n), 1.0 / n);
        const glm::dvec3 point = d / norm;
        // The gradient of |x|^n + |y|^n + |z|^n, up to the factor n.
        auto slope = [n](double c) { return std::copysign(std::pow(std::abs(c), n - 1.0), c); };
        const int index = static_cast<int>(mesh.positions.size());
        mesh.positions.push_back(point);
        mesh.normals.push_back(glm::normalize(glm::dvec3(slope(point.x), slope(point.y), slope(point.z))));
        positionAt.emplace(key, index);
        return index;
    };

    for (const CubeSide &side : cubeSides) {
        const glm::ivec3 outward(side.outward), across(side.across), up(side.up);
        const int firstUv = static_cast<int>(mesh.uvs.size());
        for (int row = 0; row <= k; ++row)
            for (int column = 0; column <= k; ++column)
                mesh.uvs.emplace_back(static_cast<double>(column) / k, static_cast<double>(row) / k);
        auto corner = [&](int column, int row) {
            const int vertex = position(k * outward + (2 * column - k) * across + (2 * row - k) * up);
            return MeshCorner {vertex, vertex, firstUv + row * (k + 1) + column};
        };
        for (int row = 0; row < k; ++row) {
            for (int column = 0; column < k; ++column) {
                mesh.faces.push_back({corner(column, row), corner(column + 1, row), corner(column + 1, row + 1)});
                mesh.faces.push_back({corner(column, row), corner(column + 1, row + 1), corner(column, row + 1)});
            }
        }
    }
    return mesh;
}

} // namespace rt
