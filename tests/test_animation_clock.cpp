// Tests for app/window/AnimationClock and KeyMaterials, the window's pure parts of a
// moving scene: scene time follows wall time unless paused (Space), and the number
// keys give the ball the scene's key_materials.
#include "window/AnimationClock.h"
#include "window/KeyMaterials.h"

#include <QtTest>

using namespace rt;

class AnimationClockTest : public QObject {
    Q_OBJECT
private slots:
    void timeFollowsWallTimeWhileRunning()
    {
        AnimationClock clock;
        QCOMPARE(clock.time(), 0.0);
        QVERIFY(!clock.isPaused());
        clock.advance(0.25);
        clock.advance(0.5);
        QCOMPARE(clock.time(), 0.75);
    }

    void pausedTimeStandsStillAndResumesFromThere()
    {
        AnimationClock clock;
        clock.advance(1.0);
        clock.togglePause();
        QVERIFY(clock.isPaused());
        clock.advance(5.0);
        QCOMPARE(clock.time(), 1.0);
        clock.togglePause();
        clock.advance(0.5);
        QCOMPARE(clock.time(), 1.5);
    }

    void jumpsAndBackwardStepsKeepTimeNonNegative()
    {
        AnimationClock clock;
        clock.setPaused(true);
        clock.setTime(2.5);
        QCOMPARE(clock.time(), 2.5);
        clock.setTime(-1.0);
        QCOMPARE(clock.time(), 0.0);
        clock.setPaused(false);
        clock.advance(-3.0); // a wall clock never runs back; a bad reading moves nothing
        QCOMPARE(clock.time(), 0.0);
    }

    void numberKeysChooseAmongTheSpheresKeyMaterials()
    {
        Scene scene;
        scene.materials.resize(4);
        scene.spheres.resize(2);
        scene.spheres[0].material = 0;
        scene.keyMaterials = {{0, {0, 2, 3}}};
        scene.spheres[1].material = 1; // lists none: the keys leave it alone
        QVERIFY(hasKeyMaterials(scene));
        QVERIFY(chooseKeyMaterial(scene, 3));
        QCOMPARE(scene.spheres[0].material, 3);
        QCOMPARE(scene.spheres[1].material, 1);
        QVERIFY(!chooseKeyMaterial(scene, 3)); // already chosen: nothing changes
        QVERIFY(!chooseKeyMaterial(scene, 4)); // beyond its list
        QCOMPARE(scene.spheres[0].material, 3);
        QVERIFY(chooseKeyMaterial(scene, 1));
        QCOMPARE(scene.spheres[0].material, 0);
        scene.keyMaterials.clear();
        QVERIFY(!hasKeyMaterials(scene));
    }
};

QTEST_GUILESS_MAIN(AnimationClockTest)
#include "test_animation_clock.moc"
