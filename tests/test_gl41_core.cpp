// The ray tracer on OpenGL 4.1 core, the most macOS offers, as Mesa's overrides make it
// here: ctest runs this test under Xvfb with MESA_GL_VERSION_OVERRIDE=4.1 and
// MESA_GLSL_VERSION_OVERRIDE=410, so every context of this process is 4.1 core.
//   Every sample scene, traced headlessly (EGL) and in the RayWindow on 4.1, is within
//   1/255 of the 4.5 path: `raytrace --render` run as a child process without the
//   overrides (its --stats must say 4.5, this process's contexts 4.1).
//   Below 4.1 (the overrides at 3.3) the window and every headless backend refuse with
//   one message naming the version they got and the one they need, and exit 1.
// Fails, never skips, when X or GL is missing. Images of a failed comparison go to
// build/test-output/test_gl41_core/.
#include "context/HeadlessContext.h"
#include "gl/RayRenderer.h"
#include "image/ImageCompare.h"
#include "image/ImageFile.h"
#include "scene/SceneLoader.h"
#include "support/TestSupport.h"
#include "window/RayWindow.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QOpenGLContext>
#include <QProcess>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <memory>

using namespace rt;

namespace {

constexpr int width = 160, height = 120;
// Every channel within one 8-bit step (and float rounding of the step itself).
constexpr double tolerance = 1.0 / 255.0 + 1e-6;
constexpr int frameTimeoutMs = 60000;
constexpr int processTimeoutMs = 180000;

// The environment without Mesa's overrides: the 4.5 path.
QProcessEnvironment withoutOverrides()
{
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.remove(QStringLiteral("MESA_GL_VERSION_OVERRIDE"));
    environment.remove(QStringLiteral("MESA_GLSL_VERSION_OVERRIDE"));
    return environment;
}

using test::ProcessResult;

ProcessResult runRaytrace(const QStringList &arguments, const QProcessEnvironment &environment)
{
    return test::runProcess(QStringLiteral(RT_RAYTRACE_BINARY), arguments, environment, processTimeoutMs);
}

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

// A float render as an 8-bit framebuffer holds it: clamped, to the nearest step.
Image eightBit(Image image)
{
    for (float &v : image.pixels)
        v = std::round(std::clamp(v, 0.0f, 1.0f) * 255.0f) / 255.0f;
    return image;
}

} // namespace

class Gl41CoreTest : public QObject {
    Q_OBJECT

    void checkWithinAStep(const QString &name, const Image &actual, const Image &expected)
    {
        const ImageDifference d = compareImages(actual, expected, tolerance);
        qInfo("%s: %s", qPrintable(name), d.summary().c_str());
        if (d.fractionOver > 0.0 || d.nonFinite > 0) {
            const QString folder = test::saveFailedComparison(name, actual, expected);
            QFAIL(qPrintable(name + QStringLiteral(" differs: ") + QString::fromStdString(d.summary())
                + QStringLiteral("; images in ") + folder));
        }
    }

    // The 4.5 path's float image of the scene, from a child process without the overrides.
    Image renderOnGl45(const QString &path, const QString &name)
    {
        const QString out = test::outputDir() + QLatin1Char('/') + name + QStringLiteral("-gl45.exr");
        const ProcessResult run
            = runRaytrace({QStringLiteral("--render"), path, QStringLiteral("-o"), out, QStringLiteral("--size"),
                              QStringLiteral("%1x%2").arg(width).arg(height), QStringLiteral("--backend"),
                              QStringLiteral("egl"), QStringLiteral("--stats")},
                withoutOverrides());
        if (run.exitCode != 0)
            qWarning("raytrace --render: %s", run.err.constData());
        const QString version
            = QJsonDocument::fromJson(run.out).object().value(QStringLiteral("gl_version")).toString();
        if (!version.startsWith(QStringLiteral("4.5")))
            qWarning("the 4.5 path ran on \"%s\"", qPrintable(version));
        return run.exitCode == 0 && version.startsWith(QStringLiteral("4.5")) ? readImage(out.toStdString(), 4096)
                                                                              : Image();
    }

private slots:
    void initTestCase()
    {
        QVERIFY2(qgetenv("MESA_GL_VERSION_OVERRIDE") == "4.1" && qgetenv("MESA_GLSL_VERSION_OVERRIDE") == "410",
            "run with MESA_GL_VERSION_OVERRIDE=4.1 MESA_GLSL_VERSION_OVERRIDE=410 (ctest does)");
        QVERIFY2(QGuiApplication::platformName() == QLatin1String("xcb"),
            "run under Xvfb with QT_QPA_PLATFORM=xcb (ctest does)");
    }

    void cleanup() { m_window.reset(); }

    void everySampleSceneOnGl41MatchesGl45_data()
    {
        QTest::addColumn<QString>("path");
        const QStringList files
            = QDir(test::scenesDir()).entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
        QVERIFY2(files.size() >= 12, "scenes/ holds the twelve sample scenes");
        for (const QString &file : files)
            QTest::newRow(qPrintable(file)) << test::scenesDir() + QLatin1Char('/') + file;
    }

