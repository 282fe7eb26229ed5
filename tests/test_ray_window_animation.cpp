// Tests for app/window/RayWindow on a moving scene (scenes/bouncing_ball.json) in a
// real window: Xvfb, the xcb platform, events from Qt Test's simulation. The ball
// moves by itself, Space pauses it where it is and the picture converges there, and
// the frame the window shows at time T is the one `raytrace --render --time T` writes.
//
// Fails, never skips, when X or GL is missing: a skip would pass in ctest and hide a
// broken machine.
#include "image/ImageCompare.h"
#include "image/ImageFile.h"
#include "scene/SceneLoader.h"
#include "support/TestSupport.h"
#include "window/RayWindow.h"

#include <QProcess>
#include <QtTest>

#include <algorithm>
#include <functional>
#include <memory>
#include <vector>

using namespace rt;

namespace {

const QSize testSize(160, 120);

// 8-bit window pixels against a float render: half a step of rounding, and a step of
// slack for the float-to-fixed conversion of the blit (as test_ray_window).
constexpr double eightBitTolerance = 2.0 / 255.0;

// How long a frame may take to arrive on llvmpipe, first draws (LLVM compiling the
// shader) included.
constexpr int frameTimeoutMs = 30000;

Image fromQImage(const QImage &grabbed)
{
    const QImage rgb = grabbed.convertToFormat(QImage::Format_RGB888);
    Image image(rgb.width(), rgb.height());
    for (int y = 0; y < rgb.height(); ++y)
        for (int x = 0; x < rgb.width(); ++x) {
            const QRgb p = rgb.pixel(x, y);
            image.set(x, y, {qRed(p) / 255.0f, qGreen(p) / 255.0f, qBlue(p) / 255.0f});
        }
    return image;
}

Image clamped(Image image)
{
    for (float &v : image.pixels)
        v = std::clamp(v, 0.0f, 1.0f);
    return image;
}

QString movingScenePath()
{
    return test::scenesDir() + QStringLiteral("/bouncing_ball.json");
}

} // namespace

class RayWindowAnimationTest : public QObject {
    Q_OBJECT
    std::unique_ptr<RayWindow> m_window;

private slots:
    void initTestCase()
    {
        QVERIFY2(QGuiApplication::platformName() == QLatin1String("xcb"),
            "run under Xvfb with QT_QPA_PLATFORM=xcb (ctest does)");
    }

    void cleanup() { m_window.reset(); }

    void theBallMovesAndSpacePausesItWhereItIs()
    {
        openWindow();
        QVERIFY(m_window->isAnimated());
        QTRY_VERIFY_WITH_TIMEOUT(m_window->animation().time() > 0.0, frameTimeoutMs);
        QVERIFY(m_window->isMoving());
        QTest::keyClick(m_window.get(), Qt::Key_Space);
        QVERIFY(m_window->animation().isPaused());
        const double pausedAt = m_window->animation().time();
        // Paused, it refines the picture of that time until converged, then stops.
        QTRY_VERIFY_WITH_TIMEOUT(m_window->accumulatedPasses() >= RayWindow::convergedPasses, 60000);
        QCOMPARE(m_window->animation().time(), pausedAt);
        QVERIFY(!m_window->isMoving());
        // Resumed, it runs on from there and the accumulation starts again.
        QTest::keyClick(m_window.get(), Qt::Key_Space);
        QVERIFY(!m_window->animation().isPaused());
        QTRY_VERIFY_WITH_TIMEOUT(m_window->animation().time() > pausedAt, frameTimeoutMs);
        QTRY_VERIFY_WITH_TIMEOUT(m_window->accumulatedPasses() < RayWindow::convergedPasses, frameTimeoutMs);
        qInfo("paused at %.3f s, running again at %.3f s", pausedAt, m_window->animation().time());
    }

    void frameAtTimeTEqualsTheHeadlessRenderAtT()
    {
        // Pass 0 at full resolution of the paused scene at T is the renderer's image of
        // the scene at T, which the command line writes with --render --time T.
        constexpr double t = 0.437;
        QImage grabbed;
        openWindow([&grabbed](RayWindow *window) {
            if (grabbed.isNull() && window->animation().isPaused() && window->animation().time() == t
                && window->accumulatedPasses() == 1 && window->renderScale() == 1.0)
                grabbed = window->grabFramebuffer();
        });
        QTest::keyClick(m_window.get(), Qt::Key_Space);
        m_window->setAnimationTime(t);
        QTRY_VERIFY_WITH_TIMEOUT(!grabbed.isNull(), frameTimeoutMs);

        const QString out = test::outputDir() + QStringLiteral("/render-at-0.437.exr");
        QProcess raytrace;
        raytrace.start(QStringLiteral(RT_RAYTRACE_BINARY),
            {QStringLiteral("--render"), movingScenePath(), QStringLiteral("--time"), QString::number(t, 'g', 17),
                QStringLiteral("-o"), out, QStringLiteral("--size"),
                QStringLiteral("%1x%2").arg(testSize.width()).arg(testSize.height())});
        QVERIFY(raytrace.waitForFinished(120000));
        QVERIFY2(raytrace.exitCode() == 0, raytrace.readAllStandardError().constData());

        const Image shown = fromQImage(grabbed);
        const Image expected = clamped(readImage(out.toStdString(), limits::maxImageSide));
        const ImageDifference d = compareImages(shown, expected, eightBitTolerance);
        qInfo("window at %.3f s vs raytrace --render --time: %s", t, d.summary().c_str());
        if (d.fractionOver > 0.0)
            test::saveFailedComparison(QStringLiteral("window-vs-render-at-time"), shown, expected);
        QVERIFY2(d.fractionOver == 0.0, d.summary().c_str());
    }

