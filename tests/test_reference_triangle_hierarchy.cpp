// Tests for app/reference/TriangleHierarchy: its nearest hit and its shadow test are
// brute force's (intersectTriangle over every triangle in index order, the nearer strictly
// nearer, so the lowest index keeps a tie), on random rays over random triangle soups
// and over closed meshes, from outside and from inside, with limited and unlimited distances.
#include "reference/TriangleHierarchy.h"
#include "support/TestMeshes.h"

#include <QtTest>

#include <glm/geometric.hpp>

#include <cmath>
#include <limits>
#include <random>

using namespace rt;
using namespace rt::reference;

namespace {

constexpr double unlimited = std::numeric_limits<double>::infinity();

// The oracle: every triangle, in index order.
std::optional<IndexedTriangleHit> bruteForceClosest(
    const Ray &ray, const std::vector<Triangle> &triangles, double maxDistance)
{
    std::optional<IndexedTriangleHit> nearest;
    double bound = maxDistance;
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        const std::optional<TriangleHit> hit = intersectTriangle(ray, triangles[i].vertices);
        if (hit && hit->t < bound) {
            nearest = IndexedTriangleHit {static_cast<int>(i), *hit};
            bound = hit->t;
        }
    }
    return nearest;
}

bool bruteForceAny(const Ray &ray, const std::vector<Triangle> &triangles, double maxDistance)
{
    for (const Triangle &triangle : triangles) {
        const std::optional<TriangleHit> hit = intersectTriangle(ray, triangle.vertices);
        if (hit && hit->t < maxDistance)
            return true;
    }
    return false;
}

glm::dvec3 randomDirection(std::mt19937_64 &random)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double z = 2.0 * unit(random) - 1.0, phi = 2.0 * M_PI * unit(random);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    return {r * std::cos(phi), r * std::sin(phi), z};
}

// Triangles of sizes from 1e-3 to 3 (log-uniform) scattered through a cube of side 10,
// some slivers among them.
// The triangles as a scene holds them (each with corners of its own).
TriangleList listOf(const std::vector<Triangle> &triangles)
{
    TriangleList list;
    for (const Triangle &triangle : triangles)
        list.push_back(triangle);
    return list;
}

std::vector<Triangle> randomSoup(int count, std::mt19937_64 &random)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<Triangle> soup;
    for (int n = 0; n < count; ++n) {
        const glm::dvec3 center = 10.0 * glm::dvec3(unit(random), unit(random), unit(random)) - 5.0;
        const double size = std::pow(10.0, -3.0 + 3.5 * unit(random));
        Triangle triangle;
        triangle.vertices = {center + size * randomDirection(random), center + size * randomDirection(random),
            center + size * randomDirection(random)};
        if (n % 10 == 0) // a sliver: the third corner almost on the first edge
            triangle.vertices[2]
                = 0.5 * (triangle.vertices[0] + triangle.vertices[1]) + 1e-4 * size * randomDirection(random);
        soup.push_back(triangle);
    }
    return soup;
}

// Whether both answers are the same hit (the same triangle at the same t) or both none.
bool sameHit(const std::optional<IndexedTriangleHit> &a, const std::optional<IndexedTriangleHit> &b)
{
    if (!a || !b)
        return !a && !b;
    return a->triangle == b->triangle && a->hit.t == b->hit.t;
}

struct Agreement {
    int rays = 0, hits = 0, closestDisagree = 0, anyDisagree = 0;
};

