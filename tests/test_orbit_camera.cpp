// Tests for app/window/OrbitCamera: the RayWindow's viewpoint math.
#include "window/OrbitCamera.h"

#include <QtTest>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

using namespace rt;

namespace {

Camera sceneCamera()
{
    return Camera {glm::dvec3(0, 1.5, 7), glm::dvec3(0, 0.5, 0), glm::dvec3(0, 1, 0), 45.0};
}

// The angle between two vectors projected onto the plane perpendicular to up, signed
// counter-clockwise seen from above.
double horizontalAngle(glm::dvec3 a, glm::dvec3 b, const glm::dvec3 &up)
{
    a -= glm::dot(a, up) * up;
    b -= glm::dot(b, up) * up;
    return std::atan2(glm::dot(glm::cross(a, b), up), glm::dot(a, b));
}

QString describe(const glm::dvec3 &v)
{
    return QStringLiteral("(%1, %2, %3)").arg(v.x).arg(v.y).arg(v.z);
}

} // namespace

class OrbitCameraTest : public QObject {
    Q_OBJECT
private slots:
    void startsAtTheSceneCamera()
    {
        const Camera scene = sceneCamera();
        const Camera camera = OrbitCamera(scene).camera();
        QVERIFY2(glm::length(camera.position - scene.position) < 1e-12, qPrintable(describe(camera.position)));
        QVERIFY(glm::length(camera.target - scene.target) < 1e-12);
        QCOMPARE(camera.fovYDegrees, scene.fovYDegrees);
    }

    void startsAtAnOddlyTiltedSceneCamera()
    {
        // Up not along Y and not perpendicular to the view: the orbit frame follows up.
        const Camera scene {glm::dvec3(3, -2, 1), glm::dvec3(0.5, 0, 0), glm::normalize(glm::dvec3(1, 1, 0)), 60.0};
        const Camera camera = OrbitCamera(scene).camera();
        QVERIFY2(glm::length(camera.position - scene.position) < 1e-12, qPrintable(describe(camera.position)));
    }

    void horizontalPixelsTurnAroundTheTargetAtConstantDistance()
    {
        OrbitCamera orbit(sceneCamera());
        const glm::dvec3 before = orbit.position() - orbit.target();
        orbit.orbitByPixels(100.0, 0.0);
        const glm::dvec3 after = orbit.position() - orbit.target();
        const double angle = horizontalAngle(before, after, glm::dvec3(0, 1, 0));
        qInfo("100 px turned %.6f rad (expected %.6f), distance %.12f -> %.12f", angle,
            -100.0 * OrbitCamera::radiansPerPixel, glm::length(before), glm::length(after));
        // Dragging right moves the viewpoint to its left: clockwise seen from above.
        QVERIFY(std::abs(angle + 100.0 * OrbitCamera::radiansPerPixel) < 1e-12);
        QVERIFY(std::abs(glm::length(after) - glm::length(before)) < 1e-12);
        QVERIFY(std::abs(after.y - before.y) < 1e-12);
    }

    void verticalPixelsRaiseTheViewpointAndStopShortOfThePole()
    {
        OrbitCamera orbit(sceneCamera());
        const double distance = orbit.distance();
        const double startPitch = orbit.pitch();
        orbit.orbitByPixels(0.0, 50.0);
        QVERIFY(std::abs(orbit.pitch() - (startPitch + 50.0 * OrbitCamera::radiansPerPixel)) < 1e-12);
        orbit.orbitByPixels(0.0, 100000.0);
        QCOMPARE(orbit.pitch(), glm::radians(OrbitCamera::maxPitchDegrees));
        orbit.orbitByPixels(0.0, -200000.0);
        QCOMPARE(orbit.pitch(), -glm::radians(OrbitCamera::maxPitchDegrees));
        QVERIFY(std::abs(glm::length(orbit.position() - orbit.target()) - distance) < 1e-12);
    }

    void aFullTurnComesBack()
    {
        const double pixelsPerTurn = 2.0 * glm::pi<double>() / OrbitCamera::radiansPerPixel;
        OrbitCamera orbit(sceneCamera());
        for (int i = 0; i < 8; ++i)
            orbit.orbitByPixels(pixelsPerTurn / 8.0, 0.0);
        QVERIFY2(glm::length(orbit.position() - sceneCamera().position) < 1e-9, qPrintable(describe(orbit.position())));
    }

