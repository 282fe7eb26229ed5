// Tests for app/reference/LightSampling: Duff et al.'s orthonormal basis and the Vogel
// spiral of shadow-ray targets on a spherical light's disc (docs/tracing-conventions.md).
#include "reference/LightSampling.h"

#include <QtTest>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

using namespace rt;
using namespace rt::reference;

class LightSamplingTest : public QObject {
    Q_OBJECT
private slots:
    void discBasisIsRightHandedOrthonormal()
    {
        // Every direction on a golden spiral, plus the poles and the branch at w.z = 0.
        std::vector<glm::dvec3> directions = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {0, 1, 0}, {0, 0.6, -0.8}};
        for (int k = 0; k < 500; ++k) {
            const double z = 1.0 - (k + 0.5) / 250.0, phi = k * 2.399963229728653;
            const double r = std::sqrt(1.0 - z * z);
            directions.push_back({r * std::cos(phi), r * std::sin(phi), z});
        }
        double worst = 0.0;
        for (const glm::dvec3 &w : directions) {
            const DiscBasis b = discBasis(w);
            worst = std::max({worst, std::abs(glm::dot(b.s, b.t)), std::abs(glm::dot(b.s, w)),
                std::abs(glm::dot(b.t, w)), std::abs(glm::length(b.s) - 1.0), std::abs(glm::length(b.t) - 1.0),
                glm::length(glm::cross(b.s, b.t) - w)});
        }
        qInfo("%zu directions: worst orthonormality error %.3g", directions.size(), worst);
        QVERIFY(worst < 1e-14);
    }

    void pointLightIsOneRayToItsCentre()
    {
        // radius 0: one shadow ray whatever `samples` says.
        Light light;
        light.position = {1, 2, 3};
        light.samples = 16;
        QCOMPARE(shadowRayCount(light), 1);
        QCOMPARE(lightSamplePoint(light, glm::dvec3(0.0), 0), light.position);
    }

    void samplesLieOnTheDiscFacingThePoint()
    {
        // Every target is within r of C in the plane through C perpendicular to C - P.
        Light light;
        light.position = {1, 4, -2};
        light.radius = 0.5;
        light.samples = 32;
        const glm::dvec3 point(-1, 0, 1);
        const glm::dvec3 w = glm::normalize(light.position - point);
        QCOMPARE(shadowRayCount(light), 32);
        for (int k = 0; k < 32; ++k) {
            const glm::dvec3 offset = lightSamplePoint(light, point, k) - light.position;
            QVERIFY(glm::length(offset) <= light.radius);
            QVERIFY(std::abs(glm::dot(offset, w)) < 1e-15);
        }
    }

    void vogelSpiralStartsOnSAndGivesEqualAreas()
    {
        // Sample 0 sits at radius r sqrt(0.5/m) along s (angle 0); sample k at radius
        // r sqrt((k + 0.5)/m), so half of an even m lie inside r / sqrt(2), half the area.
        Light light;
        light.position = {0, 10, 0};
        light.radius = 2.0;
        light.samples = 64;
        const glm::dvec3 point(0.0);
        const DiscBasis basis = discBasis({0, 1, 0});
        const glm::dvec3 first = lightSamplePoint(light, point, 0) - light.position;
        QVERIFY(glm::length(first - light.radius * std::sqrt(0.5 / 64.0) * basis.s) < 1e-15);
        int inner = 0;
        for (int k = 0; k < 64; ++k) {
            const double radius = glm::length(lightSamplePoint(light, point, k) - light.position);
            QVERIFY(std::abs(radius - light.radius * std::sqrt((k + 0.5) / 64.0)) < 1e-14);
            inner += radius < light.radius / std::sqrt(2.0) ? 1 : 0;
        }
        QCOMPARE(inner, 32);
    }
};

QTEST_GUILESS_MAIN(LightSamplingTest)
#include "test_reference_light_sampling.moc"
