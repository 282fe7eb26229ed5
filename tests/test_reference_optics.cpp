// Tests for app/reference/Optics: reflection, Snell's law and the Fresnel reflectance of the
// design document §5.5 against their closed forms and limits.
#include "reference/Optics.h"

#include <QtTest>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>

using namespace rt::reference;

namespace {

// The surface of every test: normal +Z, the incident ray arriving from above.
const glm::dvec3 normal(0, 0, 1);

// Unit direction arriving at incidence angle theta (radians) in the XZ plane.
glm::dvec3 incidentAt(double theta)
{
    return {std::sin(theta), 0.0, -std::cos(theta)};
}

double degrees(double d)
{
    return d * glm::pi<double>() / 180.0;
}

bool isFinite(const glm::dvec3 &v)
{
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

} // namespace

class OpticsTest : public QObject {
    Q_OBJECT
private slots:
    void reflectionMirrorsAboutTheNormal()
    {
        // Angle in = angle out, tangential part kept: (sin, 0, -cos) -> (sin, 0, cos).
        const glm::dvec3 r = reflect(incidentAt(degrees(30)), normal);
        QVERIFY(std::abs(r.x - 0.5) < 1e-15);
        QCOMPARE(r.y, 0.0);
        QVERIFY(std::abs(r.z - std::sqrt(3.0) / 2.0) < 1e-15);
        QVERIFY(std::abs(glm::length(r) - 1.0) < 1e-15);
    }

    void normalIncidenceReflectanceIsSquaredIndexRatio_data()
    {
        QTest::addColumn<double>("eta");
        for (double eta : {0.1, 0.67, 1.5, 10.0})
            QTest::newRow(qPrintable(QString::number(eta))) << eta;
    }

    void normalIncidenceReflectanceIsSquaredIndexRatio()
    {
        // cos(theta_i) = cos(theta_t) = 1: rs = (1 - eta)/(1 + eta) = -rp, kr = rs^2.
        QFETCH(double, eta);
        const Refraction r = refraction(incidentAt(0.0), normal, eta);
        const double expected = std::pow((1.0 - eta) / (1.0 + eta), 2.0);
        qInfo("eta %g: kr %.17g, expected %.17g", eta, r.kr, expected);
        QVERIFY(std::abs(r.kr - expected) < 1e-15);
        QVERIFY(r.transmitted);
        QVERIFY(glm::length(*r.transmitted - incidentAt(0.0)) < 1e-15);
    }

    void brewsterAngleReflectsOnlySPolarisation()
    {
        // At tan(theta_i) = eta the reflected and refracted rays are perpendicular: rp = 0 and
        // rs = (1 - eta^2)/(1 + eta^2), -5/13 for eta = 1.5, so kr = (5/13)^2 / 2 = 25/338.
        const Refraction r = refraction(incidentAt(std::atan(1.5)), normal, 1.5);
        qInfo("Brewster: kr %.17g, expected %.17g", r.kr, 25.0 / 338.0);
        QVERIFY(std::abs(r.kr - 25.0 / 338.0) < 1e-15);
    }

    void indexOneChangesNothing()
    {
        // eta = 1 is no interface: the ray goes on unchanged and nothing is reflected.
        for (double theta = 0.0; theta < 89.5; theta += 5.0) {
            const glm::dvec3 incident = incidentAt(degrees(theta));
            const Refraction r = refraction(incident, normal, 1.0);
            QVERIFY(r.transmitted);
            QVERIFY2(glm::length(*r.transmitted - incident) < 1e-15, qPrintable(QString::number(theta)));
            QVERIFY2(r.kr < 1e-30, qPrintable(QStringLiteral("theta %1: kr %2").arg(theta).arg(r.kr)));
        }
    }