// Random rays from `origin(random)` in random directions, against the hierarchy and
// brute force: the nearest hit unlimited and below a random distance, and the shadow test.
template<class Origin>
Agreement compare(const std::vector<Triangle> &triangles, int rays, std::mt19937_64 &random, Origin origin)
{
    const TriangleList list = listOf(triangles);
    const TriangleHierarchy hierarchy(list);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Agreement agreement;
    for (int n = 0; n < rays; ++n) {
        const Ray ray {origin(random), randomDirection(random)};
        const double maxDistance = n % 2 ? unlimited : 12.0 * unit(random);
        const std::optional<IndexedTriangleHit> expected = bruteForceClosest(ray, triangles, maxDistance);
        ++agreement.rays;
        agreement.hits += expected ? 1 : 0;
        agreement.closestDisagree += sameHit(hierarchy.closestHit(ray, maxDistance), expected) ? 0 : 1;
        agreement.anyDisagree
            += hierarchy.anyHit(ray, maxDistance) == bruteForceAny(ray, triangles, maxDistance) ? 0 : 1;
    }
    qInfo("%d rays, %d hits: %d nearest and %d shadow answers differ from brute force", agreement.rays, agreement.hits,
        agreement.closestDisagree, agreement.anyDisagree);
    return agreement;
}

} // namespace

class TriangleHierarchyTest : public QObject {
    Q_OBJECT
private slots:
    void randomSoupAnswersAsBruteForce()
    {
        std::mt19937_64 random(23);
        const std::vector<Triangle> soup = randomSoup(3000, random);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        const Agreement agreement = compare(
            soup, 4000, random, [&](std::mt19937_64 &r) { return 14.0 * glm::dvec3(unit(r), unit(r), unit(r)) - 7.0; });
        QVERIFY(agreement.hits > agreement.rays / 4); // the rays found the triangles
        QCOMPARE(agreement.closestDisagree, 0);
        QCOMPARE(agreement.anyDisagree, 0);
    }

    void closedMeshAnswersAsBruteForceFromOutsideAndInside()
    {
        // An icosphere of 5120 triangles: rays from outside it and from inside it (every
        // ray from inside hits: a check that the hierarchy drops no triangle on the way out).
        const glm::dvec3 center(1.3, -0.4, 2.2);
        const std::vector<Triangle> sphere
            = test::placedTriangles(test::icosphere(4), center, 2.5, test::Normals::Smooth);
        std::mt19937_64 random(29);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        const Agreement outside = compare(sphere, 1500, random,
            [&](std::mt19937_64 &r) { return center + (3.0 + 3.0 * unit(r)) * randomDirection(r); });
        const Agreement inside = compare(
            sphere, 1500, random, [&](std::mt19937_64 &r) { return center + 2.0 * unit(r) * randomDirection(r); });
        QVERIFY(outside.hits > 0);
        QCOMPARE(outside.closestDisagree + outside.anyDisagree, 0);
        QCOMPARE(inside.closestDisagree + inside.anyDisagree, 0);
        // Every unlimited ray from inside leaves through the surface.
        const TriangleList list = listOf(sphere);
        const TriangleHierarchy hierarchy(list);
        for (int n = 0; n < 2000; ++n) {
            const Ray ray {center + 2.0 * unit(random) * randomDirection(random), randomDirection(random)};
            QVERIFY(hierarchy.closestHit(ray, unlimited));
        }
    }

    void farFromTheOriginAnswersAsBruteForce()
    {
        // A small icosphere 3.7e5 from the origin, rays from within 3 of it: the boxes' slack
        // scales with the coordinates, the comparison stays exact.
        const glm::dvec3 center(3e5, -2e5, 1e5);
        const std::vector<Triangle> sphere
            = test::placedTriangles(test::icosphere(3), center, 0.5, test::Normals::Flat);
        std::mt19937_64 random(31);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        const Agreement agreement = compare(sphere, 3000, random,
            [&](std::mt19937_64 &r) { return center + (0.6 + 2.4 * unit(r)) * randomDirection(r); });
        QVERIFY(agreement.hits > 100);
        QCOMPARE(agreement.closestDisagree + agreement.anyDisagree, 0);
    }

