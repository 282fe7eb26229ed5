// Tests for app/reference/TriangleIntersection: hits against values solved in extended
// precision, both sides, edges and vertices shared by two or more triangles (both or either
// counts, never neither), grazing and edge-on rays, degenerate triangles, huge and tiny
// triangles far from the origin, and closed meshes that no ray aimed at them slips through.
#include "reference/TriangleIntersection.h"
#include "support/TestMeshes.h"

#include <QtTest>

#include <glm/geometric.hpp>

#include <cmath>
#include <random>

using namespace rt;
using namespace rt::reference;

namespace {

using Vertices = std::array<glm::dvec3, 3>;

// O + t D = v0 + b1 (v1 - v0) + b2 (v2 - v0) solved by Cramer's rule in long double (64-bit
// significand) from the double inputs, which long double holds exactly.
struct ExactHit {
    long double t, b0, b1, b2;
};

ExactHit solveExtended(const Ray &ray, const Vertices &v)
{
    using L = long double;
    const auto col = [](const glm::dvec3 &a) { return std::array<L, 3> {L(a.x), L(a.y), L(a.z)}; };
    const auto sub = [](const std::array<L, 3> &a, const std::array<L, 3> &b) {
        return std::array<L, 3> {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    };
    const auto det = [](const std::array<L, 3> &a, const std::array<L, 3> &b, const std::array<L, 3> &c) {
        return a[0] * (b[1] * c[2] - b[2] * c[1]) - b[0] * (a[1] * c[2] - a[2] * c[1])
            + c[0] * (a[1] * b[2] - a[2] * b[1]);
    };
    const std::array<L, 3> d = col(ray.direction), v0 = col(v[0]);
    const std::array<L, 3> e1 = sub(col(v[1]), v0), e2 = sub(col(v[2]), v0);
    const std::array<L, 3> rhs = sub(v0, col(ray.origin));
    const std::array<L, 3> ne1 {-e1[0], -e1[1], -e1[2]}, ne2 {-e2[0], -e2[1], -e2[2]};
    const L denominator = det(d, ne1, ne2);
    const L t = det(rhs, ne1, ne2) / denominator;
    const L b1 = det(d, rhs, ne2) / denominator;
    const L b2 = det(d, ne1, rhs) / denominator;
    return {t, 1.0L - b1 - b2, b1, b2};
}

// A ray from `origin` toward `target`.
Ray rayToward(const glm::dvec3 &origin, const glm::dvec3 &target)
{
    return {origin, glm::normalize(target - origin)};
}

// A unit direction spread evenly over the sphere (uniform in z and longitude).
glm::dvec3 randomDirection(std::mt19937_64 &random)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double z = 2.0 * unit(random) - 1.0, phi = 2.0 * M_PI * unit(random);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    return {r * std::cos(phi), r * std::sin(phi), z};
}

int hitCount(const Ray &ray, const std::vector<Triangle> &triangles)
{
    int count = 0;
    for (const Triangle &triangle : triangles)
        count += intersectTriangle(ray, triangle.vertices) ? 1 : 0;
    return count;
}

// What double can promise for the hit: each e_i, and their sum D.N, carry a few roundings of
// terms of size up to L^2 (L the largest |v_i - O|, itself rounded relative to its own
// size), so b_i = e_i / sum and t are known to some u L^2 / |D.N| (u = 2^-53): large for a
// triangle small against its distance or seen nearly edge-on. 16 times that is the tolerance.
long double tolerance(const Ray &ray, const Vertices &v)
{
    using L = long double;
    L largest = 0.0L, normalDotD = 0.0L;
    for (const glm::dvec3 &vertex : v)
        largest = std::max(largest, static_cast<L>(glm::length(vertex - ray.origin)));
    const glm::dvec3 e1 = v[1] - v[0], e2 = v[2] - v[0];
    const L n[3] = {L(e1.y) * e2.z - L(e1.z) * e2.y, L(e1.z) * e2.x - L(e1.x) * e2.z, L(e1.x) * e2.y - L(e1.y) * e2.x};
    normalDotD = n[0] * ray.direction.x + n[1] * ray.direction.y + n[2] * ray.direction.z;
    return 16.0L * 0x1p-53L * largest * largest / std::abs(normalDotD);
}

// The hit's largest error against the extended solution, in units of its tolerance: t
// relative to itself, the barycentrics (of size 1) absolute.
double errorInTolerances(const TriangleHit &hit, const ExactHit &exact, long double tolerance)
{
    const long double errors[4] = {std::abs((hit.t - exact.t) / exact.t), std::abs(hit.barycentric.x - exact.b0),
        std::abs(hit.barycentric.y - exact.b1), std::abs(hit.barycentric.z - exact.b2)};
    return static_cast<double>(*std::max_element(errors, errors + 4) / tolerance);
}

// Random triangles around `center` of the given size, and rays from `viewDistance` away
// aimed at random points inside them: every hit must agree with the extended solution to
// its tolerance. Returns the failures; `worst` the largest error in tolerances, `worstT` the
// largest relative error of t.
int checkAimedRays(const glm::dvec3 &center, double size, double viewDistance, int count, std::mt19937_64 &random,
    double *worst, double *worstT)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int failures = 0;
    for (int n = 0; n < count; ++n) {
        const Vertices v {center + size * randomDirection(random), center + size * randomDirection(random),
            center + size * randomDirection(random)};
        // Uniform over the triangle, then pulled 1 % toward its centroid so that the hit stays
        // inside by at least 1/300.
        double b1 = unit(random), b2 = unit(random);
        if (b1 + b2 > 1.0) {
            b1 = 1.0 - b1;
            b2 = 1.0 - b2;
        }
        b1 = 1.0 / 3.0 + 0.99 * (b1 - 1.0 / 3.0);
        b2 = 1.0 / 3.0 + 0.99 * (b2 - 1.0 / 3.0);
        const glm::dvec3 target = v[0] + b1 * (v[1] - v[0]) + b2 * (v[2] - v[0]);
        const Ray ray = rayToward(target + viewDistance * randomDirection(random), target);
        // Skipped where double cannot tell that much (a ray within ~1e-9 of edge-on).
        const long double allowed = tolerance(ray, v);
        if (allowed > 1e-4L)
            continue;
        const std::optional<TriangleHit> hit = intersectTriangle(ray, v);
        if (!hit) {
            ++failures;
            continue;
        }
        const ExactHit exact = solveExtended(ray, v);
        const double error = errorInTolerances(*hit, exact, allowed);
        *worst = std::max(*worst, error);
        *worstT = std::max(*worstT, static_cast<double>(std::abs((hit->t - exact.t) / exact.t)));
        if (error > 1.0)
            ++failures;
    }
    return failures;
}

