// Tests for app/reference/SphereIntersection: hit distances against closed forms, the
// grazing and inside cases, and the precision the robust quadratic keeps where the
// textbook one of §5.3 loses digits.
#include "reference/RayOffset.h"
#include "reference/SphereIntersection.h"

#include <QtTest>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

using namespace rt::reference;

namespace {

double relativeError(double value, double expected)
{
    return std::abs(value - expected) / std::abs(expected);
}

// The textbook form of §5.3, t = (-b -+ sqrt(b^2 - 4ac)) / 2a, kept here only to show
// what the robust form in SphereIntersection.cpp gains over it.
std::optional<double> textbookNearestRoot(const Ray &ray, const glm::dvec3 &center, double radius)
{
    const glm::dvec3 f = ray.origin - center;
    const double a = glm::dot(ray.direction, ray.direction);
    const double b = 2.0 * glm::dot(ray.direction, f);
    const double c = glm::dot(f, f) - radius * radius;
    const double discriminant = b * b - 4.0 * a * c;
    if (discriminant < 0.0)
        return std::nullopt;
    const double near = (-b - std::sqrt(discriminant)) / (2.0 * a);
    const double far = (-b + std::sqrt(discriminant)) / (2.0 * a);
    return near > 0.0 ? near : far;
}

} // namespace

class SphereIntersectionTest : public QObject {
    Q_OBJECT
private slots:
    void headOnRayHitsAtDistanceMinusRadius()
    {
        // Unit sphere at the origin, ray from z = 5 toward it: roots 5 - 1 and 5 + 1.
        const std::optional<SphereRoots> roots = sphereRoots({{0, 0, 5}, {0, 0, -1}}, glm::dvec3(0.0), 1.0);
        QVERIFY(roots);
        QCOMPARE(roots->t0, 4.0);
        QCOMPARE(roots->t1, 6.0);
        QCOMPARE(*intersectSphere({{0, 0, 5}, {0, 0, -1}}, glm::dvec3(0.0), 1.0), 4.0);
    }

    void offAxisRayHitsAtPythagoreanDistance()
    {
        // Ray at distance 0.6 from the centre of a unit sphere: the chord's half length is 0.8.
        const std::optional<double> t = intersectSphere({{0.6, 0, 5}, {0, 0, -1}}, glm::dvec3(0.0), 1.0);
        QVERIFY(t);
        QVERIFY2(relativeError(*t, 4.2) < 1e-15, qPrintable(QString::number(*t, 'g', 17)));
    }

    void obliqueRayToAnOffsetSphereHitsAtDistanceMinusRadius()
    {
        // Aimed at the centre from 10 away along a diagonal: the hit is at 10 - r.
        const glm::dvec3 center(1, 2, 3);
        const glm::dvec3 direction = glm::normalize(glm::dvec3(1, 1, 1));
        const std::optional<double> t = intersectSphere({center - 10.0 * direction, direction}, center, 2.0);
        QVERIFY(t);
        QVERIFY2(relativeError(*t, 8.0) < 1e-14, qPrintable(QString::number(*t, 'g', 17)));
    }

    void sphereBehindTheRayIsMissed() { QVERIFY(!intersectSphere({{0, 0, 5}, {0, 0, 1}}, glm::dvec3(0.0), 1.0)); }

    void originInsideTakesTheFarRoot()
    {
        // From the centre every direction leaves at t = r; off centre at sqrt(r^2 - x^2).
        QCOMPARE(*intersectSphere({{0, 0, 0}, {0, 1, 0}}, glm::dvec3(0.0), 2.5), 2.5);
        const std::optional<SphereRoots> roots = sphereRoots({{0.3, 0, 0}, {0, 0, 1}}, glm::dvec3(0.0), 1.0);
        QVERIFY(roots && roots->t0 < 0.0);
        const std::optional<double> t = intersectSphere({{0.3, 0, 0}, {0, 0, 1}}, glm::dvec3(0.0), 1.0);
        QVERIFY(t);
        QVERIFY2(relativeError(*t, std::sqrt(0.91)) < 1e-15, qPrintable(QString::number(*t, 'g', 17)));
    }

    void tangentRayTouchesOnce()
    {
        // Line at distance exactly r: discriminant 0, both roots at the touching point.
        const std::optional<SphereRoots> roots = sphereRoots({{1, 0, 5}, {0, 0, -1}}, glm::dvec3(0.0), 1.0);
        QVERIFY(roots);
        QCOMPARE(roots->t0, 5.0);
        QCOMPARE(roots->t1, 5.0);
    }

    void grazingRayJustInsideHitsJustOutsideMisses_data()
    {
        QTest::addColumn<double>("delta");
        QTest::newRow("1e-6") << 1e-6;
        QTest::newRow("1e-9") << 1e-9;
        QTest::newRow("1e-12") << 1e-12;
    }

