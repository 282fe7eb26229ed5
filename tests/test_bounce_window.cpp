// Tests for bounce_demo/BounceWindow, run under Xvfb: Qt key events reach the scene's
// KeyboardFunc / SpecialKeyFunc, and the frames the window paints (read back from its
// own framebuffer) show what the keys did — checked against the camera, the physics
// state and OpenGL's lighting equation as worked out in test_bounce_support.h.
#include "BounceWindow.h"
#include "Materials.h"
#include "SceneLayout.h"
#include "support/TestSupport.h"
#include "test_bounce_support.h"

#include "image/ImageFile.h"

#include <QDir>
#include <QSignalSpy>
#include <QtTest>

#include <memory>

using namespace rt;
using namespace rt::bounce;
using namespace rt::bounce::test;

namespace {

constexpr float startAngle = 270.0f; // the light in front of the ball, lighting its visible side

} // namespace

class BounceWindowTest : public QObject {
    Q_OBJECT

    std::unique_ptr<BounceWindow> m_window;
    QString m_failure;

    Image capture(BounceWindow::Capture what = BounceWindow::Capture::Scene)
    {
        QSignalSpy captured(m_window.get(), &BounceWindow::frameCaptured);
        m_window->requestFrameCapture(0, what);
        if (!captured.wait(5000))
            return Image();
        return m_window->capturedFrame();
    }

    // How far the grey chrome ball's centroid in the frame is from where the camera puts
    // the scene's ball.
    double ballOffset(const Image &frame)
    {
        const glm::dvec3 centre(m_window->scene().ballCentre());
        const glm::dvec2 expected = imagePoint(centre, frame.width, frame.height);
        const PixelSet ball = greyBallPixels(frame, centre, glm::dvec3(m_window->scene().lightPosition()));
        qInfo("ball centroid (%.2f, %.2f), projected (%.2f, %.2f), %lld pixels", ball.centroid.x, ball.centroid.y,
            expected.x, expected.y, ball.count);
        return ball.count > 0 ? glm::length(ball.centroid - expected) : 1e9;
    }

    // Mean |frame - lighting equation for material k| over the ball's lit body.
    double bodyError(const Image &frame, int k)
    {
        const BodyComparison body = compareBody(
            frame, k, glm::dvec3(m_window->scene().ballCentre()), glm::dvec3(m_window->scene().lightPosition()));
        return body.count > 100 ? (body.meanError.r + body.meanError.g + body.meanError.b) / 3.0 : 1e9;
    }

private slots:
    void initTestCase()
    {
        const QString folder = rt::test::outputDir() + QStringLiteral("/green-sky");
        QDir().mkpath(folder);
        writeSolidSkybox(folder.toStdString(), testSkyColour);
        SceneOptions options;
        options.skyboxFolders = {folder.toStdString()};
        options.lightAngleDegrees = startAngle;
        m_window = std::make_unique<BounceWindow>(options);
        connect(m_window.get(), &BounceWindow::failed, this, [this](const QString &message) { m_failure = message; });
        m_window->setPosition(0, 0);
        m_window->resize(320, 240);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        const Image first = capture();
        QVERIFY2(m_failure.isEmpty(), qPrintable(m_failure));
        QVERIFY2(!first.empty(), "the window painted no frame");
        keepImage(first, QStringLiteral("first"));
    }
    void cleanupTestCase() { m_window.reset(); }

    void windowDrawsTheSceneWithFixedFunctionGl()
    {
        const Image frame = capture();
        QVERIFY2(m_failure.isEmpty(), qPrintable(m_failure));
        QVERIFY(isTestSky(pixel(frame, 2, 2)));
        // The light: pure white emission where the camera puts it.
        const glm::dvec2 light = imagePoint(glm::dvec3(m_window->scene().lightPosition()), frame.width, frame.height);
        QVERIFY(glm::length(pixelAt(frame, light) - glm::dvec3(1.0)) < 1e-6);
    }

