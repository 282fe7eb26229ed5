#include "meshgen/Icosphere.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

namespace rt {

namespace {

// The icosahedron's twelve vertices are the cyclic permutations of (0, ±1, ±φ).
std::vector<glm::dvec3> icosahedronVertices()
{
    const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
    const std::vector<glm::dvec3> corners = {{-1, phi, 0}, {1, phi, 0}, {-1, -phi, 0}, {1, -phi, 0}, {0, -1, phi},
        {0, 1, phi}, {0, -1, -phi}, {0, 1, -phi}, {phi, 0, -1}, {phi, 0, 1}, {-phi, 0, -1}, {-phi, 0, 1}};
    std::vector<glm::dvec3> unit;
    unit.reserve(corners.size());
    for (const glm::dvec3 &corner : corners)
        unit.push_back(glm::normalize(corner));
    return unit;
}

// Its twenty faces, counter-clockwise seen from outside.
const std::vector<std::array<int, 3>> icosahedronFaces = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11},
    {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9},
    {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};

} // namespace

GeneratedMesh icosphere(int level)
{
    if (level < 0 || level > maxIcosphereLevel)
        throw std::invalid_argument("icosphere: the level must be 0 to " + std::to_string(maxIcosphereLevel) + ", not "
            + std::to_string(level));
    std::vector<glm::dvec3> vertices = icosahedronVertices();
    std::vector<std::array<int, 3>> faces = icosahedronFaces;
    for (int step = 0; step < level; ++step) {
        // Each edge's midpoint is made once and shared by the two faces beside it, so
        // that the sphere stays closed; the key is the edge's ends, smaller first.
        std::unordered_map<std::uint64_t, int> midpoints;
        auto midpoint = [&](int a, int b) {
            const std::uint64_t key
                = (static_cast<std::uint64_t>(std::min(a, b)) << 32U) | static_cast<std::uint64_t>(std::max(a, b));
            const auto found = midpoints.find(key);
            if (found != midpoints.end())
                return found->second;
            const int index = static_cast<int>(vertices.size());
            vertices.push_back(
                glm::normalize(vertices[static_cast<std::size_t>(a)] + vertices[static_cast<std::size_t>(b)]));
            midpoints.emplace(key, index);
            return index;
        };
        std::vector<std::array<int, 3>> split;
        split.reserve(faces.size() * 4);
        for (const auto &[a, b, c] : faces) {
            const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            split.push_back({a, ab, ca});
            split.push_back({b, bc, ab});
            split.push_back({c, ca, bc});
            split.push_back({ab, bc, ca});
        }
        faces = std::move(split);
    }

    GeneratedMesh mesh;
    mesh.description = "icosphere, level " + std::to_string(level) + ": the unit sphere, "
        + std::to_string(faces.size()) + " triangles, closed, smooth normals";
    mesh.positions = vertices;
    mesh.normals = vertices; // on the unit sphere the outward normal is the point itself
    mesh.faces.reserve(faces.size());
    for (const auto &[a, b, c] : faces)
        mesh.faces.push_back({MeshCorner {a, a}, MeshCorner {b, b}, MeshCorner {c, c}});
    return mesh;
}

} // namespace rt