    void everySampleSceneOnGl41MatchesGl45()
    {
        QFETCH(QString, path);
        const QString name = QFileInfo(path).completeBaseName();
        const Scene scene = loadSceneFile(path.toStdString());
        const Image gl45 = renderOnGl45(path, name);
        QVERIFY2(gl45.width == width && gl45.height == height, "the 4.5 path rendered no image");

        // Headless, EGL at 4.1; the context goes before the window's is made current.
        Image headless;
        {
            auto context = createHeadlessContext(Backend::Egl, GlProfile::Core);
            {
                RayRenderer renderer(context->resolver());
                QVERIFY2(renderer.glVersion().rfind("4.1", 0) == 0, renderer.glVersion().c_str());
                renderer.setScene(scene);
                headless = renderer.renderImage(width, height);
            }
            context->doneCurrent();
        }
        checkWithinAStep(name + QStringLiteral("-headless-gl41-vs-gl45"), headless, gl45);

        // The window at 4.1: its first full-resolution pass, at t = 0 for a moving scene.
        QImage grabbed;
        m_window = std::make_unique<RayWindow>(scene, path);
        m_window->setOverlayVisible(false);
        m_window->resize(width, height);
        m_window->setPosition(20, 20);
        RayWindow *window = m_window.get();
        connect(window, &QOpenGLWindow::frameSwapped, this, [window, &grabbed] {
            const bool still
                = !window->isAnimated() || (window->animation().isPaused() && window->animation().time() == 0.0);
            if (grabbed.isNull() && still && window->accumulatedPasses() == 1 && window->renderScale() == 1.0)
                grabbed = window->grabFramebuffer();
        });
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(window));
        QTRY_VERIFY_WITH_TIMEOUT(window->framesPainted() > 0, frameTimeoutMs);
        QVERIFY2(window->errorText().isEmpty(), qPrintable(window->errorText()));
        if (window->isAnimated()) {
            QTest::keyClick(window, Qt::Key_Space);
            window->setAnimationTime(0.0);
        }
        QTRY_VERIFY_WITH_TIMEOUT(!grabbed.isNull(), frameTimeoutMs);
        const QSurfaceFormat format = window->context()->format();
        QCOMPARE(qMakePair(format.majorVersion(), format.minorVersion()), qMakePair(4, 1));
        // The info overlay, as drawn, says what the window runs on; nothing is compiled
        // out on 4.1. (It was folded away for the grab above.)
        const int painted = window->framesPainted();
        window->setOverlayVisible(true);
        QTRY_VERIFY_WITH_TIMEOUT(window->framesPainted() > painted, frameTimeoutMs);
        const QString info = window->drawnOverlay().topSourceLines().join(QLatin1Char('\n'));
        QVERIFY2(info.contains(QStringLiteral("OpenGL 4.1 core")) && info.contains(QStringLiteral("GLSL 410")),
            qPrintable(info));
        QCOMPARE(grabbed.size(), QSize(width, height));
        checkWithinAStep(name + QStringLiteral("-window-gl41-vs-gl45"), fromQImage(grabbed), eightBit(gl45));
    }

    void belowGl41EveryPathRefusesWithOneMessage_data()
    {
        QTest::addColumn<QStringList>("arguments");
        const QString scene = test::scenesDir() + QStringLiteral("/default.json");
        const QString out = test::outputDir() + QStringLiteral("/refused.png");
        const QStringList render {QStringLiteral("--render"), scene, QStringLiteral("-o"), out,
            QStringLiteral("--size"), QStringLiteral("32x24"), QStringLiteral("--backend")};
        QTest::newRow("window") << QStringList {scene};
        QTest::newRow("egl") << render + QStringList {QStringLiteral("egl")};
        QTest::newRow("osmesa") << render + QStringList {QStringLiteral("osmesa")};
        QTest::newRow("qt") << render + QStringList {QStringLiteral("qt")};
    }

    void belowGl41EveryPathRefusesWithOneMessage()
    {
        QFETCH(QStringList, arguments);
        QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
        environment.insert(QStringLiteral("MESA_GL_VERSION_OVERRIDE"), QStringLiteral("3.3"));
        environment.insert(QStringLiteral("MESA_GLSL_VERSION_OVERRIDE"), QStringLiteral("330"));
        const ProcessResult run = runRaytrace(arguments, environment);
        // The program's own lines (Qt may add its warnings about the runtime folder).
        const QStringList lines = QString::fromUtf8(run.err)
                                      .split(QLatin1Char('\n'), Qt::SkipEmptyParts)
                                      .filter(QRegularExpression(QStringLiteral("^raytrace:")));
        const QString message = lines.join(QLatin1Char('\n'));
        qInfo("exit %d: %s", run.exitCode, qPrintable(message));
        QCOMPARE(run.exitCode, 1);
        QCOMPARE(lines.size(), 1);
        QVERIFY2(message.contains(QStringLiteral("OpenGL is 3.3")), qPrintable(message));
        QVERIFY2(message.contains(QStringLiteral("needs OpenGL 4.1 core")), qPrintable(message));
    }

private:
    std::unique_ptr<RayWindow> m_window;
};

QTEST_MAIN(Gl41CoreTest)
#include "test_gl41_core.moc"
