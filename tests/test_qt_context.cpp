// Tests for app/context/QtContext, the headless backend through Qt's own QOffscreenSurface
// and QOpenGLContext (what Windows and macOS have): under Xvfb with Qt's xcb platform it
// renders every sample scene as the EGL backend does, every channel within 1/255, and
// `raytrace --render --backend qt` uses it. Without a platform that makes GL contexts (no
// display; Qt's offscreen platform) it refuses with one message and exit 1.
// Fails, never skips, when X or GL is missing. Images of a failed comparison go to
// build/test-output/test_qt_context/.
#include "context/HeadlessContext.h"
#include "gl/RayRenderer.h"
#include "glcore/GlVersion.h"
#include "image/ImageCompare.h"
#include "scene/SceneLoader.h"
#include "support/TestSupport.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QtTest>

#include <memory>

using namespace rt;

namespace {

constexpr int width = 160, height = 120;
constexpr double backendTolerance = 1.0 / 255.0;
constexpr int processTimeoutMs = 120000;

// A headless context with its renderer; only one is current at a time (GLVND allows one
// current context per thread, and a Qt GLX context fails while an EGL one is current).
struct TracerBackend {
    std::unique_ptr<HeadlessContext> context;
    std::unique_ptr<RayRenderer> renderer;

    explicit TracerBackend(Backend which)
        : context(createHeadlessContext(which, GlProfile::Core))
        , renderer(std::make_unique<RayRenderer>(context->resolver()))
    {
        context->doneCurrent();
    }
    ~TracerBackend()
    {
        context->makeCurrent();
        renderer.reset();
        context->doneCurrent();
    }
    Image render(const Scene &scene)
    {
        context->makeCurrent();
        renderer->setScene(scene);
        Image image = renderer->renderImage(width, height);
        context->doneCurrent();
        return image;
    }
};

using test::ProcessResult;

ProcessResult runRaytrace(const QStringList &arguments, const QProcessEnvironment &environment)
{
    return test::runProcess(QStringLiteral(RT_RAYTRACE_BINARY), arguments, environment, processTimeoutMs);
}

QStringList renderArguments(const QString &out)
{
    return {QStringLiteral("--render"), test::scenesDir() + QStringLiteral("/default.json"), QStringLiteral("-o"), out,
        QStringLiteral("--size"), QStringLiteral("32x24"), QStringLiteral("--backend"), QStringLiteral("qt")};
}

} // namespace

class QtContextTest : public QObject {
    Q_OBJECT
    std::unique_ptr<TracerBackend> m_egl, m_qt;

private slots:
    void initTestCase()
    {
        QVERIFY2(QGuiApplication::platformName() == QLatin1String("xcb"),
            "run under Xvfb with QT_QPA_PLATFORM=xcb (ctest does)");
        m_egl = std::make_unique<TracerBackend>(Backend::Egl);
        m_qt = std::make_unique<TracerBackend>(Backend::Qt);
    }

    void cleanupTestCase()
    {
        m_egl.reset();
        m_qt.reset();
    }

    void isTheQtBackendOnTheTracersVersion()
    {
        QCOMPARE(m_qt->context->backend(), Backend::Qt);
        QCOMPARE(backendName(Backend::Qt), std::string("qt"));
        QCOMPARE(parseBackend("qt"), std::optional<Backend>(Backend::Qt));
        m_qt->context->makeCurrent();
        const std::string version = m_qt->renderer->glVersion();
        m_qt->context->doneCurrent();
        qInfo("Qt's context: %s", version.c_str());
        QVERIFY2(glVersionRefusal(parseGlVersion(version)).empty(), version.c_str());
    }

    void everySampleSceneMatchesTheEglRender_data()
    {
        QTest::addColumn<QString>("path");
        const QStringList files
            = QDir(test::scenesDir()).entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
        QVERIFY2(files.size() >= 12, "scenes/ holds the twelve sample scenes");
        for (const QString &file : files)
            QTest::newRow(qPrintable(file)) << test::scenesDir() + QLatin1Char('/') + file;
    }

    void everySampleSceneMatchesTheEglRender()
    {
        QFETCH(QString, path);
        const QString name = QFileInfo(path).completeBaseName() + QStringLiteral("-qt-vs-egl");
        const Scene scene = loadSceneFile(path.toStdString());
        const Image egl = m_egl->render(scene);
        const Image qt = m_qt->render(scene);
        const ImageDifference d = compareImages(qt, egl, backendTolerance);
        qInfo("%s: %s", qPrintable(name), d.summary().c_str());
        if (d.fractionOver > 0.0 || d.nonFinite > 0) {
            const QString folder = test::saveFailedComparison(name, qt, egl);
            QFAIL(qPrintable(name + QStringLiteral(" differs: ") + QString::fromStdString(d.summary())
                + QStringLiteral("; images in ") + folder));
        }
    }

    void commandLineRendersWithTheQtBackend()
    {
        const QString out = test::outputDir() + QStringLiteral("/qt-backend.png");
        QFile::remove(out);
        const ProcessResult run = runRaytrace(
            renderArguments(out) + QStringList {QStringLiteral("--stats")}, QProcessEnvironment::systemEnvironment());
        QVERIFY2(run.exitCode == 0, run.err.constData());
        QCOMPARE(QJsonDocument::fromJson(run.out).object().value(QStringLiteral("backend")).toString(),
            QStringLiteral("qt"));
        QVERIFY(QFile::exists(out));
    }

    void withoutAPlatformForGlItRefusesWithOneMessage_data()
    {
        QTest::addColumn<QString>("platform"); // QT_QPA_PLATFORM; empty: unset
        QTest::addColumn<QString>("says");
        QTest::newRow("no display") << QString() << QStringLiteral("no display");
        QTest::newRow("offscreen platform")
            << QStringLiteral("offscreen") << QStringLiteral("\"offscreen\" platform makes no OpenGL context");
    }

    void withoutAPlatformForGlItRefusesWithOneMessage()
    {
        QFETCH(QString, platform);
        QFETCH(QString, says);
        QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
        environment.remove(QStringLiteral("DISPLAY"));
        environment.remove(QStringLiteral("WAYLAND_DISPLAY"));
        if (platform.isEmpty())
            environment.remove(QStringLiteral("QT_QPA_PLATFORM"));
        else
            environment.insert(QStringLiteral("QT_QPA_PLATFORM"), platform);
        const ProcessResult run
            = runRaytrace(renderArguments(test::outputDir() + QStringLiteral("/no.png")), environment);
        const QStringList lines = QString::fromUtf8(run.err)
                                      .split(QLatin1Char('\n'), Qt::SkipEmptyParts)
                                      .filter(QRegularExpression(QStringLiteral("^raytrace:")));
        qInfo("exit %d: %s", run.exitCode, qPrintable(lines.join(QLatin1Char('\n'))));
        QCOMPARE(run.exitCode, 1);
        QCOMPARE(lines.size(), 1);
        QVERIFY2(lines.front().contains(says), qPrintable(lines.front()));
    }
};

QTEST_MAIN(QtContextTest)
#include "test_qt_context.moc"