    void grazingRayJustInsideHitsJustOutsideMisses()
    {
        // Lines at distance 1 -+ delta from a unit sphere's centre: the discriminant is
        // 4 (1 + x)(1 - x), tiny and positive inside, tiny and negative outside. The hit is
        // at 5 - sqrt((1 - x)(1 + x)), written in factors to keep the expectation exact.
        QFETCH(double, delta);
        const double inside = 1.0 - delta;
        const std::optional<SphereRoots> hit = sphereRoots({{inside, 0, 5}, {0, 0, -1}}, glm::dvec3(0.0), 1.0);
        QVERIFY(hit);
        const double halfChord = std::sqrt((1.0 - inside) * (1.0 + inside));
        qInfo("delta %g: near root %.17g, expected %.17g", delta, hit->t0, 5.0 - halfChord);
        QVERIFY(relativeError(hit->t0, 5.0 - halfChord) < 1e-15);
        QVERIFY(relativeError(hit->t1, 5.0 + halfChord) < 1e-15);
        QVERIFY(!sphereRoots({{1.0 + delta, 0, 5}, {0, 0, -1}}, glm::dvec3(0.0), 1.0));
    }

    void tinyDistantSphereKeepsFullPrecision()
    {
        // r = 1e-3 at distance 1e3, the ray 6e-4 off its centre: t = 1e3 - sqrt(r^2 - 6e-4^2).
        // b^2 and 4ac are ~4e6 and differ by ~3e-6: the textbook discriminant keeps ~4 digits.
        const double radius = 1e-3, offset = 6e-4;
        const glm::dvec3 center(0, 0, 1e3);
        const Ray ray {{offset, 0, 0}, {0, 0, 1}};
        const double expected = 1e3 - std::sqrt((radius - offset) * (radius + offset));
        const double robust = relativeError(*intersectSphere(ray, center, radius), expected);
        const double textbook = relativeError(*textbookNearestRoot(ray, center, radius), expected);
        qInfo("tiny sphere: relative error robust %.3g, textbook %.3g", robust, textbook);
        QVERIFY(robust < 1e-12);
        QVERIFY(textbook > robust);
    }

    void hugeGroundSphereKeepsFullPrecision()
    {
        // Ground of radius 1e4 below a viewer 1.5 above it, rays straight down at distances x
        // from the top: t = h + x^2 / (R + sqrt((R - x)(R + x))), a sum of positive terms.
        // In the textbook form |f|^2 - R^2 (~1e8 - 1e8 = ~3e4) and -b - sqrt(discriminant)
        // each cancel about 4 of the 16 digits; the worst case over a row of rays is compared.
        const double radius = 1e4, height = 1.5;
        const glm::dvec3 center(0, -radius, 0);
        double robust = 0.0, textbook = 0.0;
        for (double x = 0.25; x < 40.0; x += 0.37) {
            const Ray ray {{x, height, 0}, {0, -1, 0}};
            const double expected = height + x * x / (radius + std::sqrt((radius - x) * (radius + x)));
            robust = std::max(robust, relativeError(*intersectSphere(ray, center, radius), expected));
            textbook = std::max(textbook, relativeError(*textbookNearestRoot(ray, center, radius), expected));
        }
        qInfo("ground sphere: worst relative error robust %.3g, textbook %.3g", robust, textbook);
        QVERIFY(robust < 1e-12);
        QVERIFY(textbook > robust);
    }

    void spawnedRaysDoNotReintersectTheirSphere()
    {
        // pbrt's Reintersect test: rays leaving points on spheres of many sizes, offset by
        // the conventions' eps(P) to the side they travel into, never hit their own
        // surface on the way out, and from inside reach the far side, not the near one.
        int checked = 0;
        for (double radius : {1e-2, 1.0, 1e2, 1e4}) {
            const glm::dvec3 center(3.0, -radius, 2.0);
            for (int k = 0; k < 200; ++k) {
                // Points and directions on golden-angle spirals: evenly spread, no randomness.
                const double z = 1.0 - (k + 0.5) / 100.0;
                const double phi = k * 2.399963229728653;
                const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
                const glm::dvec3 normal(s * std::cos(phi), z, s * std::sin(phi));
                const glm::dvec3 point = center + radius * normal;
                const glm::dvec3 tangent = glm::normalize(glm::cross(normal, glm::dvec3(0.3, 0.5, 0.7)));
                const double tilt = 1e-6 + (k % 10) * 0.17;
                const glm::dvec3 outward = glm::normalize(tangent + tilt * normal);
                const glm::dvec3 inward = glm::normalize(tangent - tilt * normal);
                const glm::dvec3 camera(0.0);
                const double minOffset = sphereMinOffset(radius);
                QVERIFY(!intersectSphere(
                    {offsetRayOrigin(point, normal, outward, camera, minOffset), outward}, center, radius));
                const std::optional<double> far = intersectSphere(
                    {offsetRayOrigin(point, normal, inward, camera, minOffset), inward}, center, radius);
                QVERIFY(far);
                // The chord's length along the inward direction is 2 r (d . -n).
                const double chord = 2.0 * radius * glm::dot(inward, -normal);
                QVERIFY2(*far > 0.5 * chord,
                    qPrintable(QStringLiteral("r %1 k %2: t %3, chord %4").arg(radius).arg(k).arg(*far).arg(chord)));
                checked += 2;
            }
        }
        qInfo("%d spawned rays checked", checked);
    }
};

QTEST_GUILESS_MAIN(SphereIntersectionTest)
#include "test_reference_sphere_intersection.moc"