// Whether `origin` lies strictly on the front side (the normal's) of every triangle: then
// no edge or vertex between them is a silhouette from there, and a ray from it aimed at one
// crosses the surface.
bool inFrontOfAll(const glm::dvec3 &origin, const std::vector<const Triangle *> &triangles)
{
    for (const Triangle *t : triangles) {
        const glm::dvec3 n = glm::cross(t->vertices[1] - t->vertices[0], t->vertices[2] - t->vertices[0]);
        if (glm::dot(origin - t->vertices[0], glm::normalize(n)) <= 1e-3)
            return false;
    }
    return true;
}

} // namespace

class TriangleIntersectionTest : public QObject {
    Q_OBJECT
private slots:
    void rayHitsAtItsBarycentrics()
    {
        // A right triangle in z = 0 with legs 4 (x) and 2 (y) and a ray straight down at
        // (1, 0.5): b1 = 1/4, b2 = 1/4, b0 = 1/2, t = 3, all exact in binary.
        const Vertices v {glm::dvec3(0, 0, 0), glm::dvec3(4, 0, 0), glm::dvec3(0, 2, 0)};
        const std::optional<TriangleHit> hit = intersectTriangle({{1, 0.5, 3}, {0, 0, -1}}, v);
        QVERIFY(hit);
        QCOMPARE(hit->t, 3.0);
        QCOMPARE(hit->barycentric.x, 0.5);
        QCOMPARE(hit->barycentric.y, 0.25);
        QCOMPARE(hit->barycentric.z, 0.25);
    }

    void obliqueHitsMatchExtendedPrecision()
    {
        // 2000 random triangles of size 1 near the origin, seen from 10 away at random angles.
        std::mt19937_64 random(13);
        double worst = 0.0, worstT = 0.0;
        const int failures = checkAimedRays(glm::dvec3(0.3, -0.2, 0.1), 1.0, 10.0, 2000, random, &worst, &worstT);
        qInfo("worst error %.3g of its tolerance; worst relative error of t %.3g", worst, worstT);
        QCOMPARE(failures, 0);
    }