    void runningFramesRestartTheAccumulationAndAreGovernedAt640x480()
    {
        // While the ball moves every frame is a new picture (pass 1 of 1), traced at the
        // scale the ResolutionGovernor gives a moving view. Times are reported, not
        // asserted (a timed assertion flakes on a shared machine); as in test_ray_window,
        // a full frame clearly over the budget must be traced smaller.
        std::vector<double> times, scales, estimates;
        std::vector<int> passes;
        openWindow(
            [&](RayWindow *window) {
                if (window->animation().isPaused())
                    return;
                times.push_back(window->lastFrameMs());
                scales.push_back(window->renderScale());
                estimates.push_back(window->governor().fullFrameMs());
                passes.push_back(window->accumulatedPasses());
            },
            QSize(640, 480));
        QTRY_VERIFY_WITH_TIMEOUT(times.size() >= 30, 120000);
        QVERIFY(m_window->isMoving());
        // The first frames compile the shader and teach the governor the cost.
        const std::size_t settled = 5;
        for (std::size_t i = settled; i < passes.size(); ++i)
            QCOMPARE(passes[i], 1);
        std::vector<double> late(times.begin() + settled, times.end());
        std::sort(late.begin(), late.end());
        const double fullFrameMs = m_window->governor().fullFrameMs();
        qInfo("640x480 running: %zu frames, median %.1f ms, scales %.2f to %.2f, full frame estimated %.1f ms, "
              "budget %.0f ms",
            late.size(), late[late.size() / 2], *std::min_element(scales.begin() + settled, scales.end()),
            *std::max_element(scales.begin() + settled, scales.end()), fullFrameMs, m_window->governor().budgetMs());
        // Frame by frame: a frame whose governor estimated a full frame clearly over the
        // budget (after the frame before it) is traced smaller. The estimate moves while
        // the ball does, so each frame is held to the estimate it was traced under.
        for (std::size_t i = settled; i < scales.size(); ++i)
            if (estimates[i - 1] > 1.25 * m_window->governor().budgetMs())
                QVERIFY2(scales[i] < 1.0,
                    qPrintable(QStringLiteral("frame %1 at scale %2, estimate %3 ms")
                                   .arg(i)
                                   .arg(scales[i])
                                   .arg(estimates[i - 1])));
    }

    void numberKeysChooseTheBallsMaterial()
    {
        openWindow();
        const Scene &scene = m_window->scene();
        const auto materialNamed = [&scene](const char *name) {
            for (std::size_t i = 0; i < scene.materials.size(); ++i)
                if (scene.materials[i].name == name)
                    return static_cast<int>(i);
            return -1;
        };
        QCOMPARE(m_window->scene().spheres[0].material, materialNamed("chrome"));
        QTest::keyClick(m_window.get(), Qt::Key_2);
        QCOMPARE(m_window->scene().spheres[0].material, materialNamed("brass"));
        QTest::keyClick(m_window.get(), Qt::Key_5);
        QCOMPARE(m_window->scene().spheres[0].material, materialNamed("cyan_magenta_yellow"));
        QTest::keyClick(m_window.get(), Qt::Key_9); // beyond the list of five: nothing
        QCOMPARE(m_window->scene().spheres[0].material, materialNamed("cyan_magenta_yellow"));
        QVERIFY(m_window->errorText().isEmpty());
    }

private:
    // Opens the moving scene at size and waits for its first frame; onFrame runs after
    // every frame.
    void openWindow(const std::function<void(RayWindow *)> &onFrame = {}, const QSize &size = testSize)
    {
        const Scene scene = loadSceneFile(movingScenePath().toStdString());
        m_window = std::make_unique<RayWindow>(scene, movingScenePath());
        m_window->setOverlayVisible(false);
        m_window->resize(size);
        m_window->setPosition(20, 20);
        RayWindow *window = m_window.get();
        if (onFrame)
            connect(window, &QOpenGLWindow::frameSwapped, this, [window, onFrame] { onFrame(window); });
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(window));
        QTRY_VERIFY_WITH_TIMEOUT(window->framesPainted() > 0, frameTimeoutMs);
        QVERIFY2(window->errorText().isEmpty(), qPrintable(window->errorText()));
    }
};

QTEST_MAIN(RayWindowAnimationTest)
#include "test_ray_window_animation.moc"