    void wheelStepScalesTheDistanceOnceSettled()
    {
        OrbitCamera orbit(sceneCamera());
        const double start = orbit.distance();
        orbit.zoomBySteps(1.0);
        QCOMPARE(orbit.distance(), start); // not yet: it glides
        QVERIFY(orbit.isZooming());
        double elapsed = 0.0;
        while (orbit.advance(0.016))
            elapsed += 0.016;
        qInfo("one notch settled in %.3f s", elapsed);
        QVERIFY(elapsed < 0.5);
        QVERIFY(std::abs(orbit.distance() - start / OrbitCamera::wheelStepFactor) < 1e-12);
    }

    void zoomGlidesMonotonically()
    {
        OrbitCamera orbit(sceneCamera());
        orbit.zoomBySteps(-3.0);
        double previous = orbit.distance();
        while (orbit.advance(0.01)) {
            QVERIFY(orbit.distance() > previous);
            QVERIFY(orbit.distance() < orbit.goalDistance());
            previous = orbit.distance();
        }
    }

    void zoomIsClamped()
    {
        OrbitCamera orbit(sceneCamera());
        const double start = orbit.distance();
        orbit.zoomBySteps(1000.0);
        orbit.advance(10.0);
        QCOMPARE(orbit.distance(), start / OrbitCamera::zoomRange);
        QCOMPARE(orbit.distance(), orbit.minDistance());
        orbit.zoomBySteps(-1000.0);
        orbit.advance(10.0);
        QCOMPARE(orbit.distance(), start * OrbitCamera::zoomRange);
        // At the clamp, one step back counts from the clamp, not from where the wheel went.
        orbit.zoomBySteps(1.0);
        orbit.advance(10.0);
        QVERIFY(std::abs(orbit.distance() - orbit.maxDistance() / OrbitCamera::wheelStepFactor) < 1e-9);
    }

    void zoomKeepsTheDirection()
    {
        OrbitCamera orbit(sceneCamera());
        const glm::dvec3 before = glm::normalize(orbit.position() - orbit.target());
        orbit.zoomBySteps(2.5);
        orbit.advance(10.0);
        const glm::dvec3 after = glm::normalize(orbit.position() - orbit.target());
        QVERIFY(glm::length(after - before) < 1e-12);
    }

    void flyingMovesViewpointAndTargetBySpeedTimesTime()
    {
        OrbitCamera orbit(sceneCamera());
        const Camera before = orbit.camera();
        orbit.fly(glm::dvec3(0, 0, 1), 0.8);
        const Camera after = orbit.camera();
        const glm::dvec3 moved = after.position - before.position;
        const glm::dvec3 forward = glm::normalize(before.target - before.position);
        QVERIFY(std::abs(glm::length(moved) - orbit.moveSpeed() * 0.8) < 1e-12);
        QVERIFY(glm::length(glm::normalize(moved) - forward) < 1e-12);
        QVERIFY(glm::length((after.target - before.target) - moved) < 1e-12);
    }

    void flyingDiagonallyIsNotFaster()
    {
        OrbitCamera orbit(sceneCamera());
        orbit.orbitByPixels(40.0, 60.0); // pitched: forward and up are not orthogonal
        const glm::dvec3 before = orbit.position();
        orbit.fly(glm::dvec3(1, 1, 1), 0.5);
        QVERIFY(std::abs(glm::length(orbit.position() - before) - orbit.moveSpeed() * 0.5) < 1e-12);
    }

    void strafingIsHorizontalAndToTheRight()
    {
        OrbitCamera orbit(sceneCamera());
        const glm::dvec3 before = orbit.position();
        orbit.fly(glm::dvec3(1, 0, 0), 1.0);
        const glm::dvec3 moved = orbit.position() - before;
        // The scene camera looks along -Z: its right is +X.
        QVERIFY2(glm::length(glm::normalize(moved) - glm::dvec3(1, 0, 0)) < 1e-12, qPrintable(describe(moved)));
    }

    void speedFollowsTheSceneScale()
    {
        Camera big = sceneCamera();
        big.position = big.target + 10.0 * (big.position - big.target);
        QVERIFY(std::abs(OrbitCamera(big).moveSpeed() - 10.0 * OrbitCamera(sceneCamera()).moveSpeed()) < 1e-9);
    }
};

QTEST_APPLESS_MAIN(OrbitCameraTest)
#include "test_orbit_camera.moc"
