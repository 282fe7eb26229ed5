// Tests for the install rules (packaging/CMakeLists.txt) and app/program: the build is
// installed into a staging prefix, the prefix is moved away from where it was installed
// (so neither the build tree nor the install path can be what the programs read), and
// the installed programs render an installed sample scene with a bundled skybox and a
// texture, and a bounce_demo frame, equal to the build tree's.
#include "support/TestSupport.h"

#include "image/ImageCompare.h"
#include "image/ImageFile.h"

#include <QDir>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

using namespace rt;

namespace {

struct Run {
    int exitCode = -1;
    QString output;
};

Run run(const QString &program, const QStringList &arguments)
{
    QProcess process;
    process.setProcessChannelMode(QProcess::MergedChannels);
    // The installed programs must find their data by themselves.
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.remove(QStringLiteral("RAYTRACE_SKYBOX_DIR"));
    environment.remove(QStringLiteral("RAYTRACE_SCENE_DIR"));
    process.setProcessEnvironment(environment);
    process.start(program, arguments);
    Run result;
    if (!process.waitForFinished(120000) || process.exitStatus() != QProcess::NormalExit)
        return result;
    result.exitCode = process.exitCode();
    result.output = QString::fromLocal8Bit(process.readAll());
    return result;
}

} // namespace

class InstallTest : public QObject {
    Q_OBJECT

    QTemporaryDir m_scratch;
    QString m_prefix; // the installed tree, after the move

    QString installed(const QString &relative) const { return m_prefix + QLatin1Char('/') + relative; }
    QString output(const char *name) const { return m_scratch.filePath(QLatin1String(name)); }

private slots:
    void initTestCase()
    {
        QVERIFY(m_scratch.isValid());
        const QString staging = m_scratch.filePath(QStringLiteral("staging"));
        const Run install = run(QStringLiteral(RT_CMAKE_COMMAND),
            {QStringLiteral("--install"), QStringLiteral(RT_BUILD_DIR), QStringLiteral("--prefix"), staging});
        QVERIFY2(install.exitCode == 0, qPrintable(install.output));
        m_prefix = m_scratch.filePath(QStringLiteral("moved"));
        QVERIFY(QDir().rename(staging, m_prefix));
    }

    void installedProgramsSayTheirVersion()
    {
        for (const char *program : {"raytrace", "bounce_demo"}) {
            const Run version
                = run(installed(QStringLiteral("bin/") + QLatin1String(program)), {QStringLiteral("--version")});
            qInfo("%s", qPrintable(version.output.trimmed()));
            QCOMPARE(version.exitCode, 0);
            QVERIFY(version.output.startsWith(QLatin1String(program) + QStringLiteral(" " RT_PROJECT_VERSION)));
        }
    }

    void installedRaytraceFindsItsDataBesideItsPrefix()
    {
        const Run help = run(installed(QStringLiteral("bin/raytrace")), {QStringLiteral("--help")});
        QCOMPARE(help.exitCode, 0);
        QVERIFY2(help.output.contains(
                     QStringLiteral("Sample scenes (") + installed(QStringLiteral("share/raytrace/scenes"))),
            qPrintable(help.output));
        QVERIFY(help.output.contains(QStringLiteral("Bundled skyboxes (")
            + installed(QStringLiteral("share/raytrace/skyboxes")) + QStringLiteral("): lake orientation sunset")));
        QVERIFY(help.output.contains(QStringLiteral("default.json")));
    }

    // default.json: the lake skybox, a textured floor, glass and mirrors.
    void installedRaytraceRendersAsTheBuildTreeDoes()
    {
        const QStringList size = {QStringLiteral("--size"), QStringLiteral("96x72")};
        const Run fromInstall = run(installed(QStringLiteral("bin/raytrace")),
            QStringList {QStringLiteral("--render"), installed(QStringLiteral("share/raytrace/scenes/default.json")),
                QStringLiteral("-o"), output("installed.exr")}
                + size);
        QVERIFY2(fromInstall.exitCode == 0, qPrintable(fromInstall.output));
        const Run fromBuild = run(QStringLiteral(RT_RAYTRACE_BINARY),
            QStringList {QStringLiteral("--render"), test::scenesDir() + QStringLiteral("/default.json"),
                QStringLiteral("-o"), output("build.exr")}
                + size);
        QVERIFY2(fromBuild.exitCode == 0, qPrintable(fromBuild.output));
        const ImageDifference d = compareImages(readImage(output("installed.exr").toStdString(), 96),
            readImage(output("build.exr").toStdString(), 96), 0.0);
        qInfo("installed vs build tree: %s", d.summary().c_str());
        QCOMPARE(d.maxAbs, 0.0);
    }

    void installedBounceDemoRendersAsTheBuildTreeDoes()
    {
        const QStringList frame = {QStringLiteral("--size"), QStringLiteral("96x72"), QStringLiteral("--time"),
            QStringLiteral("0.4"), QStringLiteral("--skybox"), QStringLiteral("sunset")};
        const Run fromInstall = run(installed(QStringLiteral("bin/bounce_demo")),
            QStringList {QStringLiteral("--render"), output("installed-bounce.png")} + frame);
        QVERIFY2(fromInstall.exitCode == 0, qPrintable(fromInstall.output));
        const Run fromBuild = run(QStringLiteral(RT_BOUNCE_DEMO_BINARY),
            QStringList {QStringLiteral("--render"), output("build-bounce.png")} + frame);
        QVERIFY2(fromBuild.exitCode == 0, qPrintable(fromBuild.output));
        const ImageDifference d = compareImages(readImage(output("installed-bounce.png").toStdString(), 96),
            readImage(output("build-bounce.png").toStdString(), 96), 0.0);
        qInfo("installed vs build tree: %s", d.summary().c_str());
        QCOMPARE(d.maxAbs, 0.0);
    }

    void installedMenuEntriesAndIconsAreInPlace()
    {
        for (const char *program : {"raytrace", "bounce_demo"}) {
            QVERIFY(QFileInfo::exists(
                installed(QStringLiteral("share/applications/%1.desktop").arg(QLatin1String(program)))));
            QVERIFY(QFileInfo::exists(
                installed(QStringLiteral("share/icons/hicolor/256x256/apps/%1.png").arg(QLatin1String(program)))));
        }
        QVERIFY(QFileInfo::exists(installed(QStringLiteral("share/raytrace/scenes/textures/checker.png"))));
        const Run validate = run(QStringLiteral("desktop-file-validate"),
            {installed(QStringLiteral("share/applications/raytrace.desktop")),
                installed(QStringLiteral("share/applications/bounce_demo.desktop"))});
        qInfo("desktop-file-validate: exit %d %s", validate.exitCode, qPrintable(validate.output.trimmed()));
        QVERIFY2(validate.exitCode == 0 && validate.output.trimmed().isEmpty(), qPrintable(validate.output));
    }
};

QTEST_GUILESS_MAIN(InstallTest)
#include "test_install.moc"
