// Closed triangle meshes for the reference tracer's tests, as the loader hands meshes over
// (app/scene/Scene.h, Triangle): world-space vertices shared by index, so that a vertex is
// the same doubles in every triangle around it; outward counter-clockwise winding; unit
// normals, flat (each face's geometric normal) or smooth (the sphere's radial direction).
#pragma once

#include "scene/Scene.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace rt::test {

enum class MeshNormals { Flat, Smooth };

// The triangles of faces (index triples, counter-clockwise seen from outside) over unit
// positions around the origin, placed at center with the given radius.
inline std::vector<Triangle> placedTriangles(const std::vector<glm::dvec3> &unitPositions,
    const std::vector<std::array<int, 3>> &faces, const glm::dvec3 &center, double radius, MeshNormals normals,
    int mesh)
{
    std::vector<glm::dvec3> world;
    for (const glm::dvec3 &p : unitPositions)
        world.push_back(center + radius * p);
    std::vector<Triangle> triangles;
    for (const std::array<int, 3> &face : faces) {
        Triangle triangle;
        for (int k = 0; k < 3; ++k)
            triangle.vertices[k] = world[static_cast<std::size_t>(face[k])];
        const glm::dvec3 flat = glm::normalize(
            glm::cross(triangle.vertices[1] - triangle.vertices[0], triangle.vertices[2] - triangle.vertices[0]));
        for (int k = 0; k < 3; ++k) {
            triangle.normals[k] = normals == MeshNormals::Flat
                ? flat
                : glm::normalize(unitPositions[static_cast<std::size_t>(face[k])]);
        }
        triangle.mesh = mesh;
        triangles.push_back(triangle);
    }
    return triangles;
}

// The regular octahedron with vertices at center +- radius along each axis: 8 faces, 12 edges.
inline std::vector<Triangle> octahedron(const glm::dvec3 &center, double radius, MeshNormals normals, int mesh = 0)
{
    // Vertices 2 axis + (0 for +, 1 for -); one face per octant, wound outward.
    std::vector<glm::dvec3> positions;
    for (int axis = 0; axis < 3; ++axis) {
        for (const double sign : {1.0, -1.0}) {
            glm::dvec3 p(0.0);
            p[axis] = sign;
            positions.push_back(p);
        }
    }
    std::vector<std::array<int, 3>> faces;
    for (int octant = 0; octant < 8; ++octant) {
        const int x = (octant & 1), y = 2 + ((octant >> 1) & 1), z = 4 + ((octant >> 2) & 1);
        const bool evenNegatives = ((octant & 1) + ((octant >> 1) & 1) + ((octant >> 2) & 1)) % 2 == 0;
        faces.push_back(evenNegatives ? std::array<int, 3> {x, y, z} : std::array<int, 3> {x, z, y});
    }
    return placedTriangles(positions, faces, center, radius, normals, mesh);
}

// The icosahedron subdivided `subdivisions` times (each face into four, new vertices pushed
// out to the sphere): 20 * 4^subdivisions faces inscribed in the sphere.
inline std::vector<Triangle> icosphere(
    const glm::dvec3 &center, double radius, int subdivisions, MeshNormals normals, int mesh = 0)
{
    const double g = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<glm::dvec3> positions {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
        {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
    for (glm::dvec3 &p : positions)
        p = glm::normalize(p);
    std::vector<std::array<int, 3>> faces {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9},
        {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9},
        {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
    for (int level = 0; level < subdivisions; ++level) {
        std::map<std::pair<int, int>, int> midpoints;
        const auto midpoint = [&](int a, int b) {
            const std::pair<int, int> key {std::min(a, b), std::max(a, b)};
            const auto found = midpoints.find(key);
            if (found != midpoints.end())
                return found->second;
            positions.push_back(
                glm::normalize(positions[static_cast<std::size_t>(a)] + positions[static_cast<std::size_t>(b)]));
            const int index = static_cast<int>(positions.size()) - 1;
            midpoints[key] = index;
            return index;
        };
        std::vector<std::array<int, 3>> finer;
        for (const std::array<int, 3> &f : faces) {
            const int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
            finer.push_back({f[0], ab, ca});
            finer.push_back({f[1], bc, ab});
            finer.push_back({f[2], ca, bc});
            finer.push_back({ab, bc, ca});
        }
        faces = std::move(finer);
    }
    return placedTriangles(positions, faces, center, radius, normals, mesh);
}

} // namespace rt::test