    void spacePausesAndResumes()
    {
        QTest::keyClick(m_window.get(), Qt::Key_Space);
        QVERIFY(m_window->scene().paused());
        const double pausedAt = m_window->scene().ball().time();
        const Image frozen = capture();
        QTest::qWait(300);
        const Image later = capture();
        keepImage(frozen, QStringLiteral("paused"));
        QCOMPARE(m_window->scene().ball().time(), pausedAt);
        QVERIFY(ballOffset(frozen) < 0.5);
        QVERIFY(ballOffset(later) < 0.5);

        // The key presses happen somewhere inside keyClick(): the time between them is
        // bracketed by the wall time between the two calls' ends and their starts.
        QElapsedTimer outer, inner;
        outer.start();
        QTest::keyClick(m_window.get(), Qt::Key_Space);
        inner.start();
        QVERIFY(!m_window->scene().paused());
        QTest::qWait(400);
        const double innerSeconds = static_cast<double>(inner.nsecsElapsed()) * 1e-9;
        QTest::keyClick(m_window.get(), Qt::Key_Space);
        const double outerSeconds = static_cast<double>(outer.nsecsElapsed()) * 1e-9;
        const double resumedFor = m_window->scene().ball().time() - pausedAt;
        qInfo("resumed for %.4f s of simulated time, between %.4f and %.4f s of wall time", resumedFor, innerSeconds,
            outerSeconds);
        // Exactly the time it ran, none of the paused interval.
        QVERIFY(resumedFor >= innerSeconds - 1e-3 && resumedFor <= outerSeconds + 1e-3);
        const Image moved = capture();
        keepImage(moved, QStringLiteral("resumed"));
        QVERIFY(ballOffset(moved) < 0.5);
    }

    void digitsChooseTheMaterials()
    {
        if (!m_window->scene().paused())
            QTest::keyClick(m_window.get(), Qt::Key_Space);
        for (int k = 0; k < materialCount; ++k) {
            QTest::keyClick(m_window.get(), Qt::Key(Qt::Key_1 + k));
            QCOMPARE(m_window->scene().material(), k);
            const Image frame = capture();
            keepImage(frame, QStringLiteral("material-%1").arg(k + 1));
            const double error = bodyError(frame, k);
            qInfo("key %d (%s): mean |frame - lighting equation| %.4f", k + 1, materialNames[k], error);
            QVERIFY(error < 0.02);
            // The other materials' colours do not fit this frame.
            for (int other = 0; other < materialCount; ++other) {
                if (other != k)
                    QVERIFY(bodyError(frame, other) > error + 0.02);
            }
        }
        QTest::keyClick(m_window.get(), Qt::Key_1);
    }

    void lettersWorkWithCapsLockOn()
    {
        // With Caps Lock on X sends the letter's key with upper-case text ("E", not "e")
        // and no Shift: the key table matches the key, so E and R act as e and r do.
        const bool endless = m_window->scene().endless();
        QTest::keyClick(m_window.get(), 'E');
        QCOMPARE(m_window->scene().endless(), !endless);
        QTest::keyClick(m_window.get(), 'e');
        QCOMPARE(m_window->scene().endless(), endless);
        if (m_window->scene().paused())
            QTest::keyClick(m_window.get(), Qt::Key_Space);
        QTest::qWait(200);
        QVERIFY(m_window->scene().ball().time() > 0.1);
        QTest::keyClick(m_window.get(), 'R');
        qInfo("ball time %.4f s after R", m_window->scene().ball().time());
        QVERIFY(m_window->scene().ball().time() < 0.1);
        QTest::keyClick(m_window.get(), 'S'); // one skybox here: it stays, and nothing fails
        QVERIFY2(m_failure.isEmpty(), qPrintable(m_failure));
    }

