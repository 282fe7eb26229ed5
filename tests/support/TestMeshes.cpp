#include "support/TestMeshes.h"

#include "meshgen/Icosphere.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace rt::test {

namespace {

// Scaling about the origin, then moving to center: the Mesh's transform, as a scene file
// would give it.
Transform placement(const glm::dvec3 &center, double scale)
{
    Transform transform;
    transform.linear = glm::dmat3(scale);
    transform.translation = center;
    return transform;
}

std::vector<glm::dvec3> vertexNormalsOf(const IndexedMesh &mesh, Normals normals)
{
    std::vector<glm::dvec3> vertexNormals; // empty: flat
    if (normals == Normals::Smooth) {
        for (const glm::dvec3 &v : mesh.vertices)
            vertexNormals.push_back(glm::normalize(v));
    }
    return vertexNormals;
}

std::vector<Triangle> transformedTriangles(
    const IndexedMesh &mesh, const Transform &transform, const std::vector<glm::dvec3> &vertexNormals, int meshIndex)
{
    // Each vertex carried to the world once, so that the triangles around it share its
    // doubles exactly (the watertightness tests depend on it).
    std::vector<glm::dvec3> world;
    world.reserve(mesh.vertices.size());
    for (const glm::dvec3 &v : mesh.vertices)
        world.push_back(transformPoint(transform, v));
    std::vector<Triangle> triangles;
    triangles.reserve(mesh.triangles.size());
    for (const std::array<int, 3> &corners : mesh.triangles) {
        Triangle t;
        for (std::size_t k = 0; k < 3; ++k)
            t.vertices[k] = world[static_cast<std::size_t>(corners[k])];
        const glm::dvec3 geometric
            = glm::normalize(glm::cross(t.vertices[1] - t.vertices[0], t.vertices[2] - t.vertices[0]));
        for (std::size_t k = 0; k < 3; ++k)
            t.normals[k] = vertexNormals.empty() ? geometric : vertexNormals[static_cast<std::size_t>(corners[k])];
        t.mesh = meshIndex;
        triangles.push_back(t);
    }
    return triangles;
}

} // namespace

IndexedMesh octahedron()
{
    IndexedMesh m;
    m.vertices = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    return m;
}

IndexedMesh icosphere(int levels)
{
    // The generator's corners name a position and a normal of the same index (on the unit
    // sphere the normal is the point); the tests make their own normals from the positions.
    const GeneratedMesh generated = rt::icosphere(levels);
    IndexedMesh m;
    m.vertices = generated.positions;
    m.triangles.reserve(generated.faces.size());
    for (const std::array<MeshCorner, 3> &face : generated.faces)
        m.triangles.push_back({face[0].position, face[1].position, face[2].position});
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

std::vector<Triangle> placedTriangles(
    const IndexedMesh &mesh, const glm::dvec3 &center, double scale, Normals normals, int meshIndex)
{
    return transformedTriangles(mesh, placement(center, scale), vertexNormalsOf(mesh, normals), meshIndex);
}

void addMesh(Scene &scene, std::vector<Triangle> triangles, int material, const Transform &transform)
{
    Mesh added;
    added.file = "made in code";
    added.material = material;
    added.transform = transform;
    added.firstTriangle = static_cast<int>(scene.triangles.size());
    added.triangleCount = static_cast<int>(triangles.size());
    for (Triangle &triangle : triangles) {
        triangle.mesh = static_cast<int>(scene.meshes.size());
        scene.triangles.push_back(triangle);
    }
    scene.meshes.push_back(added);
}

void addMesh(Scene &scene, const IndexedMesh &mesh, const glm::dvec3 &center, double scale, int material,
    const std::vector<glm::dvec3> &vertexNormals)
{
    const Transform transform = placement(center, scale);
    addMesh(scene, transformedTriangles(mesh, transform, vertexNormals, 0), material, transform);
}

void addMesh(
    Scene &scene, const IndexedMesh &mesh, const glm::dvec3 &center, double scale, int material, Normals normals)
{
    addMesh(scene, mesh, center, scale, material, vertexNormalsOf(mesh, normals));
}

} // namespace rt::test
