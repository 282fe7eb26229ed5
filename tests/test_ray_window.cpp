// Tests for app/window/RayWindow in a real window: Xvfb, the xcb platform, a window
// manager (openbox, for fullscreen), events from Qt Test's simulation.
//
// Fails, never skips, when X, the window manager or GL is missing: a skip would pass
// in ctest and hide a broken machine. Run twice by ctest: at scale 1 and, as
// test_ray_window_hidpi, at QT_SCALE_FACTOR=2.
#include "context/HeadlessContext.h"
#include "gl/RayRenderer.h"
#include "image/ImageCompare.h"
#include "image/ImageFile.h"
#include "scene/BuiltinScene.h"
#include "scene/KeptView.h"
#include "scene/SceneLoader.h"
#include "support/TestSupport.h"
#include "ui/Translations.h"
#include "views/ViewColours.h"
#include "window/RayWindow.h"

#include <QDir>
#include <QFile>
#include <QFontDatabase>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QProcess>
#include <QScreen>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTranslator>
#include <QtTest>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>

using namespace rt;

namespace {

// Frames are compared at 320x240 device pixels. The same tests also run with
// QT_SCALE_FACTOR=2 (test_ray_window_hidpi): there the window is 160x120 logical, the
// camera gets logical pixels and the shader device pixels.
const QSize deviceTestSize(320, 240);

// 8-bit window pixels against float renders: half a step of rounding, and a step of
// slack for the float-to-fixed conversion of the blit.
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

// What an 8-bit framebuffer can hold of a float render.
Image clamped(Image image)
{
    for (float &v : image.pixels)
        v = std::clamp(v, 0.0f, 1.0f);
    return image;
}

// The headless render (EGL, no X) of scene at width x height, in a view and with effects
// off: what the window must show. The EGL context is gone before any Qt context is made
// current (one current context per thread with GLVND, docs/headless-gl.md).
Image headlessRender(
    const Scene &scene, int width, int height, FrameView view = FrameView::Shaded, const Effects &effects = {})
{
    auto context = createHeadlessContext(Backend::Egl, GlProfile::Core);
    Image image;
    {
        RayRenderer renderer(context->resolver());
        renderer.setScene(scene);
        renderer.setView(view);
        renderer.setEffects(effects);
        image = renderer.renderImage(width, height);
    }
    context->doneCurrent();
    return image;
}

// The w x h pixels of image from (x, y).
Image crop(const Image &image, int x, int y, int w, int h)
{
    Image part(w, h);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
            part.set(i, j, image.at(x + i, y + j));
    return part;
}

double horizontalAngle(glm::dvec3 a, glm::dvec3 b)
{
    a.y = 0.0;
    b.y = 0.0;
    return std::atan2(glm::dot(glm::cross(a, b), glm::dvec3(0, 1, 0)), glm::dot(a, b));
}

void writeFile(const QString &path, const QByteArray &content)
{
    QFile file(path);
    QVERIFY2(file.open(QIODevice::WriteOnly | QIODevice::Truncate), qPrintable(path));
    file.write(content);
}

// Sends a wheel turn of `notches` (120 units each) at the window's centre. Qt 5's
// QTest has no wheel simulation; the event is the one xcb delivers for a wheel notch.
void turnWheel(QWindow *window, double notches)
{
    const QPoint centre(window->width() / 2, window->height() / 2);
    QWheelEvent wheel(centre, window->mapToGlobal(centre), QPoint(), QPoint(0, static_cast<int>(120 * notches)),
        Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QGuiApplication::sendEvent(window, &wheel);
}

} // namespace

class RayWindowTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QVERIFY2(QGuiApplication::platformName() == QLatin1String("xcb"),
            "run under Xvfb with QT_QPA_PLATFORM=xcb (ctest does)");
        // Rendered before the first Qt context exists; see headlessRender.
        m_scene = loadBuiltinScene();
        m_dpr = QGuiApplication::primaryScreen()->devicePixelRatio();
        m_testSize = logical(deviceTestSize);
        qInfo(
            "device pixel ratio %.2f: windows of %dx%d logical pixels", m_dpr, m_testSize.width(), m_testSize.height());
        try {
            m_expected = headlessRender(m_scene, deviceTestSize.width(), deviceTestSize.height());
        } catch (const std::exception &e) {
            QFAIL(qPrintable(QStringLiteral("no headless reference render: ") + QString::fromUtf8(e.what())));
        }
        // Without a window manager a fullscreen request changes Qt's state, not the size.
        m_windowManager.start(QStringLiteral("openbox"), {QStringLiteral("--sm-disable")});
        QVERIFY2(m_windowManager.waitForStarted(10000), "openbox is needed for fullscreen: apt-get install openbox");
        QTest::qWait(500);
        QVERIFY2(m_windowManager.state() == QProcess::Running, "openbox exited at start");
    }

    void cleanupTestCase()
    {
        m_windowManager.terminate();
        m_windowManager.waitForFinished(5000);
    }

    void cleanup() { m_window.reset(); }

    void firstFrameEqualsTheHeadlessRender()
    {
        // Pass 0 at full resolution is the renderer's renderImage: the window's frame, as
        // grabbed, must be the headless EGL render of the same scene and camera.
        QImage grabbed;
        openWindow(m_scene, QString(), m_testSize, [&](RayWindow *window) {
            if (grabbed.isNull() && window->accumulatedPasses() == 1 && window->renderScale() == 1.0)
                grabbed = window->grabFramebuffer();
        });
        QTRY_VERIFY_WITH_TIMEOUT(!grabbed.isNull(), frameTimeoutMs);
        QCOMPARE(grabbed.size(), deviceTestSize);
        const Image shown = fromQImage(grabbed);
        const Image expected = clamped(m_expected);
        const ImageDifference d = compareImages(shown, expected, eightBitTolerance);
        qInfo("window pass 0 vs headless EGL render: %s", d.summary().c_str());
        if (d.fractionOver > 0.0)
            test::saveFailedComparison(QStringLiteral("first-frame"), shown, expected);
        QVERIFY2(d.fractionOver == 0.0, d.summary().c_str());
    }

    void noSpecializeCompilesEveryEffectInForTheSamePicture()
    {
        // --no-specialize in the window: the program has every effect (the overlay's
        // shader line names more of them), and pass 0 is still the specialised headless
        // render of the scene.
        QImage grabbed;
        bool wanted = false;
        openWindow(m_scene, QString(), m_testSize, [&](RayWindow *window) {
            if (wanted && grabbed.isNull() && window->accumulatedPasses() == 1 && window->renderScale() == 1.0)
                grabbed = window->grabFramebuffer();
        });
        m_window->setOverlayVisible(true);
        QTRY_VERIFY_WITH_TIMEOUT(drawnText().contains(QStringLiteral("shader: ")), frameTimeoutMs);
        const auto shaderLine = [this] {
            for (const QString &line : m_window->drawnOverlay().sourceLines())
                if (line.startsWith(QStringLiteral("shader")))
                    return line;
            return QString();
        };
        const QString specialised = shaderLine();
        m_window->setOverlayVisible(false);
        wanted = true;
        m_window->setSpecialized(false);
        QVERIFY(!m_window->isSpecialized());
        QTRY_VERIFY_WITH_TIMEOUT(!grabbed.isNull(), frameTimeoutMs);
        const Image shown = fromQImage(grabbed);
        const ImageDifference d = compareImages(shown, clamped(m_expected), eightBitTolerance);
        qInfo("window pass 0 with every effect vs the specialised headless render: %s", d.summary().c_str());
        if (d.fractionOver > 0.0)
            test::saveFailedComparison(QStringLiteral("no-specialize"), shown, clamped(m_expected));
        QVERIFY2(d.fractionOver == 0.0, d.summary().c_str());
        m_window->setOverlayVisible(true);
        QTRY_VERIFY_WITH_TIMEOUT(
            drawnText().contains(QStringLiteral("shader, every effect (--no-specialize): ")), frameTimeoutMs);
        const QString everyEffect = shaderLine();
        qInfo("%s\n%s", qPrintable(specialised), qPrintable(everyEffect));
        QVERIFY(everyEffect.split(QLatin1Char(' ')).size() > specialised.split(QLatin1Char(' ')).size());
    }

    void framesConvergeAndThenStop()
    {
        openWindow(m_scene, QString(), m_testSize);
        QTRY_VERIFY_WITH_TIMEOUT(m_window->accumulatedPasses() >= RayWindow::convergedPasses, 60000);
        const int frames = m_window->framesPainted();
        QTest::qWait(800);
        qInfo("converged after %d frames; %d frames in the 800 ms after", frames, m_window->framesPainted() - frames);
        QCOMPARE(m_window->framesPainted(), frames);
        QCOMPARE(m_window->accumulatedPasses(), RayWindow::convergedPasses);
        // A change starts it again.
        QTest::keyClick(m_window.get(), Qt::Key_R);
        QTRY_VERIFY_WITH_TIMEOUT(m_window->framesPainted() > frames, frameTimeoutMs);
        QVERIFY(m_window->accumulatedPasses() < RayWindow::convergedPasses);
    }

    void repaintsOfAConvergedViewTraceNoMorePasses()
    {
        // A repaint after convergence (the overlay turned on and off, a message, an
        // expose) shows the converged picture again: the count stays at the target and
        // the frame stays the same.
        QImage converged;
        openWindow(m_scene, QString(), m_testSize, [&](RayWindow *window) {
            if (converged.isNull() && window->accumulatedPasses() == RayWindow::convergedPasses)
                converged = window->grabFramebuffer();
        });
        QTRY_VERIFY_WITH_TIMEOUT(!converged.isNull(), 60000);
        const int frames = m_window->framesPainted();
        QTest::keyClick(m_window.get(), Qt::Key_I);
        QTRY_VERIFY_WITH_TIMEOUT(m_window->framesPainted() > frames, frameTimeoutMs);
        QTest::keyClick(m_window.get(), Qt::Key_I);
        for (int i = 0; i < 3; ++i) {
            m_window->update();
            QTest::qWait(100);
        }
        QTRY_VERIFY_WITH_TIMEOUT(m_window->framesPainted() >= frames + 2, frameTimeoutMs);
        QTest::qWait(300);
        qInfo("%d repaints after convergence, %d passes", m_window->framesPainted() - frames,
            m_window->accumulatedPasses());
        QCOMPARE(m_window->accumulatedPasses(), RayWindow::convergedPasses);
        QVERIFY(m_window->isConverged());
        const QImage again = m_window->grabFramebuffer();
        QCOMPARE(again, converged);
        m_window->setOverlayVisible(true);
        const QString passText = QStringLiteral("pass %1/%1").arg(RayWindow::convergedPasses);
        QTRY_VERIFY_WITH_TIMEOUT(drawnText().contains(passText), frameTimeoutMs);
    }

    void helpIsOneLinePerRowOfTheKeyTable()
    {
        // F1 is written from the table the keys are handled by: every row is a line, in
        // order, and every key of a row that acts on a press is handled by the window.
        openWindow(m_scene, QString(), m_testSize);
        const KeyBindings &keys = m_window->keyBindings();
        const QStringList help = m_window->helpLines();
        QCOMPARE(help.size(), static_cast<int>(keys.rows().size()) + 1);
        for (std::size_t i = 0; i < keys.rows().size(); ++i)
            QCOMPARE(help[static_cast<int>(i) + 1], keys.helpLine(keys.rows()[i]));
        for (const int key : {Qt::Key_R, Qt::Key_N, Qt::Key_F1, Qt::Key_I, Qt::Key_P})
            QVERIFY2(std::any_of(keys.rows().begin(), keys.rows().end(),
                         [key](const KeyBindings::Row &row) {
                             return row.onPress && std::find(row.keys.begin(), row.keys.end(), key) != row.keys.end();
                         }),
                qPrintable(QString::number(key, 16)));
        QVERIFY(keys.isHeld(Qt::Key_W));
    }

    void galleryShowsTheScenesTitleAndDescription()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("gallery.json"));
        QByteArray json = reloadJson();
        json.replace(R"("version": 1,)",
            R"("version": 1, "extra": { "title": "Lake glass", "description": "One glass ball." },)");
        writeFile(path, json);
        openWindow(loadSceneFile(path.toStdString()), path, m_testSize);
        m_window->setOverlayVisible(true);
        QTRY_VERIFY_WITH_TIMEOUT(!m_window->drawnOverlay().lines.isEmpty(), frameTimeoutMs);
        const QStringList info = m_window->drawnOverlay().sourceLines();
        QCOMPARE(info.value(0), QStringLiteral("Lake glass (gallery.json)"));
        QCOMPARE(info.value(1), QStringLiteral("One glass ball."));
        // The built-in scene has its own.
        m_window.reset();
        openWindow(m_scene, QString(), m_testSize);
        m_window->setOverlayVisible(true);
        QTRY_VERIFY_WITH_TIMEOUT(!m_window->drawnOverlay().lines.isEmpty(), frameTimeoutMs);
        QVERIFY(m_window->drawnOverlay().sourceLines().value(0).startsWith(QString::fromStdString(m_scene.title)));
    }

    void horizontalDragOrbitsAtConstantDistance()
    {
        openWindow(m_scene, QString(), m_testSize);
        const Camera before = m_window->orbitCamera().camera();
        const int pixels = m_testSize.width() * 3 / 8;
        const QPoint start(m_testSize.width() / 8, m_testSize.height() / 2);
        QTest::mousePress(m_window.get(), Qt::LeftButton, Qt::NoModifier, start);
        for (int step = 1; step <= 6; ++step)
            QTest::mouseMove(m_window.get(), start + QPoint(pixels * step / 6, 0));
        QTest::mouseRelease(m_window.get(), Qt::LeftButton, Qt::NoModifier, start + QPoint(pixels, 0));
        const Camera after = m_window->orbitCamera().camera();
        const double angle = horizontalAngle(before.position - before.target, after.position - after.target);
        const double expected = -pixels * OrbitCamera::radiansPerPixel;
        const double d0 = glm::length(before.position - before.target);
        const double d1 = glm::length(after.position - after.target);
        qInfo("drag of %d px: turned %.6f rad (expected %.6f), distance %.9f -> %.9f", pixels, angle, expected, d0, d1);
        QVERIFY(std::abs(angle - expected) < 1e-9);
        QVERIFY(std::abs(d1 - d0) < 1e-9);
        QVERIFY(glm::length(after.target - before.target) < 1e-12);
        QVERIFY2(!m_window->isTracking(), "a drag is not a click");
        QVERIFY(m_window->isMoving());
    }

    void clickTogglesTrackingAndTheMouseSteers()
    {
        openWindow(m_scene, QString(), m_testSize);
        const QPoint centre(m_testSize.width() / 2, m_testSize.height() / 2);
        QTest::mouseClick(m_window.get(), Qt::LeftButton, Qt::NoModifier, centre);
        QVERIFY(m_window->isTracking());
        QCOMPARE(m_window->cursor().shape(), Qt::BlankCursor);
        // Tracking: motion without a button orbits; each motion counts from the centre,
        // where the window puts the cursor back. (Distinct positions: Qt drops a motion
        // to where the cursor already is, and the warp's own event may not have come yet.)
        const double yaw = m_window->orbitCamera().yaw();
        const double distance = m_window->orbitCamera().distance();
        for (int dx : {10, 20, 30})
            QTest::mouseMove(m_window.get(), centre + QPoint(dx, 0));
        const double turned = m_window->orbitCamera().yaw() - yaw;
        qInfo("tracking: motions of 10, 20, 30 px from the centre turned %.6f rad", turned);
        QVERIFY(std::abs(turned + 60 * OrbitCamera::radiansPerPixel) < 1e-9);
        QCOMPARE(m_window->orbitCamera().distance(), distance);
        QTest::mouseClick(m_window.get(), Qt::LeftButton, Qt::NoModifier, centre);
        QVERIFY(!m_window->isTracking());
        QCOMPARE(m_window->cursor().shape(), Qt::ArrowCursor);
    }

    void wheelStepScalesTheDistanceWithinItsClamp()
    {
        openWindow(m_scene, QString(), m_testSize);
        const double start = m_window->orbitCamera().distance();
        turnWheel(m_window.get(), 1.0);
        QTRY_VERIFY_WITH_TIMEOUT(!m_window->orbitCamera().isZooming(), 5000);
        const double closer = m_window->orbitCamera().distance();
        qInfo("one notch: distance %.6f -> %.6f (factor %.6f)", start, closer, start / closer);
        QVERIFY(std::abs(start / closer - OrbitCamera::wheelStepFactor) < 1e-9);
        turnWheel(m_window.get(), -2.0);
        QTRY_VERIFY_WITH_TIMEOUT(!m_window->orbitCamera().isZooming(), 5000);
        QVERIFY(std::abs(m_window->orbitCamera().distance() / start - OrbitCamera::wheelStepFactor) < 1e-9);
        turnWheel(m_window.get(), 500.0);
        QTRY_VERIFY_WITH_TIMEOUT(!m_window->orbitCamera().isZooming(), 5000);
        QVERIFY(std::abs(m_window->orbitCamera().distance() - start / OrbitCamera::zoomRange) < 1e-9);
    }

    void rightClickTogglesFullscreenAndBack()
    {
        openWindow(m_scene, QString(), m_testSize);
        const QSize screen = m_window->screen()->size();
        QTest::mouseClick(m_window.get(), Qt::RightButton, Qt::NoModifier, centre());
        QTRY_VERIFY_WITH_TIMEOUT(m_window->windowStates() & Qt::WindowFullScreen, 5000);
        QTRY_COMPARE_WITH_TIMEOUT(m_window->size(), screen, 5000);
        QTest::mouseClick(m_window.get(), Qt::RightButton, Qt::NoModifier, centre());
        QTRY_VERIFY_WITH_TIMEOUT(!(m_window->windowStates() & Qt::WindowFullScreen), 5000);
        QTRY_COMPARE_WITH_TIMEOUT(m_window->size(), m_testSize, 5000);
    }

    void heldKeyFliesSpeedTimesTimeIgnoringAutoRepeat()
    {
        openWindow(m_scene, QString(), m_testSize);
        const Camera before = m_window->orbitCamera().camera();
        const double speed = m_window->orbitCamera().moveSpeed();
        QElapsedTimer held;
        held.start();
        QTest::keyPress(m_window.get(), Qt::Key_W);
        int repeats = 0;
        // The X server's key repeat: release and press pairs flagged as auto-repeat.
        while (held.elapsed() < 600) {
            QTest::qWait(20);
            QTest::simulateEvent(m_window.get(), false, Qt::Key_W, Qt::NoModifier, QStringLiteral("w"), true);
            QTest::simulateEvent(m_window.get(), true, Qt::Key_W, Qt::NoModifier, QStringLiteral("w"), true);
            ++repeats;
        }
        const double seconds = static_cast<double>(held.nsecsElapsed()) / 1e9;
        QTest::keyRelease(m_window.get(), Qt::Key_W);
        const Camera after = m_window->orbitCamera().camera();
        const double moved = glm::length(after.position - before.position);
        const double expected = speed * seconds;
        qInfo("held %.3f s with %d auto-repeats: moved %.4f, speed x time %.4f (%.2f %%)", seconds, repeats, moved,
            expected, 100.0 * (moved - expected) / expected);
        // The window's clock starts and stops within a millisecond of the test's.
        QVERIFY(std::abs(moved - expected) < 0.02 * expected);
        const glm::dvec3 forward = glm::normalize(before.target - before.position);
        QVERIFY(glm::length(glm::normalize(after.position - before.position) - forward) < 1e-9);
        // Released: no more flying.
        QTest::qWait(200);
        QVERIFY(glm::length(m_window->orbitCamera().camera().position - after.position) < 1e-12);
    }

    void hidingStopsFrames()
    {
        openWindow(m_scene, QString(), m_testSize);
        QTest::mouseClick(m_window.get(), Qt::LeftButton, Qt::NoModifier, centre());
        QVERIFY(m_window->isTracking());
        QTest::keyPress(m_window.get(), Qt::Key_D);
        const int shown = m_window->framesPainted();
        QTRY_VERIFY_WITH_TIMEOUT(m_window->framesPainted() > shown + 2, frameTimeoutMs);
        m_window->hide();
        QVERIFY(!m_window->isTracking());
        const int atHide = m_window->framesPainted();
        const glm::dvec3 where = m_window->orbitCamera().position();
        QTest::qWait(800);
        qInfo("frames: %d before hiding, %d 800 ms after", atHide, m_window->framesPainted());
        QCOMPARE(m_window->framesPainted(), atHide);
        QVERIFY2(glm::length(m_window->orbitCamera().position() - where) < 1e-12, "hidden, it must not fly on");
        m_window->show();
        QTRY_VERIFY_WITH_TIMEOUT(m_window->framesPainted() > atHide, frameTimeoutMs);
    }

    void keysSwitchShadingQualitySceneAndSkybox()
    {
        openWindow(m_scene, QString(), m_testSize);
        QTest::keyClick(m_window.get(), Qt::Key_T);
        QCOMPARE(m_window->scene().render.shading, Shading::Phong);
        QTest::keyClick(m_window.get(), Qt::Key_T);
        QCOMPARE(m_window->scene().render.shading, Shading::RayTrace);

        const int depth = m_window->scene().render.maxDepth;
        QTest::keyClick(m_window.get(), Qt::Key_Plus);
        QCOMPARE(m_window->scene().render.maxDepth, depth + 1);
        QTest::keyClick(m_window.get(), Qt::Key_Minus);
        QTest::keyClick(m_window.get(), Qt::Key_Minus);
        QCOMPARE(m_window->scene().render.maxDepth, depth - 1);
        QTest::keyClick(m_window.get(), Qt::Key_BracketRight);
        QTest::keyClick(m_window.get(), Qt::Key_BracketRight);
        QCOMPARE(m_window->scene().render.samplesPerPixel, 4);
        QTest::keyClick(m_window.get(), Qt::Key_BracketLeft);
        QCOMPARE(m_window->scene().render.samplesPerPixel, 2);

        const QString skybox = QString::fromStdString(m_window->scene().skybox->folder);
        QTest::keyClick(m_window.get(), Qt::Key_K);
        QVERIFY(m_window->scene().skybox);
        QVERIFY(QString::fromStdString(m_window->scene().skybox->folder) != skybox);

        const QStringList scenes
            = QDir(test::scenesDir()).entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
        // Scenes load in the background: each step is shown once it is read.
        QTest::keyClick(m_window.get(), Qt::Key_N);
        QTRY_COMPARE_WITH_TIMEOUT(m_window->sceneName(), scenes.first(), frameTimeoutMs);
        QTest::keyClick(m_window.get(), Qt::Key_N);
        QTRY_COMPARE_WITH_TIMEOUT(m_window->sceneName(), scenes.at(1), frameTimeoutMs);
        QTest::keyClick(m_window.get(), Qt::Key_N, Qt::ShiftModifier);
        QTRY_COMPARE_WITH_TIMEOUT(m_window->sceneName(), scenes.first(), frameTimeoutMs);
        QTest::keyClick(m_window.get(), Qt::Key_N, Qt::ShiftModifier);
        QTRY_COMPARE_WITH_TIMEOUT(m_window->sceneName(), scenes.last(), frameTimeoutMs);
        QVERIFY2(m_window->errorText().isEmpty(), qPrintable(m_window->errorText()));
        // Every switch compiled and drew.
        const int frames = m_window->framesPainted();
        QTRY_VERIFY_WITH_TIMEOUT(m_window->framesPainted() > frames, frameTimeoutMs);
        QVERIFY2(m_window->errorText().isEmpty(), qPrintable(m_window->errorText()));
    }

    void resetViewReturnsToTheSceneCamera()
    {
        openWindow(m_scene, QString(), m_testSize);
        turnWheel(m_window.get(), 2.0);
        QTest::keyPress(m_window.get(), Qt::Key_A);
        QTest::qWait(100);
        QTest::keyRelease(m_window.get(), Qt::Key_A);
        QTRY_VERIFY_WITH_TIMEOUT(!m_window->orbitCamera().isZooming(), 5000);
        QVERIFY(glm::length(m_window->orbitCamera().position() - m_scene.camera.position) > 0.1);
        QTest::keyClick(m_window.get(), Qt::Key_R);
        QVERIFY(glm::length(m_window->orbitCamera().position() - m_scene.camera.position) < 1e-9);
        QVERIFY(glm::length(m_window->orbitCamera().target() - m_scene.camera.target) < 1e-9);
    }

    void screenshotIsTheTracedFrameAtDeviceSize()
    {
        QTemporaryDir folder;
        openWindow(m_scene, QString(), m_testSize);
        m_window->setScreenshotFolder(folder.path());
        QSignalSpy saved(m_window.get(), &RayWindow::screenshotSaved);
        QTest::keyClick(m_window.get(), Qt::Key_P);
        QCOMPARE(saved.count(), 1);
        const QString path = saved.first().first().toString();
        QVERIFY2(path.endsWith(QLatin1String(".png")) && QFile::exists(path), qPrintable(path));
        const Image image = readImage(path.toStdString(), 4096);
        const Image expected = clamped(m_expected);
        QCOMPARE(image.width, deviceTestSize.width());
        QCOMPARE(image.height, deviceTestSize.height());
        // The float frame, written once to 8 bits: half a step of rounding at most.
        const ImageDifference d = compareImages(image, expected, 0.5 / 255.0 + 1e-6);
        qInfo("screenshot vs headless render: %s", d.summary().c_str());
        QVERIFY2(d.fractionOver == 0.0, d.summary().c_str());

        // A folder that cannot be written to: said on screen, nothing else happens.
        QSignalSpy refused(m_window.get(), &RayWindow::errorShown);
        m_window->setScreenshotFolder(folder.filePath(QStringLiteral("missing/folder")));
        QTest::keyClick(m_window.get(), Qt::Key_P);
        QCOMPARE(saved.count(), 1);
        QCOMPARE(refused.count(), 1);
        qInfo("shown for an unwritable folder: %s", qPrintable(m_window->errorText()));
        QVERIFY(m_window->errorText().startsWith(QLatin1String("screenshot failed")));
    }

    void viewsAndEffectTogglesShowWhatTheHeadlessRendererTraces()
    {
        // Pass 0 at full resolution after each key: V, the cost heatmap (the picture
        // views/ViewColours makes of the headless heatmap data); V three times more, the
        // object ids; V, the picture again; F6, refraction off: the headless render
        // without refraction. The bottom of the frame holds the key's message (two lines of
        // twice the size at QT_SCALE_FACTOR 2) and is left out: the top half is compared.
        const int w = deviceTestSize.width(), h = deviceTestSize.height();
        Effects noRefraction;
        noRefraction.refraction = false;
        const Image heatmapData = headlessRender(m_scene, w, h, FrameView::Heatmap);
        const Image heatmap = clamped(colourView(FrameView::Heatmap, heatmapData));
        const Image ids = clamped(colourView(FrameView::ObjectId, headlessRender(m_scene, w, h, FrameView::ObjectId)));
        const Image refractionOff = clamped(headlessRender(m_scene, w, h, FrameView::Shaded, noRefraction));
        // Frames of the keys before the last one may be painted in between: only pass 0 of
        // the state the keys lead to is taken.
        QImage grabbed;
        HeatmapTotals grabbedTotals;
        bool wanted = false;
        FrameView wantedView = FrameView::Shaded;
        Effects wantedEffects;
        openWindow(m_scene, QString(), m_testSize, [&](RayWindow *window) {
            if (wanted && grabbed.isNull() && window->frameView() == wantedView && window->effects() == wantedEffects
                && window->accumulatedPasses() == 1 && window->renderScale() == 1.0) {
                grabbed = window->grabFramebuffer();
                grabbedTotals = window->heatmapTotals();
            }
        });
        const auto check = [&](const char *name, const std::function<void()> &keys, const Image &expected,
                               FrameView view, const Effects &effects) {
            grabbed = QImage();
            wantedView = view;
            wantedEffects = effects;
            wanted = true;
            keys();
            QTRY_VERIFY_WITH_TIMEOUT(!grabbed.isNull(), frameTimeoutMs);
            wanted = false;
            const int rows = h / 2;
            const Image shown = fromQImage(grabbed.copy(0, 0, w, rows));
            Image top(w, rows);
            std::copy_n(expected.pixels.begin(), top.pixels.size(), top.pixels.begin());
            const ImageDifference d = compareImages(shown, top, eightBitTolerance);
            qInfo("%s: window vs headless: %s", name, d.summary().c_str());
            if (d.fractionOver > 0.0)
                test::saveFailedComparison(QString::fromLatin1(name), shown, top);
            QVERIFY2(d.fractionOver == 0.0, name);
        };
        check("heatmap", [&] { QTest::keyClick(m_window.get(), Qt::Key_V); }, heatmap, FrameView::Heatmap, {});
        QCOMPARE(m_window->frameView(), FrameView::Heatmap);
        QCOMPARE(grabbedTotals.total(), heatmapTotals(heatmapData).total());
        check("object-id",
            [&] {
                for (int k = 0; k < 3; ++k)
                    QTest::keyClick(m_window.get(), Qt::Key_V);
            },
            ids, FrameView::ObjectId, {});
        QCOMPARE(m_window->frameView(), FrameView::ObjectId);
        check(
            "refraction-off",
            [&] {
                QTest::keyClick(m_window.get(), Qt::Key_V);
                QTest::keyClick(m_window.get(), Qt::Key_F6);
            },
            refractionOff, FrameView::Shaded, noRefraction);
        QCOMPARE(m_window->frameView(), FrameView::Shaded);
        QVERIFY(!m_window->effects().refraction);
        check("refraction-on", [&] { QTest::keyClick(m_window.get(), Qt::Key_F6); }, clamped(m_expected),
            FrameView::Shaded, {});
        QVERIFY(m_window->effects() == Effects {});
    }

    void heatmapOverlayShowsTheLegendAndTotals()
    {
        // Also README's picture: docs/images/window_heatmap.png comes from here.
        QImage converged;
        openWindow(m_scene, QString(), logical(QSize(640, 480)), [&](RayWindow *window) {
            if (window->frameView() == FrameView::Heatmap && window->accumulatedPasses() == RayWindow::convergedPasses)
                converged = window->grabFramebuffer();
        });
        m_window->setOverlayVisible(true);
        m_window->setFrameView(FrameView::Heatmap);
        QTRY_VERIFY_WITH_TIMEOUT(!converged.isNull(), 60000);
        QVERIFY(m_window->heatmapTotals().queueRays >= 640LL * 480);
        // The totals are on screen, as the overlay's painter laid them out.
        QTRY_VERIFY_WITH_TIMEOUT(
            drawnText().contains(QStringLiteral("rays this frame: %1 queue").arg(m_window->heatmapTotals().queueRays)),
            frameTimeoutMs);
        // The legend's bar in the bottom-right corner runs from the ramp's black to its
        // pale yellow (device pixels: at the scale of the screen).
        const int w = static_cast<int>(640 / m_dpr), h = static_cast<int>(480 / m_dpr);
        const int barWidth = std::min(240, w / 3), barY = h - 12 - 28 + 6; // as RayWindowViews draws it
        const auto device = [this](int logicalX, int logicalY) {
            return QPoint(static_cast<int>(logicalX * m_dpr), static_cast<int>(logicalY * m_dpr));
        };
        const QColor left = converged.pixelColor(device(w - barWidth - 12 + 1, barY));
        const QColor right = converged.pixelColor(device(w - 12 - 2, barY));
        qInfo("legend from %s to %s", qPrintable(left.name()), qPrintable(right.name()));
        QVERIFY(left.lightness() < 40);
        QVERIFY(right.lightness() > 200);
        QVERIFY(converged.save(test::outputDir() + QStringLiteral("/window_heatmap.png")));
    }

    void accuracyPanelShowsTheErrorTimeAndRaysOfAChangedSetting()
    {
        // F2 takes the converged 32-pass mean at the scene's settings as the reference;
        // the first pass after a change is one frame at the new settings, compared with it.
        QImage withPanel;
        openWindow(m_scene, QString(), m_testSize, [&](RayWindow *window) {
            // The overlay of pass n shows what pass n - 1 measured: from pass 3 on, the
            // PSNR of pass 1 and the time of pass 2.
            if (window->isAccuracyVisible() && window->quality().resolutionDivisor == 4
                && window->accumulatedPasses() >= 3 && withPanel.isNull())
                withPanel = window->grabFramebuffer();
        });
        QTRY_VERIFY_WITH_TIMEOUT(m_window->isConverged(), 60000);
        const QImage withoutPanel = m_window->grabFramebuffer();
        QTest::keyClick(m_window.get(), Qt::Key_F2);
        QVERIFY(m_window->isAccuracyVisible());
        QTRY_VERIFY_WITH_TIMEOUT(m_window->accuracyPanel().hasReference(), 60000);
        const AccuracyPanel &panel = m_window->accuracyPanel();
        QVERIFY(!panel.psnr());
        // U at full resolution changes nothing but starts a new frame at the scene's settings.
        QTest::keyClick(m_window.get(), Qt::Key_U);
        QTRY_VERIFY_WITH_TIMEOUT(panel.psnr().has_value(), frameTimeoutMs);
        QVERIFY(panel.measuredSettings() == panel.referenceSettings());
        const double atSceneSettings = *panel.psnr();
        // Shift+U twice: a quarter of the resolution each way.
        QTest::keyClick(m_window.get(), Qt::Key_U, Qt::ShiftModifier);
        QTest::keyClick(m_window.get(), Qt::Key_U, Qt::ShiftModifier);
        QCOMPARE(m_window->quality().resolutionDivisor, 4);
        QTRY_VERIFY_WITH_TIMEOUT(panel.measuredSettings().resolutionDivisor == 4 && panel.psnr(), frameTimeoutMs);
        const double atQuarter = *panel.psnr();
        QTRY_VERIFY_WITH_TIMEOUT(panel.frameMs() > 0.0, frameTimeoutMs);
        qInfo("PSNR of one frame against the reference: %.2f dB at the scene's settings, %.2f dB at 1/4 resolution;"
              " %.1f ms, %lld rays, %.2f Mrays/s",
            atSceneSettings, atQuarter, panel.frameMs(), panel.raysPerFrame(), panel.raysPerSecond() / 1e6);
        QVERIFY(std::isfinite(atSceneSettings));
        QVERIFY(std::isfinite(atQuarter));
        QVERIFY(atQuarter < atSceneSettings);
        // At least the primary rays of the quarter-size frame, at most what the heatmap allows.
        const QSize traced = scaledSize(deviceTestSize, 0.25);
        QVERIFY(panel.raysPerFrame() >= static_cast<long long>(traced.width()) * traced.height());
        QVERIFY(panel.raysPerSecond() > 0.0);
        const QString text = m_window->infoLines().join(QLatin1Char('\n'));
        QVERIFY2(text.contains(QStringLiteral("%1 dB").arg(atQuarter, 0, 'f', 1)), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("Mrays/s")), qPrintable(text));
        QTRY_VERIFY_WITH_TIMEOUT(drawnText().contains(QStringLiteral("Mrays/s")), frameTimeoutMs);
        // On the frame: the panel's text in its own colour at the top left, absent before.
        QTRY_VERIFY_WITH_TIMEOUT(!withPanel.isNull(), frameTimeoutMs);
        QVERIFY(withPanel.save(test::outputDir() + QStringLiteral("/window_accuracy.png")));
        const auto panelPixels = [](const QImage &image) {
            int count = 0;
            for (int y = 0; y < image.height() / 2; ++y)
                for (int x = 0; x < image.width(); ++x) {
                    const QColor c = image.pixelColor(x, y);
                    count += std::abs(c.red() - 255) < 20 && std::abs(c.green() - 230) < 20
                        && std::abs(c.blue() - 140) < 20;
                }
            return count;
        };
        qInfo(
            "panel-coloured pixels: %d with the panel, %d without", panelPixels(withPanel), panelPixels(withoutPanel));
        QVERIFY(panelPixels(withPanel) > panelPixels(withoutPanel) + 20);
    }

    void splitShowsPhongLeftAndRayTracingRight()
    {
        // X: left of the divider the headless render in the document's Phong mode, right
        // the ray-traced one, both pass 0 (the top half, away from the key's message, and
        // 3 device pixels either side of the divider's line are left out). Dragging the
        // divider moves it and does not orbit the view.
        const int w = deviceTestSize.width(), h = deviceTestSize.height();
        Scene phong = m_scene;
        phong.render.shading = Shading::Phong;
        const Image phongImage = clamped(headlessRender(phong, w, h));
        QImage grabbed;
        bool wanted = false;
        openWindow(m_scene, QString(), m_testSize, [&](RayWindow *window) {
            if (wanted && grabbed.isNull() && window->splitPosition() >= 0.0 && window->accumulatedPasses() == 1
                && window->renderScale() == 1.0)
                grabbed = window->grabFramebuffer();
        });
        wanted = true;
        QTest::keyClick(m_window.get(), Qt::Key_X);
        QTRY_VERIFY_WITH_TIMEOUT(!grabbed.isNull(), frameTimeoutMs);
        QCOMPARE(m_window->splitPosition(), 0.5);
        const Image shown = fromQImage(grabbed);
        const int side = w / 2 - 3;
        const struct {
            const char *name;
            int x;
            const Image &expected;
        } halves[] = {{"split-phong-left", 0, phongImage}, {"split-raytrace-right", w - side, clamped(m_expected)}};
        for (const auto &half : halves) {
            const Image part = crop(shown, half.x, 0, side, h / 2);
            const Image expected = crop(half.expected, half.x, 0, side, h / 2);
            const ImageDifference d = compareImages(part, expected, eightBitTolerance);
            qInfo("%s: %s", half.name, d.summary().c_str());
            if (d.fractionOver > 0.0)
                test::saveFailedComparison(QString::fromLatin1(half.name), part, expected);
            QVERIFY2(d.fractionOver == 0.0, half.name);
        }
        // The two sides differ: the glass and mirror balls are black on the Phong side.
        QVERIFY(compareImages(phongImage, clamped(m_expected), 0.1).fractionOver > 0.01);

        const Camera before = m_window->orbitCamera().camera();
        const QPoint divider(m_testSize.width() / 2, m_testSize.height() / 4);
        QTest::mousePress(m_window.get(), Qt::LeftButton, Qt::NoModifier, divider);
        for (int step = 1; step <= 4; ++step)
            QTest::mouseMove(m_window.get(), divider + QPoint(m_testSize.width() / 16 * step, 0));
        QTest::mouseRelease(
            m_window.get(), Qt::LeftButton, Qt::NoModifier, divider + QPoint(m_testSize.width() / 4, 0));
        QVERIFY2(std::abs(m_window->splitPosition() - 0.75) <= 1.0 / m_testSize.width(),
            qPrintable(QString::number(m_window->splitPosition())));
        QCOMPARE(m_window->orbitCamera().camera().position, before.position);
        QTest::keyClick(m_window.get(), Qt::Key_X);
        QVERIFY(m_window->splitPosition() < 0.0);
    }

    void splitOverlaySaysWhyGlassAndMirrorsAreDark()
    {
        // Also README's picture: docs/images/window_split.png comes from here.
        QImage converged;
        openWindow(m_scene, QString(), logical(QSize(640, 480)), [&](RayWindow *window) {
            if (window->splitPosition() >= 0.0 && window->accumulatedPasses() == RayWindow::convergedPasses)
                converged = window->grabFramebuffer();
        });
        m_window->setOverlayVisible(true);
        m_window->setSplit(0.5);
        QTRY_VERIFY_WITH_TIMEOUT(!converged.isNull(), 60000);
        QTRY_VERIFY_WITH_TIMEOUT(drawnText().contains(QStringLiteral("phong_factor 0")), frameTimeoutMs);
        QVERIFY(converged.save(test::outputDir() + QStringLiteral("/window_split.png")));
    }

    void keptViewAndScreenshotReproduceTheFrameHeadless()
    {
        // Orbit away from the scene's camera, then C and P: both files carry the window's
        // camera exactly, and the headless render through it (what --render --camera does)
        // is the screenshot within its 8-bit rounding, as screenshotIsTheTracedFrameAtDeviceSize.
        QTemporaryDir folder;
        openWindow(m_scene, QString(), m_testSize);
        m_window->setScreenshotFolder(folder.path());
        const QPoint start(m_testSize.width() / 4, m_testSize.height() / 2);
        QTest::mousePress(m_window.get(), Qt::LeftButton, Qt::NoModifier, start);
        for (int step = 1; step <= 4; ++step)
            QTest::mouseMove(m_window.get(), start + QPoint(10 * step, 4 * step));
        QTest::mouseRelease(m_window.get(), Qt::LeftButton, Qt::NoModifier, start + QPoint(40, 16));
        const Camera shown = m_window->orbitCamera().camera();
        QVERIFY(glm::length(shown.position - m_scene.camera.position) > 0.1);

        QSignalSpy kept(m_window.get(), &RayWindow::viewKept);
        QSignalSpy saved(m_window.get(), &RayWindow::screenshotSaved);
        QTest::keyClick(m_window.get(), Qt::Key_C);
        QTest::keyClick(m_window.get(), Qt::Key_P);
        QCOMPARE(kept.count(), 1);
        QCOMPARE(saved.count(), 1);
        for (const QString &path : {kept.first().first().toString(), saved.first().first().toString()}) {
            Camera read;
            try {
                read = loadKeptViewCamera(path.toStdString());
            } catch (const std::exception &e) {
                QFAIL(e.what());
            }
            QCOMPARE(read.position, shown.position);
            QCOMPARE(read.target, shown.target);
            QCOMPARE(read.up, shown.up);
            QCOMPARE(read.fovYDegrees, shown.fovYDegrees);
        }
        const std::string screenshot = saved.first().first().toString().toStdString();
        m_window.reset(); // one current context per thread: the window's goes first
        Scene moved = m_scene;
        moved.camera = shown;
        const Image headless = clamped(headlessRender(moved, deviceTestSize.width(), deviceTestSize.height()));
        const ImageDifference d = compareImages(readImage(screenshot, 4096), headless, 0.5 / 255.0 + 1e-6);
        qInfo("screenshot vs headless render through its kept camera: %s", d.summary().c_str());
        QVERIFY2(d.fractionOver == 0.0, d.summary().c_str());
    }

    void escapeLeavesTrackingThenFullscreenThenQuits()
    {
        openWindow(m_scene, QString(), m_testSize);
        QTest::mouseClick(m_window.get(), Qt::LeftButton, Qt::NoModifier, centre());
        QVERIFY(m_window->isTracking());
        QTest::keyClick(m_window.get(), Qt::Key_F11);
        QTRY_VERIFY_WITH_TIMEOUT(m_window->windowStates() & Qt::WindowFullScreen, 5000);
        QVERIFY(m_window->isTracking());
        QTest::keyClick(m_window.get(), Qt::Key_Escape);
        QVERIFY(!m_window->isTracking());
        QVERIFY(m_window->isVisible());
        QTest::keyClick(m_window.get(), Qt::Key_Escape);
        QTRY_VERIFY_WITH_TIMEOUT(!(m_window->windowStates() & Qt::WindowFullScreen), 5000);
        QVERIFY(m_window->isVisible());
        QTest::keyClick(m_window.get(), Qt::Key_Escape);
        QTRY_VERIFY_WITH_TIMEOUT(!m_window->isVisible(), 5000);
    }

    void helpAndInfoOverlaysDrawOverTheFrame()
    {
        // Also the documentation's screenshots: docs/images/window_*.png come from here.
        QImage plain, info, help;
        openWindow(m_scene, QString(), logical(QSize(640, 480)), [&](RayWindow *window) {
            if (window->accumulatedPasses() == RayWindow::convergedPasses) {
                QImage &slot = window->isHelpVisible() ? help : window->isOverlayVisible() ? info : plain;
                slot = window->grabFramebuffer();
            }
        });
        QTRY_VERIFY_WITH_TIMEOUT(!plain.isNull(), 60000);
        m_window->setOverlayVisible(true);
        QTest::keyClick(m_window.get(), Qt::Key_R);
        QTRY_VERIFY_WITH_TIMEOUT(!info.isNull(), 60000);
        QTest::keyClick(m_window.get(), Qt::Key_F1);
        QTest::keyClick(m_window.get(), Qt::Key_R);
        QTRY_VERIFY_WITH_TIMEOUT(!help.isNull(), 60000);
        for (const auto &[name, image] :
            {std::pair {"window_default", plain}, {"window_info", info}, {"window_help", help}})
            QVERIFY(image.save(test::outputDir() + QLatin1Char('/') + QLatin1String(name) + QStringLiteral(".png")));
        qInfo("overlay screenshots in %s", qPrintable(test::outputDir()));
        QVERIFY(info != plain);
        QVERIFY(help != info);
        // The overlay sits in the top-left corner, within the window's 8-pixel margin; the
        // rest of the frame is the scene. (At a device pixel ratio of 2 the window is 320x240
        // logical pixels and the panels reach its bottom: only the margin is checked there.)
        const int margin = static_cast<int>(8 * m_dpr);
        QCOMPARE(info.copy(640 - margin, 0, margin, 480), plain.copy(640 - margin, 0, margin, 480));
        if (m_dpr == 1.0)
            QCOMPARE(info.copy(0, 400, 640, 80), plain.copy(0, 400, 640, 80));
        QVERIFY(info.copy(0, 0, 200, 40) != plain.copy(0, 0, 200, 40));
    }

    void chineseOverlayAndHelpRenderChineseText()
    {
        // The zh_CN translation on the rendered frame: the help and info panels say what
        // the .ts file says, and the pixels differ from the English panels. A font with
        // CJK glyphs must be there, or Chinese comes out as boxes.
        QVERIFY2(!QFontDatabase().families(QFontDatabase::SimplifiedChinese).isEmpty(),
            "no font with Chinese glyphs (fc-list :lang=zh): apt-get install fonts-wqy-microhei");
        std::unique_ptr<QTranslator> chinese = loadUiTranslation(QStringLiteral("zh_CN"));
        QVERIFY(chinese);
        openWindow(m_scene, QString(), logical(QSize(640, 480)));
        QTRY_VERIFY_WITH_TIMEOUT(m_window->isConverged(), 60000);
        m_window->setOverlayVisible(true);
        // A converged window repaints without tracing: the frames differ in text only.
        const auto frame = [this](QImage &grabbed) {
            const int frames = m_window->framesPainted();
            m_window->update();
            QTRY_VERIFY_WITH_TIMEOUT(m_window->framesPainted() > frames, frameTimeoutMs);
            grabbed = m_window->grabFramebuffer();
        };
        QImage englishInfo, englishHelpFrame, chineseHelpFrame, chineseInfo;
        frame(englishInfo);
        const QStringList englishHelp = m_window->helpLines();
        QTest::keyClick(m_window.get(), Qt::Key_F1);
        frame(englishHelpFrame);
        QVERIFY(QCoreApplication::installTranslator(chinese.get()));
        frame(chineseHelpFrame);
        const QStringList chineseHelp = m_window->helpLines();
        QTest::keyClick(m_window.get(), Qt::Key_F1);
        frame(chineseInfo);
        const QStringList chineseInfoLines = m_window->drawnOverlay().sourceLines();
        QCoreApplication::removeTranslator(chinese.get());
        for (const QImage *image : {&englishInfo, &englishHelpFrame, &chineseHelpFrame, &chineseInfo})
            QVERIFY(!image->isNull());
        for (const auto &[name, image] :
            {std::pair {"window_info_zh_CN", chineseInfo}, {"window_help_zh_CN", chineseHelpFrame}})
            QVERIFY(image.save(test::outputDir() + QLatin1Char('/') + QLatin1String(name) + QStringLiteral(".png")));
        qInfo("%s", qPrintable(chineseHelp.join(QLatin1Char('\n'))));

        QCOMPARE(chineseHelp.size(), englishHelp.size());
        QCOMPARE(chineseHelp.first(), QStringLiteral("操作说明"));
        QVERIFY(chineseHelp.contains(QStringLiteral("T\t光线追踪 / 仅 Phong 模型")));
        QVERIFY(chineseInfoLines.join(QLatin1Char('\n')).contains(QStringLiteral("光线追踪，最大深度")));
        QVERIFY(chineseHelpFrame != englishHelpFrame);
        QVERIFY(chineseInfo != englishInfo);
        // Only the panels changed: outside the window's margin the frame is the same picture.
        const int margin = static_cast<int>(8 * m_dpr);
        QCOMPARE(chineseInfo.copy(640 - margin, 0, margin, 480), englishInfo.copy(640 - margin, 0, margin, 480));
        // And back in English after the translator is removed.
        QCOMPARE(m_window->helpLines(), englishHelp);
    }

    void hotReloadShowsValidEditsAndKeepsTheLastGoodScene()
    {
        QTemporaryDir folder;
        const QString path = folder.filePath(QStringLiteral("scene.json"));
        QByteArray json = reloadJson();
        writeFile(path, json);
        const Scene first = loadSceneFile(path.toStdString());
        openWindow(first, path, m_testSize);
        QSignalSpy shown(m_window.get(), &RayWindow::sceneShown);
        QSignalSpy refused(m_window.get(), &RayWindow::errorShown);

        // The user has turned the view; an edit elsewhere than the camera keeps it.
        QTest::mousePress(m_window.get(), Qt::LeftButton, Qt::NoModifier, QPoint(10, 50));
        QTest::mouseMove(m_window.get(), QPoint(50, 50));
        QTest::mouseRelease(m_window.get(), Qt::LeftButton, Qt::NoModifier, QPoint(50, 50));
        const double yaw = m_window->orbitCamera().yaw();

        // A valid edit, saved in place.
        writeFile(path, json.replace("\"radius\": 0.8", "\"radius\": 0.6"));
        QTRY_COMPARE_WITH_TIMEOUT(m_window->scene().spheres[0].radius, 0.6, 5000);
        QCOMPARE(m_window->orbitCamera().yaw(), yaw);
        QVERIFY(m_window->errorText().isEmpty());

        // A broken save: the error is shown, the previous scene stays and keeps rendering.
        writeFile(path, "{ \"version\": 1, \"camera\": ");
        QTRY_VERIFY_WITH_TIMEOUT(!refused.isEmpty(), 5000);
        qInfo("shown for a broken save: %s", qPrintable(m_window->errorText()));
        QVERIFY(m_window->errorText().contains(QLatin1String("scene.json")));
        QVERIFY(m_window->errorText().contains(QLatin1String("JSON")));
        QCOMPARE(m_window->scene().spheres[0].radius, 0.6);
        QVERIFY(m_window->title().contains(QLatin1String("error")));
        QImage refusedFrame;
        connect(m_window.get(), &QOpenGLWindow::frameSwapped, this, [&] {
            if (refusedFrame.isNull() && !m_window->errorText().isEmpty())
                refusedFrame = m_window->grabFramebuffer();
        });
        const int frames = m_window->framesPainted();
        QTest::keyClick(m_window.get(), Qt::Key_R);
        QTRY_VERIFY_WITH_TIMEOUT(m_window->framesPainted() > frames + 1, frameTimeoutMs);
        QVERIFY(m_window->accumulatedPasses() > 0);
        QVERIFY(refusedFrame.save(test::outputDir() + QStringLiteral("/window_reload_error.png")));

        // A save refused by validation names the JSON path.
        refused.clear();
        writeFile(path, QByteArray(json).replace("\"radius\": 0.6", "\"radius\": -1"));
        QTRY_VERIFY_WITH_TIMEOUT(!refused.isEmpty(), 5000);
        QVERIFY2(m_window->errorText().contains(QLatin1String("spheres[0].radius")), qPrintable(m_window->errorText()));

        // A save that names a damaged image (the 368-byte PNG whose text chunk claims
        // 1.7 GB): refused from the image's header, the last good scene stays.
        refused.clear();
        const QString damaged
            = test::testDataDir() + QStringLiteral("/fuzz_regressions/image_loading/png-text-chunk-claims-1.7-GB.png");
        writeFile(path,
            QByteArray(json).replace(
                "\"shininess\": 32 }", "\"shininess\": 32, \"texture\": \"" + damaged.toUtf8() + "\" }"));
        QTRY_VERIFY_WITH_TIMEOUT(!refused.isEmpty(), 5000);
        qInfo("shown for a save naming a damaged image: %s", qPrintable(m_window->errorText()));
        QVERIFY2(
            m_window->errorText().contains(QLatin1String("materials.red.texture")), qPrintable(m_window->errorText()));
        QVERIFY2(m_window->errorText().contains(QLatin1String("damaged PNG")), qPrintable(m_window->errorText()));
        QCOMPARE(m_window->scene().spheres[0].radius, 0.6);

        // Deleted and recreated (and saved by rename, as vim does): still watched.
        QVERIFY(QFile::remove(path));
        QTest::qWait(3 * SceneWatcher::settleMs + 200);
        QCOMPARE(m_window->scene().spheres[0].radius, 0.6);
        writeFile(path, json.replace("\"radius\": 0.6", "\"radius\": 0.5"));
        QTRY_COMPARE_WITH_TIMEOUT(m_window->scene().spheres[0].radius, 0.5, 5000);
        QVERIFY(m_window->errorText().isEmpty());
        QVERIFY(!m_window->title().contains(QLatin1String("error")));
        const QString temporary = path + QStringLiteral("~");
        writeFile(temporary, json.replace("\"radius\": 0.5", "\"radius\": 0.4"));
        QVERIFY(std::rename(qPrintable(temporary), qPrintable(path)) == 0);
        QTRY_COMPARE_WITH_TIMEOUT(m_window->scene().spheres[0].radius, 0.4, 5000);

        // An edit of the camera itself moves the view there.
        writeFile(path, json.replace("\"position\": [0, 2, 8]", "\"position\": [0, 2, 6]"));
        QTRY_VERIFY_WITH_TIMEOUT(glm::length(m_window->orbitCamera().position() - glm::dvec3(0, 2, 6)) < 1e-9, 5000);
        QVERIFY(shown.count() >= 4);

        // And the window shows what it loaded.
        QImage grabbed;
        connect(m_window.get(), &QOpenGLWindow::frameSwapped, this, [&] {
            if (grabbed.isNull() && m_window->accumulatedPasses() == 1 && m_window->renderScale() == 1.0)
                grabbed = m_window->grabFramebuffer();
        });
        QTest::keyClick(m_window.get(), Qt::Key_R);
        QTRY_VERIFY_WITH_TIMEOUT(!grabbed.isNull(), frameTimeoutMs);
        m_window->hide();
        m_window.reset();
        const Image expected = clamped(headlessRender(loadSceneFile(path.toStdString()), 320, 240));
        const ImageDifference d = compareImages(fromQImage(grabbed), expected, eightBitTolerance);
        qInfo("reloaded scene vs its headless render: %s", d.summary().c_str());
        QVERIFY2(d.fractionOver == 0.0, d.summary().c_str());
    }

    // A scene's meshes live in their own OBJ files (here in a subfolder): saving one
    // reloads the scene, as saving the scene file does.
    void savingAMeshFileReloadsTheScene()
    {
        QTemporaryDir folder;
        QVERIFY(QDir(folder.path()).mkpath(QStringLiteral("meshes")));
        const QString mesh = folder.filePath(QStringLiteral("meshes/sheet.obj"));
        writeFile(mesh, "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nf 1 2 3\n");
        const QString path = folder.filePath(QStringLiteral("scene.json"));
        writeFile(path,
            QByteArray(reloadJson())
                .replace("\"planes\":",
                    "\"meshes\": [ { \"file\": \"meshes/sheet.obj\", \"material\": \"red\" } ],\n  \"planes\":"));
        const Scene first = loadSceneFile(path.toStdString());
        QCOMPARE(first.triangles.size(), std::size_t {1});
        openWindow(first, path, m_testSize);
        writeFile(mesh, "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nf 1 2 3 4\n");
        QTRY_COMPARE_WITH_TIMEOUT(m_window->scene().triangles.size(), std::size_t {2}, 5000);
        QVERIFY(m_window->errorText().isEmpty());
    }

    void movingLowersTheTracedResolutionAt640x480()
    {
        // Frame times of the default scene at 640x480, moving
        // (a held key) and at rest, on this machine's GL.
        QVector<double> moving, resting;
        QVector<double> movingScales;
        QImage movingFrame;
        openWindow(m_scene, QString(), logical(QSize(640, 480)), [&](RayWindow *window) {
            if (window->isMoving()) {
                moving << window->lastFrameMs();
                movingScales << window->renderScale();
                if (moving.size() == 10)
                    movingFrame = window->grabFramebuffer();
            } else if (window->accumulatedPasses() > 1) {
                resting << window->lastFrameMs();
            }
        });
        // As a user sees it: the overlay's cost is in the frame time.
        m_window->setOverlayVisible(true);
        QTRY_VERIFY_WITH_TIMEOUT(resting.size() >= 8, 60000);
        QTest::keyPress(m_window.get(), Qt::Key_D);
        QTest::qWait(3000);
        QTest::keyRelease(m_window.get(), Qt::Key_D);
        QTRY_VERIFY_WITH_TIMEOUT(m_window->accumulatedPasses() >= RayWindow::convergedPasses, 60000);
        auto median = [](QVector<double> v) {
            std::sort(v.begin(), v.end());
            return v.isEmpty() ? 0.0 : v[v.size() / 2];
        };
        // The first moving frames still use the rest frames' estimate; judge the settled ones.
        const QVector<double> settled = moving.mid(3);
        const double budget = m_window->governor().budgetMs();
        m_window->makeCurrent();
        const QString renderer = QString::fromLatin1(
            reinterpret_cast<const char *>(m_window->context()->functions()->glGetString(GL_RENDERER)));
        m_window->doneCurrent();
        qInfo(
            "640x480 %s: at rest %.1f ms/frame (median of %d), moving %.1f ms/frame (median of %d, scale %.3f..%.3f), "
            "budget %.0f ms",
            qPrintable(renderer), median(resting), static_cast<int>(resting.size()), median(settled),
            static_cast<int>(settled.size()), *std::min_element(movingScales.begin(), movingScales.end()),
            *std::max_element(movingScales.begin(), movingScales.end()), budget);
        QVERIFY(settled.size() >= 10);
        QVERIFY(movingFrame.save(test::outputDir() + QStringLiteral("/window_moving.png")));
        // A full frame clearly over the budget must be traced smaller while moving; near
        // the budget (this tracer is now about at it here) full frames may fit, and do.
        if (median(resting) > 1.25 * budget)
            QVERIFY(*std::max_element(movingScales.begin() + 3, movingScales.end()) < 1.0);
        // Frame times themselves are reported above, not asserted: a timed assertion flakes
        // on a shared machine. How the scale answers a measured time is test_resolution_governor's.
    }