    void raysInTheBoundingPlanesAnswerAsBruteForce()
    {
        // A cube [0, 1]^3 of 12 triangles, whose faces lie on the hierarchy's box faces, and
        // rays that start on those planes and run in them (a direction component 0, where a
        // slab test without the boxes' slack meets 0 * inf) or cross them: the tree must not
        // lose the faces the ray does meet.
        const glm::dvec3 corners[8]
            = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
        const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
        std::vector<Triangle> cube;
        for (const auto &q : quads) {
            Triangle a, b;
            a.vertices = {corners[q[0]], corners[q[1]], corners[q[2]]};
            b.vertices = {corners[q[0]], corners[q[2]], corners[q[3]]};
            cube.push_back(a);
            cube.push_back(b);
        }
        const TriangleList list = listOf(cube);
        const TriangleHierarchy hierarchy(list);
        std::mt19937_64 random(37);
        std::uniform_real_distribution<double> unit(-0.5, 1.5);
        int rays = 0, hits = 0, disagree = 0;
        for (int n = 0; n < 20000; ++n) {
            glm::dvec3 origin(unit(random), unit(random), unit(random));
            glm::dvec3 direction = randomDirection(random);
            const int axis = n % 3;
            origin[axis] = (n / 3) % 2 ? 1.0 : 0.0; // on a face's plane
            if (n % 2)
                direction[axis] = 0.0; // and running in it
            const Ray ray {origin, glm::normalize(direction)};
            const std::optional<IndexedTriangleHit> expected = bruteForceClosest(ray, cube, unlimited);
            ++rays;
            hits += expected ? 1 : 0;
            disagree += sameHit(hierarchy.closestHit(ray, unlimited), expected) ? 0 : 1;
            disagree += hierarchy.anyHit(ray, unlimited) == bruteForceAny(ray, cube, unlimited) ? 0 : 1;
        }
        qInfo("%d rays on the cube's planes, %d hits, %d answers differ from brute force", rays, hits, disagree);
        QVERIFY(hits > rays / 4);
        QCOMPARE(disagree, 0);
    }

    void tiesGoToTheLowestIndex()
    {
        // The same triangle three times: brute force keeps the first, and so must the tree.
        Triangle triangle;
        triangle.vertices = {glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)};
        std::vector<Triangle> copies(5, triangle);
        copies[0].vertices[0].z = 5; // a tilted one first, hit elsewhere
        const TriangleList list = listOf(copies);
        const TriangleHierarchy hierarchy(list);
        const std::optional<IndexedTriangleHit> hit = hierarchy.closestHit({{0.2, 0.2, 1}, {0, 0, -1}}, unlimited);
        QVERIFY(hit);
        QCOMPARE(hit->triangle, bruteForceClosest({{0.2, 0.2, 1}, {0, 0, -1}}, copies, unlimited)->triangle);
        QCOMPARE(hit->triangle, 1);
    }

    void nothingToHitIsAMiss()
    {
        const std::vector<Triangle> none;
        const TriangleList list = listOf(none);
        const TriangleHierarchy hierarchy(list);
        QVERIFY(!hierarchy.closestHit({{0, 0, 0}, {0, 0, -1}}, unlimited));
        QVERIFY(!hierarchy.anyHit({{0, 0, 0}, {0, 0, -1}}, unlimited));
    }

    void distanceLimitIsStrict()
    {
        // A triangle at exactly t = 2: hit below a limit of 2.5, not at a limit of 2.
        Triangle triangle;
        triangle.vertices = {glm::dvec3(-1, -1, -2), glm::dvec3(1, -1, -2), glm::dvec3(0, 1, -2)};
        const std::vector<Triangle> one {triangle};
        const TriangleList list = listOf(one);
        const TriangleHierarchy hierarchy(list);
        const Ray ray {{0, 0, 0}, {0, 0, -1}};
        QVERIFY(hierarchy.anyHit(ray, 2.5));
        QVERIFY(!hierarchy.anyHit(ray, 2.0));
        QVERIFY(!hierarchy.closestHit(ray, 2.0));
        QCOMPARE(hierarchy.closestHit(ray, 2.5)->hit.t, 2.0);
    }
};

QTEST_GUILESS_MAIN(TriangleHierarchyTest)
#include "test_reference_triangle_hierarchy.moc"