    void backFaceIsHitToo()
    {
        // Both sides are surfaces: the same point from below, with the same barycentrics.
        const Vertices v {glm::dvec3(0, 0, 0), glm::dvec3(4, 0, 0), glm::dvec3(0, 2, 0)};
        const std::optional<TriangleHit> hit = intersectTriangle({{1, 0.5, -2}, {0, 0, 1}}, v);
        QVERIFY(hit);
        QCOMPARE(hit->t, 2.0);
        QCOMPARE(hit->barycentric.y, 0.25);
        QCOMPARE(hit->barycentric.z, 0.25);
    }

    void pointsBehindTheOriginAreMissed()
    {
        const Vertices v {glm::dvec3(0, 0, 0), glm::dvec3(4, 0, 0), glm::dvec3(0, 2, 0)};
        QVERIFY(!intersectTriangle({{1, 0.5, 3}, {0, 0, 1}}, v));
        // Starting on the triangle itself: t = 0 is not a hit.
        QVERIFY(!intersectTriangle({{1, 0.5, 0}, {0, 0, -1}}, v));
    }

    void raysOutsideMissAndEdgesAndCornersHit()
    {
        // Edges and corners are inside; just beyond them is outside.
        const Vertices v {glm::dvec3(0, 0, 0), glm::dvec3(4, 0, 0), glm::dvec3(0, 2, 0)};
        const auto down = [&](double x, double y) { return intersectTriangle({{x, y, 1}, {0, 0, -1}}, v); };
        for (const glm::dvec2 p : {glm::dvec2(0, 0), glm::dvec2(4, 0), glm::dvec2(0, 2), glm::dvec2(2, 0),
                 glm::dvec2(0, 1), glm::dvec2(2, 1)})
            QVERIFY2(down(p.x, p.y), qPrintable(QStringLiteral("(%1, %2)").arg(p.x).arg(p.y)));
        const double ulp = 0x1p-50;
        for (const glm::dvec2 p : {glm::dvec2(-ulp, 0.5), glm::dvec2(1, -ulp), glm::dvec2(2 + 2 * ulp, 1 + ulp),
                 glm::dvec2(4 + 4 * ulp, 0), glm::dvec2(5, 5)})
            QVERIFY2(!down(p.x, p.y), qPrintable(QStringLiteral("(%1, %2)").arg(p.x).arg(p.y)));
    }

    void sharedEdgeHitsBothOrOneNeverNeither()
    {
        // Two triangles of a bent quad share the edge from a to b (not axis-aligned, and not
        // exact in binary). Rays from random origins in front of both (where the edge is no
        // silhouette) at random points of the edge, which the interpolation rounds off it,
        // hit one or both. A ray exactly through a point of an edge hits both triangles.
        const glm::dvec3 a(0.1, 0.2, 0.3), b(1.7, 0.9, -0.4), c(0.3, 1.9, 0.2), d(1.2, -1.1, 0.6);
        Triangle first, second;
        first.vertices = {a, b, c};
        second.vertices = {b, a, d};
        std::mt19937_64 random(7);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        int rays = 0, both = 0;
        while (rays < 20000) {
            const double s = unit(random);
            const glm::dvec3 target = (1.0 - s) * a + s * b;
            const glm::dvec3 origin = target + 3.0 * randomDirection(random);
            if (!inFrontOfAll(origin, {&first, &second}))
                continue;
            const Ray ray = rayToward(origin, target);
            ++rays;
            const int hits = hitCount(ray, {first, second});
            if (hits == 0)
                QFAIL(qPrintable(
                    QStringLiteral("ray %1 at s = %2 slipped through the edge").arg(rays).arg(s, 0, 'g', 17)));
            both += hits == 2 ? 1 : 0;
        }
        qInfo("%d rays at the shared edge: %d hit both triangles", rays, both);

        // Exactly through: straight down (no rounding in D) at the midpoint of an edge exact
        // in binary, and at the shared vertex a (a - O is then parallel to D, exactly).
        const glm::dvec3 p(0, 0, 0), q(2, 2, 0);
        const Vertices left {p, q, glm::dvec3(0, 2, 0)}, right {q, p, glm::dvec3(2, 0, 0)};
        const Ray throughMidpoint {{1, 1, 3}, {0, 0, -1}};
        QVERIFY(intersectTriangle(throughMidpoint, left));
        QVERIFY(intersectTriangle(throughMidpoint, right));
        const Ray throughVertex {{a.x, a.y, 5}, {0, 0, -1}};
        QCOMPARE(hitCount(throughVertex, {first, second}), 2);
    }

