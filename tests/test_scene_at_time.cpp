// Tests for app/motion/SceneAtTime and the scene format's motion keys: what the
// loader reads from "bounce" and "key_materials" (refusals are in the table of
// tests/data/bad_scenes), and where the scene's spheres are at a time, against the
// formulas of free fall and of a bounce with restitution e.
#include "motion/SceneAtTime.h"
#include "scene/SceneLoader.h"

#include <QtTest>

#include <cmath>
#include <stdexcept>

using namespace rt;

namespace {

Scene sceneWithSpheres(const char *spheres)
{
    const QByteArray json = QByteArray(R"({
  "version": 1,
  "camera": { "position": [0, 1, 6], "target": [0, 1, 0], "up": [0, 1, 0], "fov_y": 45 },
  "materials": { "a": { "phong_factor": 1, "eta": 0 }, "b": { "phong_factor": 1, "eta": 0 } },
  "spheres": )")
        + spheres + "}";
    return parseScene(json, "motion.json", ".");
}

} // namespace

class SceneAtTimeTest : public QObject {
    Q_OBJECT
private slots:
    void bounceKeysDefaultToTheDocumentsBall()
    {
        const Scene scene = sceneWithSpheres(R"([ { "center": [1, 2, 3], "radius": 0.5, "material": "a",
            "bounce": {} }, { "center": [0, 1, 0], "radius": 1, "material": "b" } ])");
        QCOMPARE(scene.motions.size(), std::size_t(1));
        QCOMPARE(scene.motions[0].sphere, 0);
        const Bounce &b = scene.motions[0].bounce;
        QCOMPARE(b.velocity, 0.0);
        QCOMPARE(b.restitution, 1.0);
        QCOMPARE(b.gravity, 9.81);
        QCOMPARE(b.floor, 0.0);
        QVERIFY(scene.keyMaterials.empty());
        QVERIFY(motion::hasMotion(scene));
        QCOMPARE(motion::movingSpheres(scene), std::vector<int>({0}));
    }

    void keyMaterialsAreReadAsMaterialIndices()
    {
        // Materials are numbered by name: a = 0, b = 1.
        const Scene scene = sceneWithSpheres(R"([ { "center": [0, 1, 0], "radius": 0.5, "material": "a" },
            { "center": [2, 1, 0], "radius": 0.5, "material": "a", "key_materials": ["b", "a", "b"] } ])");
        QCOMPARE(scene.keyMaterials.size(), std::size_t(1));
        QCOMPARE(scene.keyMaterials[0].sphere, 1);
        QCOMPARE(scene.keyMaterials[0].materials, std::vector<int>({1, 0, 1}));
        QVERIFY(!motion::hasMotion(scene));
    }

    void droppedBallFallsAsFreeFallThenBouncesWithRestitution()
    {
        // Dropped from rest at centre height 3 onto the floor y = 1 with e = 0.5:
        // it falls 1.5 (3 - radius 0.5 - floor 1) in t1 = sqrt(2 * 1.5 / g), leaves the
        // floor at e sqrt(2 g 1.5) and flies 2 e sqrt(2 g 1.5) / g.
        const Scene scene = sceneWithSpheres(R"([ { "center": [0.25, 3, -2], "radius": 0.5, "material": "a",
            "bounce": { "restitution": 0.5, "gravity": 4, "floor": 1 } } ])");
        const double g = 4.0, fall = 1.5;
        const double t1 = std::sqrt(2.0 * fall / g), rebound = 0.5 * std::sqrt(2.0 * g * fall);
        const auto heightAt = [&](double t) {
            if (t <= t1)
                return 3.0 - 0.5 * g * t * t;
            const double tau = t - t1;
            return 1.5 + rebound * tau - 0.5 * g * tau * tau;
        };
        for (const double t : {0.0, 0.3, t1 - 1e-3, t1, t1 + 0.1, t1 + rebound / g, t1 + 2.0 * rebound / g - 1e-3}) {
            const Sphere s = motion::spheresAtTime(scene, t)[0];
            QVERIFY2(std::abs(s.center.y - heightAt(t)) < 1e-12, qPrintable(QString::number(t)));
            QCOMPARE(s.center.x, 0.25);
            QCOMPARE(s.center.z, -2.0);
        }
    }

    void initialVelocityThrowsTheBallUp()
    {
        // Thrown up at 2 from its resting height: at the top after v / g, v^2 / 2g higher.
        const Scene scene = sceneWithSpheres(R"([ { "center": [0, 0.5, 0], "radius": 0.5, "material": "a",
            "bounce": { "velocity": 2, "gravity": 10 } } ])");
        QVERIFY(std::abs(motion::spheresAtTime(scene, 0.2)[0].center.y - (0.5 + 0.2)) < 1e-12);
    }

    void timesAreAnsweredFromScratchInAnyOrder()
    {
        // The window and --sequence ask in any order; the answer depends on t alone.
        const Scene scene = sceneWithSpheres(R"([ { "center": [0, 2, 0], "radius": 0.5, "material": "a",
            "bounce": { "restitution": 0.8 } } ])");
        const double late = motion::spheresAtTime(scene, 2.7)[0].center.y;
        motion::spheresAtTime(scene, 0.1);
        QCOMPARE(motion::spheresAtTime(scene, 2.7)[0].center.y, late);
        QCOMPARE(motion::sceneAtTime(scene, 2.7).spheres[0].center.y, late);
    }

    void stillSpheresAndEverythingElseStayAsLoaded()
    {
        const Scene scene = sceneWithSpheres(R"([ { "center": [0, 2, 0], "radius": 0.5, "material": "b",
            "bounce": {} }, { "center": [3, 4, 5], "radius": 1, "material": "a" } ])");
        const Scene later = motion::sceneAtTime(scene, 0.4);
        QCOMPARE(later.spheres[1].center, glm::dvec3(3, 4, 5));
        QCOMPARE(later.spheres[0].material, 1);
        QCOMPARE(later.spheres[0].radius, 0.5);
        QVERIFY(later.spheres[0].center.y < 2.0);
        QCOMPARE(later.materials.size(), scene.materials.size());
        QCOMPARE(later.camera.position, scene.camera.position);
    }

    void negativeOrNonFiniteTimeIsRefused()
    {
        const Scene scene = sceneWithSpheres(R"([ { "center": [0, 2, 0], "radius": 0.5, "material": "a" } ])");
        QVERIFY_EXCEPTION_THROWN(motion::spheresAtTime(scene, -0.1), std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(motion::spheresAtTime(scene, std::nan("")), std::invalid_argument);
    }
};

QTEST_GUILESS_MAIN(SceneAtTimeTest)
#include "test_scene_at_time.moc"