private:
    // Opens a window at size, waits for its first frame; onFrame runs after every frame.
    void openWindow(const Scene &scene, const QString &path, const QSize &size,
        const std::function<void(RayWindow *)> &onFrame = {})
    {
        m_window = std::make_unique<RayWindow>(scene, path);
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

    // The scene the hot-reload test edits: its own, so that edits of the sample scenes
    // cannot break it. The edits replace exact substrings of it.
    static QByteArray reloadJson()
    {
        return R"({
  "version": 1,
  "camera": { "position": [0, 2, 8], "target": [0, 0.8, 0], "up": [0, 1, 0], "fov_y": 45 },
  "skybox": "lake",
  "ambient": [0.3, 0.3, 0.3],
  "lights": [ { "position": [4, 6, 4] } ],
  "materials": {
    "glass": { "phong_factor": 0.0, "eta": 1.5 },
    "red":   { "phong_factor": 1.0, "eta": 0.0, "diffuse": [0.8, 0.1, 0.1], "specular": [0.5, 0.5, 0.5], "shininess": 32 }
  },
  "spheres": [ { "center": [0, 0.8, 0], "radius": 0.8, "material": "glass" },
               { "center": [1.5, 0.45, -1], "radius": 0.45, "material": "red" } ],
  "planes": [ { "point": [-5, 0, 5], "width": [10, 0, 0], "height": [0, 0, -10], "material": "red" } ]
}
)";
    }

    QSize logical(const QSize &device) const { return device / m_dpr; }
    // The overlays' lines the last paint laid out (each whole, before wrapping): what is
    // on screen.
    QString drawnText() const { return m_window->drawnOverlay().sourceLines().join(QLatin1Char('\n')); }
    QPoint centre() const { return QPoint(m_window->width() / 2, m_window->height() / 2); }

    QProcess m_windowManager;
    double m_dpr = 1.0;
    QSize m_testSize;
    Scene m_scene;
    Image m_expected;
    std::unique_ptr<RayWindow> m_window;
};

QTEST_MAIN(RayWindowTest)
#include "test_ray_window.moc"