    void sharedVertexIsHitByAtLeastOneTriangle()
    {
        // A fan of 7 triangles around the apex of a low cone; rays from every direction in
        // front of all of them, aimed at the apex or within rounding of it, hit some triangle.
        const glm::dvec3 apex(0.3, 0.1, 0.7);
        std::vector<Triangle> fan;
        const int sides = 7;
        for (int k = 0; k < sides; ++k) {
            const auto rim = [&](int i) {
                const double angle = 2.0 * M_PI * i / sides + 0.1;
                return apex + glm::dvec3(std::cos(angle), std::sin(angle), -0.3);
            };
            Triangle triangle;
            triangle.vertices = {apex, rim(k), rim(k + 1)};
            fan.push_back(triangle);
        }
        std::vector<const Triangle *> all;
        for (const Triangle &t : fan)
            all.push_back(&t);
        std::mt19937_64 random(11);
        std::uniform_real_distribution<double> jitter(-1e-15, 1e-15);
        int rays = 0;
        while (rays < 20000) {
            const glm::dvec3 origin = apex + 2.0 * randomDirection(random);
            if (!inFrontOfAll(origin, all))
                continue;
            const glm::dvec3 offset = rays % 2 ? glm::dvec3(jitter(random), jitter(random), 0.0) : glm::dvec3(0.0);
            const Ray ray = rayToward(origin, apex + offset);
            ++rays;
            if (hitCount(ray, fan) == 0)
                QFAIL(qPrintable(QStringLiteral("ray %1 slipped through the apex").arg(rays)));
        }
    }

    void rayInThePlaneIsAMiss()
    {
        // Seen edge-on: through the triangle's interior, along an edge, and through a corner.
        const Vertices v {glm::dvec3(0, 0, 0), glm::dvec3(4, 0, 0), glm::dvec3(0, 2, 0)};
        QVERIFY(!intersectTriangle({{-1, 0.5, 0}, {1, 0, 0}}, v));
        QVERIFY(!intersectTriangle({{-1, 0, 0}, {1, 0, 0}}, v));
        QVERIFY(!intersectTriangle(rayToward({-1, -1, 0}, {0, 0, 0}), v));
    }

    void grazingRayHitsWhereTheLineMeetsThePlane()
    {
        // 1e-6 radians above the plane z = 0, coming down onto (1, 0.5): t = 1/sin(1e-6) from
        // a start at height 1, compared with the extended-precision solution.
        const Vertices v {glm::dvec3(0, 0, 0), glm::dvec3(4e6, 0, 0), glm::dvec3(0, 2, 0)};
        const double angle = 1e-6;
        const Ray ray {{1.0 - std::cos(angle) / std::sin(angle), 0.5, 1.0}, {std::cos(angle), 0, -std::sin(angle)}};
        const std::optional<TriangleHit> hit = intersectTriangle(ray, v);
        QVERIFY(hit);
        const ExactHit exact = solveExtended(ray, v);
        const double error = errorInTolerances(*hit, exact, tolerance(ray, v));
        qInfo("grazing t %.17g, extended %.17Lg: %.3g of the tolerance", hit->t, exact.t, error);
        QVERIFY(error <= 1.0);
    }

