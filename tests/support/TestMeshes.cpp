#include "support/TestMeshes.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <map>
#include <utility>

namespace rt::test {

IndexedMesh octahedron()
{
    IndexedMesh m;
    m.vertices = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    return m;
}

IndexedMesh icosphere(int levels)
{
    const double g = (1.0 + std::sqrt(5.0)) / 2.0;
    IndexedMesh m;
    m.vertices = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
        {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
    for (glm::dvec3 &v : m.vertices)
        v = glm::normalize(v);
    m.triangles = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4}, {11, 10, 2},
        {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10},
        {8, 6, 7}, {9, 8, 1}};
    for (int level = 0; level < levels; ++level) {
        // Each edge's midpoint made once, so the finer mesh shares its vertices (closed).
        std::map<std::pair<int, int>, int> middles;
        const auto middle = [&](int a, int b) {
            const std::pair<int, int> key(std::min(a, b), std::max(a, b));
            if (const auto found = middles.find(key); found != middles.end())
                return found->second;
            m.vertices.push_back(
                glm::normalize(m.vertices[static_cast<std::size_t>(a)] + m.vertices[static_cast<std::size_t>(b)]));
            return middles[key] = static_cast<int>(m.vertices.size()) - 1;
        };
        std::vector<std::array<int, 3>> finer;
        finer.reserve(4 * m.triangles.size());
        for (const auto &[a, b, c] : m.triangles) {
            const int ab = middle(a, b), bc = middle(b, c), ca = middle(c, a);
            finer.push_back({a, ab, ca});
            finer.push_back({b, bc, ab});
            finer.push_back({c, ca, bc});
            finer.push_back({ab, bc, ca});
        }
        m.triangles = std::move(finer);
    }
    return m;
}

IndexedMesh torus(double ringRadius, double tubeRadius, int rings, int sides)
{
    IndexedMesh m;
    const double twoPi = 2.0 * std::acos(-1.0);
    for (int i = 0; i < rings; ++i) {
        const double phi = twoPi * i / rings;
        for (int j = 0; j < sides; ++j) {
            const double theta = twoPi * j / sides;
            const double w = ringRadius + tubeRadius * std::cos(theta);
            m.vertices.emplace_back(w * std::cos(phi), tubeRadius * std::sin(theta), -w * std::sin(phi));
        }
    }
    const auto at = [&](int i, int j) { return (i % rings) * sides + (j % sides); };
    for (int i = 0; i < rings; ++i) {
        for (int j = 0; j < sides; ++j) {
            // Counter-clockwise seen from outside the tube.
            m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    }
    return m;
}

std::vector<glm::dvec3> torusNormals(int rings, int sides)
{
    std::vector<glm::dvec3> normals;
    const double twoPi = 2.0 * std::acos(-1.0);
    for (int i = 0; i < rings; ++i) {
        const double phi = twoPi * i / rings;
        for (int j = 0; j < sides; ++j) {
            const double theta = twoPi * j / sides;
            normals.push_back(
                glm::dvec3(std::cos(theta) * std::cos(phi), std::sin(theta), -std::cos(theta) * std::sin(phi)));
        }
    }
    return normals;
}

void addMesh(Scene &scene, const IndexedMesh &mesh, const glm::dvec3 &center, double scale, int material,
    const std::vector<glm::dvec3> &vertexNormals)
{
    Mesh added;
    added.file = "made in code";
    added.material = material;
    added.transform.linear = glm::dmat3(scale);
    added.transform.translation = center;
    added.firstTriangle = static_cast<int>(scene.triangles.size());
    added.triangleCount = static_cast<int>(mesh.triangles.size());
    const int index = static_cast<int>(scene.meshes.size());
    scene.meshes.push_back(added);
    for (const auto &corners : mesh.triangles) {
        Triangle t;
        for (std::size_t k = 0; k < 3; ++k) {
            const std::size_t vertex = static_cast<std::size_t>(corners[k]);
            t.vertices[k] = transformPoint(added.transform, mesh.vertices[vertex]);
        }
        const glm::dvec3 geometric
            = glm::normalize(glm::cross(t.vertices[1] - t.vertices[0], t.vertices[2] - t.vertices[0]));
        for (std::size_t k = 0; k < 3; ++k)
            t.normals[k] = vertexNormals.empty() ? geometric : vertexNormals[static_cast<std::size_t>(corners[k])];
        t.mesh = index;
        scene.triangles.push_back(t);
    }
}

void addMesh(
    Scene &scene, const IndexedMesh &mesh, const glm::dvec3 &center, double scale, int material, Normals normals)
{
    std::vector<glm::dvec3> vertexNormals;
    if (normals == Normals::Smooth) {
        for (const glm::dvec3 &v : mesh.vertices)
            vertexNormals.push_back(glm::normalize(v));
    }
    addMesh(scene, mesh, center, scale, material, vertexNormals);
}

} // namespace rt::test
