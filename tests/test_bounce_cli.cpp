// Tests for bounce_demo's command line (bounce_demo/main.cpp), run as a separate process:
// exit 0 for a written frame, 2 and one message for bad arguments, 1 for other failures.
#include "support/TestSupport.h"

#include "image/ImageFile.h"

#include <QProcess>
#include <QtTest>

namespace {

struct Run {
    int exitCode = -1;
    QString errors;
};

Run runDemo(const QStringList &arguments)
{
    QProcess process;
    process.start(QStringLiteral(RT_BOUNCE_DEMO_BINARY), arguments);
    Run run;
    if (!process.waitForFinished(60000) || process.exitStatus() != QProcess::NormalExit)
        return run;
    run.exitCode = process.exitCode();
    run.errors = QString::fromLocal8Bit(process.readAllStandardError());
    return run;
}

} // namespace

class BounceCliTest : public QObject {
    Q_OBJECT
private slots:
    void rendersAFrameOfTheAskedSize_data()
    {
        QTest::addColumn<QString>("backend");
        QTest::newRow("egl") << QStringLiteral("egl");
        QTest::newRow("osmesa") << QStringLiteral("osmesa");
    }
    void rendersAFrameOfTheAskedSize()
    {
        QFETCH(QString, backend);
        const QString out = rt::test::outputDir() + QStringLiteral("/cli-%1.png").arg(backend);
        QFile::remove(out);
        const Run run = runDemo({QStringLiteral("--render"), out, QStringLiteral("--size"), QStringLiteral("160x120"),
            QStringLiteral("--time"), QStringLiteral("0.7"), QStringLiteral("--material"), QStringLiteral("2"),
            QStringLiteral("--light-angle"), QStringLiteral("45"), QStringLiteral("--backend"), backend});
        QVERIFY2(run.exitCode == 0, qPrintable(run.errors));
        const rt::Image image = rt::readImage(out.toStdString(), 1024);
        QCOMPARE(image.width, 160);
        QCOMPARE(image.height, 120);
        // The light is pure white somewhere: something was drawn.
        bool white = false;
        for (int y = 0; y < image.height; ++y) {
            for (int x = 0; x < image.width; ++x)
                white = white || image.at(x, y) == glm::vec3(1.0f);
        }
        QVERIFY(white);
    }

    void badArgumentsExitWith2AndOneMessage_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("mentions");
        const QString out = rt::test::outputDir() + QStringLiteral("/never.png");
        QTest::newRow("size") << QStringList {"--render", out, "--size", "0x10"} << "--size";
        QTest::newRow("size text") << QStringList {"--render", out, "--size", "big"} << "--size";
        QTest::newRow("material") << QStringList {"--render", out, "--material", "6"} << "--material";
        QTest::newRow("time") << QStringList {"--render", out, "--time", "-1"} << "--time";
        QTest::newRow("time text") << QStringList {"--render", out, "--time", "soon"} << "--time";
        QTest::newRow("light angle") << QStringList {"--render", out, "--light-angle", "nan"} << "--light-angle";
        QTest::newRow("backend") << QStringList {"--render", out, "--backend", "vulkan"} << "--backend";
        QTest::newRow("skybox") << QStringList {"--render", out, "--skybox", "/nonexistent/sky"} << "--skybox";
        QTest::newRow("unknown option") << QStringList {"--render", out, "--frobnicate"} << "frobnicate";
        QTest::newRow("size without render") << QStringList {"--size", "10x10"} << "--render";
        QTest::newRow("language") << QStringList {"--lang", "fr"} << "--lang";
        QTest::newRow("language for a render") << QStringList {"--render", out, "--lang", "zh_CN"} << "--lang";
        QTest::newRow("stray argument") << QStringList {"--render", out, "extra"} << "extra";
    }
    void badArgumentsExitWith2AndOneMessage()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QString, mentions);
        const Run run = runDemo(arguments);
        qInfo("%s", qPrintable(run.errors.trimmed()));
        QCOMPARE(run.exitCode, 2);
        QCOMPARE(run.errors.trimmed().count(QLatin1Char('\n')), 0);
        QVERIFY(run.errors.contains(mentions));
    }

    void helpNamesTheRenderOptions()
    {
        QProcess process;
        process.start(QStringLiteral(RT_BOUNCE_DEMO_BINARY), {QStringLiteral("--help")});
        QVERIFY(process.waitForFinished(60000));
        QCOMPARE(process.exitCode(), 0);
        const QString help = QString::fromLocal8Bit(process.readAllStandardOutput());
        for (const char *option : {"--render", "--size", "--time", "--material", "--light-angle", "--backend"})
            QVERIFY2(help.contains(QLatin1String(option)), option);
    }

    void unwritableOutputExitsWith1()
    {
        const Run run = runDemo({QStringLiteral("--render"), QStringLiteral("/nonexistent/folder/frame.png"),
            QStringLiteral("--size"), QStringLiteral("32x32")});
        QCOMPARE(run.exitCode, 1);
        QVERIFY(run.errors.contains(QStringLiteral("/nonexistent/folder/frame.png")));
    }
};

QTEST_GUILESS_MAIN(BounceCliTest)
#include "test_bounce_cli.moc"
