// Tests for bounce_demo/BounceScene's GLUT side (no GL): what KeyboardFunc,
// SpecialKeyFunc and TimerFunc do to the scene's state, and where the light goes.
#include "BounceScene.h"
#include "SceneLayout.h"

#include <glm/geometric.hpp>

#include <QtTest>

#include <stdexcept>

using namespace rt::bounce;

class BounceSceneTest : public QObject {
    Q_OBJECT
private slots:
    void digitsChooseTheMaterials()
    {
        BounceScene scene {SceneOptions {}};
        QCOMPARE(scene.material(), 0);
        for (unsigned char key : {'3', '5', '1', '4', '2'}) {
            scene.KeyboardFunc(key, 0, 0);
            QCOMPARE(scene.material(), key - '1');
        }
        scene.KeyboardFunc('6', 0, 0);
        scene.KeyboardFunc('0', 0, 0);
        QCOMPARE(scene.material(), 1);
    }

    void spaceTogglesPause()
    {
        BounceScene scene {SceneOptions {}};
        scene.KeyboardFunc(' ', 0, 0);
        QVERIFY(scene.paused());
        scene.TimerFunc(5.0);
        QCOMPARE(scene.ball().time(), 0.0);
        scene.KeyboardFunc(' ', 0, 0);
        QVERIFY(!scene.paused());
        scene.TimerFunc(0.25);
        QCOMPARE(scene.ball().time(), 0.25);
    }

    void arrowsMoveTheLightAlongItsCircle()
    {
        BounceScene scene {SceneOptions {}};
        QCOMPARE(scene.lightAngle(), 0.0f);
        scene.SpecialKeyFunc(GLUT_KEY_RIGHT, 0, 0);
        QCOMPARE(scene.lightAngle(), layout::lightStepDegrees);
        scene.SpecialKeyFunc(GLUT_KEY_LEFT, 0, 0);
        scene.SpecialKeyFunc(GLUT_KEY_LEFT, 0, 0);
        QCOMPARE(scene.lightAngle(), 360.0f - layout::lightStepDegrees);
        scene.SpecialKeyFunc(GLUT_KEY_UP, 0, 0);
        QCOMPARE(scene.lightAngle(), 360.0f - layout::lightStepDegrees);
        // The circle stays at the light's height and radius, around the ball's vertical.
        for (int i = 0; i < 100; ++i) {
            scene.SpecialKeyFunc(GLUT_KEY_RIGHT, 0, 0);
            const glm::vec3 p = scene.lightPosition();
            QCOMPARE(p.y, layout::lightHeight);
            QVERIFY(std::abs(glm::length(glm::vec2(p.x, p.z)) - layout::lightCircleRadius) < 1e-5f);
        }
    }

    void lightTurnsAsGlRotateAboutY()
    {
        // glRotatef(tht, 0, 1, 0) takes (R, h, 0) to (R cos tht, h, -R sin tht).
        const float r = layout::lightCircleRadius, h = layout::lightHeight;
        QVERIFY(glm::length(layout::lightPosition(0.0f) - glm::vec3(r, h, 0.0f)) < 1e-5f);
        QVERIFY(glm::length(layout::lightPosition(90.0f) - glm::vec3(0.0f, h, -r)) < 1e-5f);
        QVERIFY(glm::length(layout::lightPosition(270.0f) - glm::vec3(0.0f, h, r)) < 1e-5f);
    }

    void keySStepsThroughTheSkyboxes()
    {
        SceneOptions options;
        options.skyboxFolders = {"/a", "/b", "/c"};
        options.skybox = 1;
        BounceScene scene(options);
        QCOMPARE(scene.skyboxFolder(), std::string("/b"));
        scene.KeyboardFunc('s', 0, 0);
        QCOMPARE(scene.skyboxFolder(), std::string("/c"));
        scene.KeyboardFunc('s', 0, 0);
        QCOMPARE(scene.skyboxFolder(), std::string("/a"));
        BounceScene noSky {SceneOptions {}};
        noSky.KeyboardFunc('s', 0, 0);
        QVERIFY(noSky.skyboxFolder().empty());
    }

    void keyESwitchesBetweenEndlessAndDampedBouncing()
    {
        BounceScene scene {SceneOptions {}};
        QVERIFY(scene.endless());
        scene.KeyboardFunc('e', 0, 0);
        QVERIFY(!scene.endless());
        QCOMPARE(scene.ball().params().restitution, layout::dampedRestitution);
        scene.TimerFunc(100.0);
        QVERIFY(scene.ball().atRest());
        scene.KeyboardFunc('e', 0, 0);
        QCOMPARE(scene.ball().params().restitution, 1.0);
    }

    void keyRDropsTheBallAgain()
    {
        BounceScene scene {SceneOptions {}};
        scene.TimerFunc(3.7);
        scene.KeyboardFunc('r', 0, 0);
        QCOMPARE(scene.ball().time(), 0.0);
        QCOMPARE(scene.ball().height(), layout::dropHeight);
        QCOMPARE(scene.ball().bounces(), 0LL);
    }

    void escapeAsksToQuit()
    {
        BounceScene scene {SceneOptions {}};
        QVERIFY(!scene.quitRequested());
        scene.KeyboardFunc(27, 0, 0);
        QVERIFY(scene.quitRequested());
    }

    void refusesOptionsOutOfRange()
    {
        SceneOptions badMaterial;
        badMaterial.material = 5;
        QVERIFY_EXCEPTION_THROWN(BounceScene {badMaterial}, std::invalid_argument);
        SceneOptions badSky;
        badSky.skyboxFolders = {"/a"};
        badSky.skybox = 1;
        QVERIFY_EXCEPTION_THROWN(BounceScene {badSky}, std::invalid_argument);
    }
};

QTEST_GUILESS_MAIN(BounceSceneTest)
#include "test_bounce_scene.moc"
