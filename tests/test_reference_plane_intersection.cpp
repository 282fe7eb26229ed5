// Tests for app/reference/PlaneIntersection: the bounded parallelogram of §5.4, its
// inclusive edges and corners, and rays parallel or nearly parallel to it.
#include "reference/PlaneIntersection.h"

#include <QtTest>

#include <glm/geometric.hpp>

#include <cmath>

using namespace rt::reference;

namespace {

// A 2 x 3 rectangle in the plane z = 0 whose corner is (1, 1, 0): width along +X,
// height along +Y, normal width x height = +Z. Heights above z = 0 are exact in binary,
// so a ray's distance to the plane carries no rounding of its own.
const glm::dvec3 corner(1, 1, 0);
const glm::dvec3 width(2, 0, 0);
const glm::dvec3 height(0, 3, 0);

// A ray from z = 5 straight down -Z onto the plane point corner + u width + v height.
Ray rayOnto(double u, double v)
{
    const glm::dvec3 target = corner + u * width + v * height;
    return {target + glm::dvec3(0, 0, 5), {0, 0, -1}};
}

} // namespace

class PlaneIntersectionTest : public QObject {
    Q_OBJECT
private slots:
    void rayInsideHitsAtItsUv()
    {
        const std::optional<PlaneHit> hit = intersectPlane(rayOnto(0.25, 0.5), corner, width, height);
        QVERIFY(hit);
        QCOMPARE(hit->t, 5.0);
        QCOMPARE(hit->u, 0.25);
        QCOMPARE(hit->v, 0.5);
    }

    void rayFromBehindHitsToo()
    {
        // Both sides are surfaces: a ray travelling along the normal hits at the same (u, v).
        const Ray ray {corner + 0.75 * width + 0.125 * height - glm::dvec3(0, 0, 2), {0, 0, 1}};
        const std::optional<PlaneHit> hit = intersectPlane(ray, corner, width, height);
        QVERIFY(hit);
        QCOMPARE(hit->t, 2.0);
        QCOMPARE(hit->u, 0.75);
        QCOMPARE(hit->v, 0.125);
    }

    void obliqueRayHitsWhereTheLineMeetsThePlane()
    {
        // From (0, 0, 3) along (1, 1, -2)/sqrt(6): z = 0 is reached at (1.5, 1.5, 0),
        // t = 1.5 sqrt(6), which is u = 0.25, v = 1/6 on the rectangle.
        const Ray ray {{0, 0, 3}, glm::normalize(glm::dvec3(1, 1, -2))};
        const std::optional<PlaneHit> hit = intersectPlane(ray, corner, width, height);
        QVERIFY(hit);
        QVERIFY(std::abs(hit->t - 1.5 * std::sqrt(6.0)) < 1e-14);
        QVERIFY(std::abs(hit->u - 0.25) < 1e-15);
        QVERIFY(std::abs(hit->v - 1.0 / 6.0) < 1e-15);
    }

    void skewParallelogramUsesItsOwnAxes()
    {
        // Width (2, 0, 0) and height (1, 1, 0) are not orthogonal: the point (2, 0.5) is
        // 0.75 width + 0.5 height from the origin corner.
        const glm::dvec3 skewHeight(1, 1, 0);
        const std::optional<PlaneHit> hit
            = intersectPlane({{2.0, 0.5, 1}, {0, 0, -1}}, glm::dvec3(0.0), width, skewHeight);
        QVERIFY(hit);
        QCOMPARE(hit->u, 0.75);
        QCOMPARE(hit->v, 0.5);
    }

    void rayOutsideMisses_data()
    {
        QTest::addColumn<double>("u");
        QTest::addColumn<double>("v");
        QTest::newRow("left") << -0.01 << 0.5;
        QTest::newRow("right") << 1.01 << 0.5;
        QTest::newRow("below") << 0.5 << -0.01;
        QTest::newRow("above") << 0.5 << 1.01;
        QTest::newRow("diagonal") << 1.01 << 1.01;
    }

    void rayOutsideMisses()
    {
        QFETCH(double, u);
        QFETCH(double, v);
        QVERIFY(!intersectPlane(rayOnto(u, v), corner, width, height));
    }

    void edgesAndCornersBelongToThePlane_data()
    {
        QTest::addColumn<double>("u");
        QTest::addColumn<double>("v");
        QTest::newRow("corner 00") << 0.0 << 0.0;
        QTest::newRow("corner 10") << 1.0 << 0.0;
        QTest::newRow("corner 01") << 0.0 << 1.0;
        QTest::newRow("corner 11") << 1.0 << 1.0;
        QTest::newRow("edge u=0") << 0.0 << 0.5;
        QTest::newRow("edge u=1") << 1.0 << 0.5;
        QTest::newRow("edge v=0") << 0.5 << 0.0;
        QTest::newRow("edge v=1") << 0.5 << 1.0;
    }

    void edgesAndCornersBelongToThePlane()
    {
        // docs/tracing-conventions.md: 0 <= u <= 1 and 0 <= v <= 1, both ends included. The
        // corner and axes here are exact in binary, so u and v come out exactly 0 or 1.
        QFETCH(double, u);
        QFETCH(double, v);
        const std::optional<PlaneHit> hit = intersectPlane(rayOnto(u, v), corner, width, height);
        QVERIFY(hit);
        QCOMPARE(hit->u, u);
        QCOMPARE(hit->v, v);
    }

    void planeBehindTheRayIsMissed() { QVERIFY(!intersectPlane({{2, 2, 4}, {0, 0, 1}}, corner, width, height)); }

    void parallelRaysMiss()
    {
        // N.D = 0: above the plane, and lying in it, the ray never crosses it.
        QVERIFY(!intersectPlane({{0, 2, 1}, {1, 0, 0}}, corner, width, height));
        QVERIFY(!intersectPlane({{0, 2, 0}, {1, 0, 0}}, corner, width, height));
    }

    void nearlyParallelRayHitsWhereTheSlopeSays_data()
    {
        QTest::addColumn<double>("slope");
        QTest::newRow("1e-3") << 1e-3;
        QTest::newRow("1e-6") << 1e-6;
        QTest::newRow("1e-9") << 1e-9;
    }

    void nearlyParallelRayHitsWhereTheSlopeSays()
    {
        // A ray `slope` above the plane descending by slope per unit along +X meets it one
        // unit ahead, at x = 2: u = 0.5 and v = 1/3 whatever the slope.
        QFETCH(double, slope);
        const Ray ray {{1.0, 2.0, slope}, glm::normalize(glm::dvec3(1.0, 0.0, -slope))};
        const std::optional<PlaneHit> hit = intersectPlane(ray, corner, width, height);
        QVERIFY(hit);
        qInfo("slope %g: u %.17g v %.17g t %.17g", slope, hit->u, hit->v, hit->t);
        QVERIFY(std::abs(hit->u - 0.5) < 1e-12);
        QVERIFY(std::abs(hit->v - 1.0 / 3.0) < 1e-12);
        QVERIFY(std::abs(hit->t - std::sqrt(1.0 + slope * slope)) < 1e-12);
    }

    void nearlyParallelRayBeyondTheEdgeMisses()
    {
        // The same ray starting higher meets the plane Pi past the rectangle's far edge.
        const double slope = 1e-9;
        const Ray ray {{1.0, 2.0, 5.0 * slope}, glm::normalize(glm::dvec3(1.0, 0.0, -slope))};
        QVERIFY(!intersectPlane(ray, corner, width, height));
    }
};

QTEST_GUILESS_MAIN(PlaneIntersectionTest)
#include "test_reference_plane_intersection.moc"