    void degenerateTrianglesAreMissedWithoutNaN()
    {
        // Zero area: three points on a line, two points equal, all three equal.
        const Ray ray {{1, 0, 5}, {0, 0, -1}};
        QVERIFY(!intersectTriangle(ray, {glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(2, 0, 0)}));
        QVERIFY(!intersectTriangle(ray, {glm::dvec3(0, -1, 0), glm::dvec3(2, 1, 0), glm::dvec3(2, 1, 0)}));
        QVERIFY(!intersectTriangle(ray, {glm::dvec3(1, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(1, 0, 0)}));
        // And a line seen end-on through its points.
        QVERIFY(!intersectTriangle(
            {{0, 0, 5}, {0, 0, -1}}, {glm::dvec3(0, 0, 0), glm::dvec3(0, 0, 1), glm::dvec3(0, 0, 2)}));
    }

    void hugeAndTinyTrianglesFarFromTheOriginMatchExtendedPrecision()
    {
        // v - O is rounded relative to itself (and exact where v and O are within a factor
        // of 2), so precision follows the distances from the ray's origin, not from the
        // world's: a triangle of size 1e-3 at 3e6 seen from 0.05 away, one of size 1 at
        // 8.7e7 seen from 20, and a huge one (1e5, seen from 3e5 away) all hold their tolerance.
        std::mt19937_64 random(17);
        double worstTiny = 0.0, worstHuge = 0.0, worstFar = 0.0, tTiny = 0.0, tHuge = 0.0, tFar = 0.0;
        const int tiny = checkAimedRays({1e6, -2e6, 3e6}, 1e-3, 0.05, 1000, random, &worstTiny, &tTiny);
        const int huge = checkAimedRays({-3e3, 1e3, 2e3}, 1e5, 3e5, 1000, random, &worstHuge, &tHuge);
        const int far = checkAimedRays({5e7, 5e7, -5e7}, 1.0, 20.0, 1000, random, &worstFar, &tFar);
        qInfo("worst error in tolerances (relative error of t): tiny %.3g (%.3g), huge %.3g (%.3g), far %.3g (%.3g)",
            worstTiny, tTiny, worstHuge, tHuge, worstFar, tFar);
        QCOMPARE(tiny, 0);
        QCOMPARE(huge, 0);
        QCOMPARE(far, 0);
    }

    void closedMeshesLeakNoRayAimedAtTheirEdgesAndVertices()
    {
        // Rays from outside at every vertex, at edge midpoints and at random points of every
        // edge of an octahedron and of an icosphere (off the origin, so that the vertex
        // coordinates are not exact), each from 12 random directions in front of the faces
        // around the point aimed at: each meets the mesh no later than where it was aimed.
        std::mt19937_64 random(19);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        const glm::dvec3 octahedronCenter(0.3, -1.7, 2.9), icosphereCenter(-4.1, 0.7, 1.3);
        const std::vector<std::pair<glm::dvec3, std::vector<Triangle>>> meshes {
            {octahedronCenter, test::placedTriangles(test::octahedron(), octahedronCenter, 1.3, test::Normals::Flat)},
            {icosphereCenter, test::placedTriangles(test::icosphere(2), icosphereCenter, 2.1, test::Normals::Flat)},
        };
        int rays = 0;
        for (const auto &[center, mesh] : meshes) {
            // The meshes are wound outward: every face's normal points away from the centre.
            for (const Triangle &t : mesh) {
                const glm::dvec3 n = glm::cross(t.vertices[1] - t.vertices[0], t.vertices[2] - t.vertices[0]);
                QVERIFY(glm::dot(n, t.vertices[0] - center) > 0.0);
            }
            for (const Triangle &triangle : mesh) {
                for (int edge = 0; edge < 3; ++edge) {
                    const glm::dvec3 a = triangle.vertices[edge], b = triangle.vertices[(edge + 1) % 3];
                    for (int n = 0; n < 12; ++n) {
                        // n = 0: the vertex a; n = 1: the midpoint; else a random point.
                        const double s = n == 0 ? 0.0 : n == 1 ? 0.5 : unit(random);
                        const glm::dvec3 target = (1.0 - s) * a + s * b;
                        std::vector<const Triangle *> around;
                        for (const Triangle &other : mesh) {
                            const auto has = [&](const glm::dvec3 &p) {
                                return other.vertices[0] == p || other.vertices[1] == p || other.vertices[2] == p;
                            };
                            if (has(a) && (s == 0.0 || has(b)))
                                around.push_back(&other);
                        }
                        glm::dvec3 origin;
                        do
                            origin = target + (5.0 + 4.0 * unit(random)) * randomDirection(random);
                        while (!inFrontOfAll(origin, around));
                        const Ray ray = rayToward(origin, target);
                        ++rays;
                        bool reached = false;
                        for (const Triangle &other : mesh) {
                            const std::optional<TriangleHit> hit = intersectTriangle(ray, other.vertices);
                            reached = reached || (hit && hit->t <= glm::length(target - ray.origin) * (1.0 + 1e-12));
                        }
                        if (!reached)
                            QFAIL(qPrintable(QStringLiteral("ray %1 at s = %2 of an edge leaked").arg(rays).arg(s)));
                    }
                }
            }
        }
        qInfo("%d rays aimed at edges and vertices, none leaked", rays);
    }
};

QTEST_GUILESS_MAIN(TriangleIntersectionTest)
#include "test_reference_triangle_intersection.moc"