    void totalInternalReflectionBeyondTheCriticalAngle()
    {
        // Leaving glass (eta = 1 / 1.5): the critical angle is asin(1 / 1.5) ~ 41.8 degrees.
        // Beyond it everything is reflected and no direction is made up; just before it some
        // light still gets out.
        const double eta = 1.0 / 1.5;
        const double critical = std::asin(eta);
        for (double theta : {critical + 1e-9, degrees(45), degrees(60), degrees(89.9), degrees(90)}) {
            const Refraction r = refraction(incidentAt(theta), normal, eta);
            QCOMPARE(r.kr, 1.0);
            QVERIFY(!r.transmitted);
        }
        const Refraction below = refraction(incidentAt(critical - 1e-6), normal, eta);
        QVERIFY(below.transmitted && isFinite(*below.transmitted));
        QVERIFY(std::isfinite(below.kr) && below.kr < 1.0);
        qInfo("critical angle %.6f deg: kr just below %.6f", critical * 180.0 / glm::pi<double>(), below.kr);
    }

    void grazingIncidenceReflectsEverything()
    {
        // theta_i = 90 degrees exactly (cos(pi/2) rounds to 6e-17, so the direction is
        // written out): rs = rp = -1 for eta > 1, and no 0/0 for eta = 1.
        for (double eta : {1.0, 1.5, 10.0}) {
            const Refraction r = refraction({1.0, 0.0, 0.0}, normal, eta);
            QVERIFY2(std::abs(r.kr - 1.0) < 1e-15, qPrintable(QStringLiteral("eta %1: kr %2").arg(eta).arg(r.kr)));
            if (r.transmitted)
                QVERIFY(isFinite(*r.transmitted));
        }
    }

    void refractionObeysSnellsLaw_data()
    {
        QTest::addColumn<double>("eta");
        for (double eta : {0.1, 0.67, 1.5, 10.0})
            QTest::newRow(qPrintable(QString::number(eta))) << eta;
    }

    void refractionObeysSnellsLaw()
    {
        // sin(theta_i) = eta sin(theta_t), T in the plane of incidence on the far side of the
        // surface, bent the same way round the normal as the incident ray.
        QFETCH(double, eta);
        double worst = 0.0;
        for (double theta = 0.0; theta <= 89.0; theta += 1.0) {
            const glm::dvec3 incident = incidentAt(degrees(theta));
            const Refraction r = refraction(incident, normal, eta);
            if (!r.transmitted)
                continue;
            const glm::dvec3 &t = *r.transmitted;
            const double sinI = glm::length(glm::cross(incident, normal));
            const double sinT = glm::length(glm::cross(t, normal));
            worst = std::max(worst, std::abs(sinI - eta * sinT));
            QCOMPARE(t.y, 0.0);
            QVERIFY(t.z < 0.0);
            QVERIFY(t.x >= 0.0);
        }
        qInfo("eta %g: worst |sin(theta_i) - eta sin(theta_t)| %.3g", eta, worst);
        QVERIFY(worst < 1e-14);
    }

    void outputsAreUnitLengthAndReflectanceInUnitInterval_data()
    {
        QTest::addColumn<double>("eta");
        for (double eta : {0.1, 0.67, 1.5, 10.0})
            QTest::newRow(qPrintable(QString::number(eta))) << eta;
    }

    void outputsAreUnitLengthAndReflectanceInUnitInterval()
    {
        // A sweep over every tenth of a degree, grazing included.
        QFETCH(double, eta);
        double worstLength = 0.0;
        int transmitted = 0;
        for (int tenth = 0; tenth <= 900; ++tenth) {
            const glm::dvec3 incident = incidentAt(degrees(tenth / 10.0));
            const Refraction r = refraction(incident, normal, eta);
            QVERIFY2(
                r.kr >= 0.0 && r.kr <= 1.0, qPrintable(QStringLiteral("angle %1: kr %2").arg(tenth / 10.0).arg(r.kr)));
            worstLength = std::max(worstLength, std::abs(glm::length(reflect(incident, normal)) - 1.0));
            if (r.transmitted) {
                ++transmitted;
                worstLength = std::max(worstLength, std::abs(glm::length(*r.transmitted) - 1.0));
            }
        }
        qInfo("eta %g: %d of 901 angles transmit, worst | |d| - 1 | %.3g", eta, transmitted, worstLength);
        QVERIFY(worstLength < 1e-14);
    }
};

QTEST_GUILESS_MAIN(OpticsTest)
#include "test_reference_optics.moc"
