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

const glm::vec3 skyColour(0.0f, 0.8f, 0.0f);
constexpr float startAngle = 270.0f; // the light in front of the ball, lighting its visible side

bool isSky(const glm::dvec3 &c)
{
    return glm::length(c - glm::dvec3(skyColour)) < 0.02;
}

} // namespace

class BounceWindowTest : public QObject {
    Q_OBJECT

    std::unique_ptr<BounceWindow> m_window;
    QString m_failure;

    Image capture()
    {
        QSignalSpy captured(m_window.get(), &BounceWindow::frameCaptured);
        m_window->requestFrameCapture();
        if (!captured.wait(5000))
            return Image();
        return m_window->capturedFrame();
    }

    void keep(const Image &image, const QString &name)
    {
        writeImage((rt::test::outputDir() + QLatin1Char('/') + name + QStringLiteral(".png")).toStdString(), image);
    }

    // The grey chrome ball's centroid near where it should be, and its distance from there.
    double ballOffset(const Image &frame, const glm::dvec3 &centre)
    {
        const glm::dvec2 expected = imagePoint(centre, frame.width, frame.height);
        const double radiusPx
            = imageRadius(layout::ballRadius, glm::length(centre - glm::dvec3(layout::eye)), frame.height);
        const glm::dvec2 light = imagePoint(glm::dvec3(m_window->scene().lightPosition()), frame.width, frame.height);
        const PixelSet ball = selectPixels(frame, [&](int x, int y, const glm::dvec3 &c) {
            const glm::dvec2 p(x + 0.5, y + 0.5);
            return glm::length(p - expected) < 2.0 * radiusPx && glm::length(p - light) > 8.0 && chroma(c) < 0.04
                && !isSky(c);
        });
        qInfo("ball centroid (%.2f, %.2f), projected (%.2f, %.2f), %lld pixels", ball.centroid.x, ball.centroid.y,
            expected.x, expected.y, ball.count);
        return ball.count > 0 ? glm::length(ball.centroid - expected) : 1e9;
    }

    // Mean |rendered - lighting equation| over the lit body of the ball.
    double bodyError(const Image &frame, int k)
    {
        const glm::dvec3 centre(m_window->scene().ballCentre());
        const glm::dvec3 light(m_window->scene().lightPosition());
        const glm::dvec3 eye(layout::eye);
        double error = 0.0;
        int count = 0;
        for (int y = 0; y < frame.height; ++y) {
            for (int x = 0; x < frame.width; ++x) {
                const glm::dvec3 dir = pixelDirection(x + 0.5, y + 0.5, frame.width, frame.height);
                const auto t = hitSphere(eye, dir, centre, layout::ballRadius);
                if (!t)
                    continue;
                const glm::dvec3 P = eye + *t * dir;
                const glm::dvec3 N = glm::normalize(P - centre);
                const glm::dvec3 H = glm::normalize(glm::normalize(light - P) + glm::normalize(eye - P));
                if (glm::dot(N, -dir) < 0.5 || glm::dot(N, H) > 0.9)
                    continue;
                const glm::dvec3 d = glm::abs(pixel(frame, x, y) - fixedFunctionColour(k, P, N, light));
                error += (d.r + d.g + d.b) / 3.0;
                ++count;
            }
        }
        return count > 100 ? error / count : 1e9;
    }

private slots:
    void initTestCase()
    {
        const QString folder = rt::test::outputDir() + QStringLiteral("/green-sky");
        QDir().mkpath(folder);
        writeSolidSkybox(folder.toStdString(), skyColour);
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
        keep(first, QStringLiteral("first"));
    }
    void cleanupTestCase() { m_window.reset(); }

    void windowDrawsTheSceneWithFixedFunctionGl()
    {
        const Image frame = capture();
        QVERIFY2(m_failure.isEmpty(), qPrintable(m_failure));
        QVERIFY(isSky(pixel(frame, 2, 2)));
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
        keep(frozen, QStringLiteral("paused"));
        QCOMPARE(m_window->scene().ball().time(), pausedAt);
        QVERIFY(ballOffset(frozen, glm::dvec3(m_window->scene().ballCentre())) < 0.5);
        QVERIFY(ballOffset(later, glm::dvec3(m_window->scene().ballCentre())) < 0.5);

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
        keep(moved, QStringLiteral("resumed"));
        QVERIFY(ballOffset(moved, glm::dvec3(m_window->scene().ballCentre())) < 0.5);
    }

    void digitsChooseTheMaterials()
    {
        if (!m_window->scene().paused())
            QTest::keyClick(m_window.get(), Qt::Key_Space);
        for (int k = 0; k < materialCount; ++k) {
            QTest::keyClick(m_window.get(), Qt::Key(Qt::Key_1 + k));
            QCOMPARE(m_window->scene().material(), k);
            const Image frame = capture();
            keep(frame, QStringLiteral("material-%1").arg(k + 1));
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
        keep(right, QStringLiteral("light-right"));
        keep(left, QStringLiteral("light-left"));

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
