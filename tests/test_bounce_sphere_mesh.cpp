// Tests for bounce_demo/SphereMesh: the parametric sphere of design document §2.2 is a
// closed, outward-facing mesh whose normals are the sphere's radial directions.
#include "SphereMesh.h"

#include <glm/geometric.hpp>

#include <QtTest>

#include <map>
#include <stdexcept>
#include <utility>

using namespace rt::bounce;

namespace {

constexpr int uSteps = 16;
constexpr int vSteps = 8;
constexpr float radius = 2.0f;

// Twice the signed area vector of the polygon (Newell's method).
glm::vec3 areaVector(const SphereMesh &mesh, const int *indices, int count)
{
    glm::vec3 n(0.0f);
    for (int i = 0; i < count; ++i) {
        const glm::vec3 &a = mesh.positions[static_cast<std::size_t>(indices[i])];
        const glm::vec3 &b = mesh.positions[static_cast<std::size_t>(indices[(i + 1) % count])];
        n += glm::cross(a, b);
    }
    return n;
}

} // namespace

class SphereMeshTest : public QObject {
    Q_OBJECT
private slots:
    void quadsInTheBandTrianglesAtThePoles()
    {
        const SphereMesh mesh = makeSphereMesh(radius, uSteps, vSteps);
        QCOMPARE(mesh.positions.size(), std::size_t(2 + uSteps * (vSteps - 1)));
        QCOMPARE(mesh.poleTriangles.size(), std::size_t(2 * uSteps));
        QCOMPARE(mesh.bandQuads.size(), std::size_t(uSteps * (vSteps - 2)));
        // Each triangle has one pole: the vertex at z = +r or z = -r.
        for (const auto &t : mesh.poleTriangles) {
            int poles = 0;
            for (int i : t)
                poles += std::abs(std::abs(mesh.positions[static_cast<std::size_t>(i)].z) - radius) < 1e-6f;
            QCOMPARE(poles, 1);
        }
    }

    void verticesLieOnTheSphere()
    {
        const SphereMesh mesh = makeSphereMesh(radius, uSteps, vSteps);
        for (const glm::vec3 &p : mesh.positions)
            QVERIFY(std::abs(glm::length(p) - radius) < 1e-5f);
    }

    void crossProductNormalsAreRadial()
    {
        // For a sphere dP/dv x dP/du = r^2 sin v (P / r): the normal is P / |P|.
        const SphereMesh mesh = makeSphereMesh(radius, uSteps, vSteps);
        float worst = 0.0f;
        for (std::size_t i = 0; i < mesh.positions.size(); ++i)
            worst = std::max(worst, glm::length(mesh.normals[i] - glm::normalize(mesh.positions[i])));
        qInfo("largest |n - P/|P|| = %g", static_cast<double>(worst));
        QVERIFY(worst < 1e-6f);
        QVERIFY(glm::length(sphereNormal(0.3, 0.0) - glm::dvec3(0, 0, 1)) < 1e-12);
        QVERIFY(glm::length(sphereNormal(0.3, 3.14159265358979323846) - glm::dvec3(0, 0, -1)) < 1e-12);
    }

    void parametricPointFollowsTheDocumentsAngles()
    {
        // v from +z, u from +x in the xy plane.
        QVERIFY(glm::length(spherePoint(1.0, 0.0, 0.0) - glm::dvec3(0, 0, 1)) < 1e-12);
        QVERIFY(glm::length(spherePoint(1.0, 0.0, 1.5707963267948966) - glm::dvec3(1, 0, 0)) < 1e-12);
        QVERIFY(glm::length(spherePoint(1.0, 1.5707963267948966, 1.5707963267948966) - glm::dvec3(0, 1, 0)) < 1e-12);
    }

    void facesAreCounterClockwiseFromOutside()
    {
        const SphereMesh mesh = makeSphereMesh(radius, uSteps, vSteps);
        for (const auto &t : mesh.poleTriangles) {
            const glm::vec3 centroid = (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0f;
            QVERIFY(glm::dot(areaVector(mesh, t.data(), 3), centroid) > 0.0f);
        }
        for (const auto &q : mesh.bandQuads) {
            glm::vec3 centroid(0.0f);
            for (int i : q)
                centroid += mesh.positions[static_cast<std::size_t>(i)] / 4.0f;
            QVERIFY(glm::dot(areaVector(mesh, q.data(), 4), centroid) > 0.0f);
        }
    }

    void bandQuadsArePlanar()
    {
        // Two points on each of two rings, symmetric about their meridian plane: an
        // isosceles trapezoid, so GL's split into two triangles does not fold it.
        const SphereMesh mesh = makeSphereMesh(radius, uSteps, vSteps);
        for (const auto &q : mesh.bandQuads) {
            const glm::vec3 a = mesh.positions[q[0]], b = mesh.positions[q[1]], c = mesh.positions[q[2]],
                            d = mesh.positions[q[3]];
            const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
            QVERIFY(std::abs(glm::dot(d - a, n)) < 1e-5f);
        }
    }

    void meshIsClosed()
    {
        // Every edge is used once in each direction: no holes at the poles or the seam u = 0.
        const SphereMesh mesh = makeSphereMesh(radius, uSteps, vSteps);
        std::map<std::pair<int, int>, int> edges;
        auto addPolygon = [&](const int *indices, int count) {
            for (int i = 0; i < count; ++i)
                ++edges[{indices[i], indices[(i + 1) % count]}];
        };
        for (const auto &t : mesh.poleTriangles)
            addPolygon(t.data(), 3);
        for (const auto &q : mesh.bandQuads)
            addPolygon(q.data(), 4);
        for (const auto &[edge, count] : edges) {
            QCOMPARE(count, 1);
            QVERIFY(edges.count({edge.second, edge.first}) == 1);
        }
    }

    void refusesTooFewSteps()
    {
        QVERIFY_EXCEPTION_THROWN(makeSphereMesh(1.0f, 2, 8), std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(makeSphereMesh(1.0f, 8, 1), std::invalid_argument);
    }
};

QTEST_GUILESS_MAIN(SphereMeshTest)
#include "test_bounce_sphere_mesh.moc"