    void f1ShowsTheKeysAndTheFrameRateOnScreen()
    {
        // The help is the key table, one line per row; the frame rate is on screen always.
        // Paused, frames differ in the overlay only.
        if (!m_window->scene().paused())
            QTest::keyClick(m_window.get(), Qt::Key_Space);
        const KeyBindings &keys = m_window->keyBindings();
        QCOMPARE(m_window->keyBindings().helpLines().size(), static_cast<int>(keys.rows().size()) + 1);
        QVERIFY(!m_window->isHelpVisible());
        const Image plain = capture(BounceWindow::Capture::WithOverlay);
        const Image scene = capture(BounceWindow::Capture::Scene);
        QTest::keyClick(m_window.get(), Qt::Key_F1);
        QVERIFY(m_window->isHelpVisible());
        const Image help = capture(BounceWindow::Capture::WithOverlay);
        keepImage(plain, QStringLiteral("overlay"));
        keepImage(help, QStringLiteral("help"));
        QTest::keyClick(m_window.get(), Qt::Key_F1);
        QVERIFY(!m_window->isHelpVisible());
        const QStringList lines = m_window->overlayLines();
        qInfo("%s", qPrintable(lines.join(QLatin1Char('\n'))));
        QCOMPARE(lines.size(), 1);
        QVERIFY(lines.first().contains(QLatin1String("frames/s")));
        QVERIFY2(m_window->framesPerSecond() > 1.0, qPrintable(QString::number(m_window->framesPerSecond())));
        // The frame-rate panel covers the top-left corner of the scene; the help is below it.
        QVERIFY(!plain.empty() && !help.empty() && !scene.empty());
        const auto differs = [](const Image &a, const Image &b, int x0, int y0, int x1, int y1) {
            for (int y = y0; y < y1; ++y)
                for (int x = x0; x < x1; ++x)
                    if (glm::length(pixel(a, x, y) - pixel(b, x, y)) > 0.05)
                        return true;
            return false;
        };
        QVERIFY(differs(plain, scene, 8, 8, 60, 24));
        QVERIFY(differs(help, plain, 8, 40, 200, 200));
        QVERIFY(!differs(help, plain, 0, 230, 320, 240));
    }

    void arrowsMoveTheLight()
    {
        if (!m_window->scene().paused())
            QTest::keyClick(m_window.get(), Qt::Key_Space);
        const float before = m_window->scene().lightAngle();
        QTest::keyClick(m_window.get(), Qt::Key_Right);
        QCOMPARE(m_window->scene().lightAngle(), before + layout::lightStepDegrees);
        QTest::keyClick(m_window.get(), Qt::Key_Right);
        const Image right = capture();
        QTest::keyClick(m_window.get(), Qt::Key_Left);
        QTest::keyClick(m_window.get(), Qt::Key_Left);
        QTest::keyClick(m_window.get(), Qt::Key_Left);
        QTest::keyClick(m_window.get(), Qt::Key_Left);
        QCOMPARE(m_window->scene().lightAngle(), before - 2.0f * layout::lightStepDegrees);
        const Image left = capture();
        keepImage(right, QStringLiteral("light-right"));
        keepImage(left, QStringLiteral("light-left"));

        const glm::dvec3 white(1.0);
        const glm::dvec2 atRight = imagePoint(
            glm::dvec3(layout::lightPosition(before + 2.0f * layout::lightStepDegrees)), right.width, right.height);
        const glm::dvec2 atLeft = imagePoint(
            glm::dvec3(layout::lightPosition(before - 2.0f * layout::lightStepDegrees)), left.width, left.height);
        qInfo("light drawn at x = %.1f after right, %.1f after left", atRight.x, atLeft.x);
        QVERIFY(atRight.x > atLeft.x + 10.0);
        QVERIFY(glm::length(pixelAt(right, atRight) - white) < 1e-6);
        QVERIFY(glm::length(pixelAt(left, atLeft) - white) < 1e-6);
        QVERIFY(glm::length(pixelAt(right, atLeft) - white) > 0.1);
        QVERIFY(glm::length(pixelAt(left, atRight) - white) > 0.1);
    }
};

QTEST_MAIN(BounceWindowTest)
#include "test_bounce_window.moc"
