// Tests for app/reference/TriangleSurface: a triangle hit's geometric normal, its shading
// normal (interpolated, normalised, turned to N_g's side, N_g where it has no direction) and
// its interpolated texture coordinates (docs/tracing-conventions.md, "Triangles").
#include "reference/TriangleSurface.h"

#include <QtTest>

#include <glm/geometric.hpp>

#include <cmath>

using namespace rt;
using namespace rt::reference;

namespace {

// The triangle (0,0,0), (2,0,0), (0,2,0): N_g = +Z.
Triangle flatTriangle()
{
    Triangle triangle;
    triangle.vertices = {glm::dvec3(0, 0, 0), glm::dvec3(2, 0, 0), glm::dvec3(0, 2, 0)};
    triangle.normals = {glm::dvec3(0, 0, 1), glm::dvec3(0, 0, 1), glm::dvec3(0, 0, 1)};
    return triangle;
}

bool near(const glm::dvec3 &a, const glm::dvec3 &b)
{
    return glm::length(a - b) < 1e-15;
}

} // namespace

class TriangleSurfaceTest : public QObject {
    Q_OBJECT
private slots:
    void geometricNormalFollowsTheWinding()
    {
        Triangle triangle = flatTriangle();
        QCOMPARE(triangleGeometricNormal(triangle), glm::dvec3(0, 0, 1));
        std::swap(triangle.vertices[1], triangle.vertices[2]);
        QCOMPARE(triangleGeometricNormal(triangle), glm::dvec3(0, 0, -1));
    }

    void flatTriangleShadesWithItsOwnNormalExactly()
    {
        // Three equal normals: that normal, not the (rounded) weighted sum of it.
        Triangle triangle = flatTriangle();
        const glm::dvec3 n = glm::normalize(glm::dvec3(0.1, 0.2, 0.9));
        triangle.normals = {n, n, n};
        QCOMPARE(triangleShadingNormal(triangle, {0.1, 0.3, 0.6}, {0, 0, 1}), n);
    }

    void smoothNormalIsTheNormalisedInterpolation()
    {
        // Vertex normals tilted toward +X, +Y and -X; at barycentric (1/2, 1/4, 1/4):
        // (1/2) n0 + (1/4) n1 + (1/4) n2, normalised.
        Triangle triangle = flatTriangle();
        const glm::dvec3 n0 = glm::normalize(glm::dvec3(1, 0, 1)), n1 = glm::normalize(glm::dvec3(0, 1, 1)),
                         n2 = glm::normalize(glm::dvec3(-1, 0, 2));
        triangle.normals = {n0, n1, n2};
        const glm::dvec3 expected = glm::normalize(0.5 * n0 + 0.25 * n1 + 0.25 * n2);
        const glm::dvec3 shading = triangleShadingNormal(triangle, {0.5, 0.25, 0.25}, {0, 0, 1});
        QVERIFY(near(shading, expected));
        QVERIFY(std::abs(glm::length(shading) - 1.0) < 1e-15);
        // At a corner, that corner's normal.
        QVERIFY(near(triangleShadingNormal(triangle, {0, 1, 0}, {0, 0, 1}), n1));
    }

    void normalAgainstTheWindingIsNegated()
    {
        // A file whose normals point against its winding (all three below the face): N_s is
        // turned to N_g's side by negation, so an inverted file shades as its winding says.
        Triangle triangle = flatTriangle();
        const glm::dvec3 n = glm::normalize(glm::dvec3(0.3, -0.1, -1));
        triangle.normals = {n, n, glm::normalize(glm::dvec3(-0.2, 0, -1))};
        const glm::dvec3 raw = glm::normalize(0.25 * n + 0.25 * n + 0.5 * triangle.normals[2]);
        const glm::dvec3 shading = triangleShadingNormal(triangle, {0.25, 0.25, 0.5}, {0, 0, 1});
        QVERIFY(near(shading, -raw));
        QVERIFY(glm::dot(shading, glm::dvec3(0, 0, 1)) > 0.0);
    }

    void cancellingNormalsFallBackToTheGeometricNormal()
    {
        // Opposite normals at v1 and v2, halfway between: the interpolation is (0, 0, 0).
        Triangle triangle = flatTriangle();
        triangle.normals = {glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0), glm::dvec3(-1, 0, 0)};
        const glm::dvec3 shading = triangleShadingNormal(triangle, {0, 0.5, 0.5}, {0, 0, 1});
        QCOMPARE(shading, glm::dvec3(0, 0, 1));
    }

    void textureCoordinatesAreInterpolated()
    {
        // Default uvs (0,0), (1,0), (0,1): (u, v) = (b1, b2). The file's uvs: the weighted sum.
        Triangle triangle = flatTriangle();
        const TextureCoords barycentric = triangleTextureCoords(triangle, {0.5, 0.125, 0.375});
        QCOMPARE(barycentric.u, 0.125);
        QCOMPARE(barycentric.v, 0.375);
        triangle.uvs = {glm::dvec2(0.5, 0.5), glm::dvec2(1, 0.5), glm::dvec2(0.5, 2)};
        const TextureCoords mapped = triangleTextureCoords(triangle, {0.5, 0.25, 0.25});
        QCOMPARE(mapped.u, 0.5 * 0.5 + 0.25 * 1.0 + 0.25 * 0.5);
        QCOMPARE(mapped.v, 0.5 * 0.5 + 0.25 * 0.5 + 0.25 * 2.0);
    }
};

QTEST_GUILESS_MAIN(TriangleSurfaceTest)
#include "test_reference_triangle_surface.moc"
