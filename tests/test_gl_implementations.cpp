// The sample scenes on a second OpenGL implementation: Mesa's zink (OpenGL on Vulkan)
// over the lavapipe Vulkan driver, against llvmpipe, through `raytrace --render` on EGL
// surfaceless, at 64x48. Two drivers that share no GLSL compiler back end agreeing
// within 0.02 per channel shows the renderer relies on OpenGL's rules, not on one
// implementation's. Each driver is a process of its own (Mesa chooses the driver once
// per process, from the environment): MESA_LOADER_DRIVER_OVERRIDE=zink with
// LIBGL_ALWAYS_SOFTWARE=1 (so that zink takes lavapipe), and XDG_RUNTIME_DIR a private
// folder. Needs the packages mesa-vulkan-drivers and libgl1-mesa-dri (.ci/install-deps).
#include "image/ImageCompare.h"
#include "image/ImageFile.h"
#include "support/TestSupport.h"

#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <memory>

using namespace rt;

namespace {

constexpr double implementationTolerance = 0.02;
const QString size = QStringLiteral("64x48");

// One render of a scene by one driver, started and not yet waited for.
struct DriverRun {
    std::unique_ptr<QProcess> process = std::make_unique<QProcess>();
    QString output;
};

DriverRun startRender(const QString &scene, const QString &output, const QProcessEnvironment &environment)
{
    DriverRun run;
    run.output = output;
    run.process->setProcessEnvironment(environment);
    run.process->start(QStringLiteral(RT_RAYTRACE_BINARY),
        {QStringLiteral("--render"), scene, QStringLiteral("-o"), output, QStringLiteral("--size"), size,
            QStringLiteral("--backend"), QStringLiteral("egl"), QStringLiteral("--stats")});
    return run;
}

// The GL_RENDERER the run reports; empty (and the test fails) when it did not finish well.
QString finishedRenderer(DriverRun &run)
{
    if (!run.process->waitForFinished(240000) || run.process->exitStatus() != QProcess::NormalExit
        || run.process->exitCode() != 0) {
        qWarning("%s", run.process->readAllStandardError().constData());
        return {};
    }
    const QJsonObject stats = QJsonDocument::fromJson(run.process->readAllStandardOutput()).object();
    return stats.value(QStringLiteral("gl_renderer")).toString();
}

} // namespace

class GlImplementationsTest : public QObject {
    Q_OBJECT

    QTemporaryDir m_runtime; // XDG_RUNTIME_DIR: private, as Mesa's Vulkan loader wants
    QTemporaryDir m_images;

    QProcessEnvironment m_llvmpipe;
    QProcessEnvironment m_zink;

private slots:
    void initTestCase()
    {
        QVERIFY(m_runtime.isValid() && m_images.isValid());
        m_llvmpipe = QProcessEnvironment::systemEnvironment();
        m_llvmpipe.remove(QStringLiteral("MESA_LOADER_DRIVER_OVERRIDE"));
        m_zink = m_llvmpipe;
        m_zink.insert(QStringLiteral("MESA_LOADER_DRIVER_OVERRIDE"), QStringLiteral("zink"));
        m_zink.insert(QStringLiteral("LIBGL_ALWAYS_SOFTWARE"), QStringLiteral("1"));
        m_zink.insert(QStringLiteral("XDG_RUNTIME_DIR"), m_runtime.path());
    }

    // One row per sample scene (each within Qt Test's time limit of a test function).
    void sampleSceneOnZinkAgreesWithLlvmpipe_data()
    {
        QTest::addColumn<QString>("scene");
        const QFileInfoList scenes
            = QDir(test::scenesDir()).entryInfoList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
        QCOMPARE(scenes.size(), 12);
        for (const QFileInfo &scene : scenes)
            QTest::newRow(qPrintable(scene.completeBaseName())) << scene.filePath();
    }

    void sampleSceneOnZinkAgreesWithLlvmpipe()
    {
        QFETCH(QString, scene);
        const QString name = QFileInfo(scene).completeBaseName();
        DriverRun onZink = startRender(scene, m_images.filePath(name + QStringLiteral("-zink.exr")), m_zink);
        DriverRun onLlvmpipe
            = startRender(scene, m_images.filePath(name + QStringLiteral("-llvmpipe.exr")), m_llvmpipe);
        const QString zinkRenderer = finishedRenderer(onZink);
        const QString llvmpipeRenderer = finishedRenderer(onLlvmpipe);
        QVERIFY2(zinkRenderer.startsWith(QStringLiteral("zink")), qPrintable(zinkRenderer));
        QVERIFY2(llvmpipeRenderer.startsWith(QStringLiteral("llvmpipe")), qPrintable(llvmpipeRenderer));
        const Image zinkImage = readImage(onZink.output.toStdString(), 64);
        const Image llvmpipeImage = readImage(onLlvmpipe.output.toStdString(), 64);
        const ImageDifference d = compareImages(zinkImage, llvmpipeImage, implementationTolerance);
        qInfo("%s: zink against llvmpipe: %s", qPrintable(name), d.summary().c_str());
        if (d.maxAbs > implementationTolerance)
            QFAIL(qPrintable(QStringLiteral("off by more than 0.02; images in ")
                + test::saveFailedComparison(name, zinkImage, llvmpipeImage)));
    }
};

QTEST_GUILESS_MAIN(GlImplementationsTest)
#include "test_gl_implementations.moc"
