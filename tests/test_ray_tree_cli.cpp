// Tests for raytrace --explain and --ray-tree (app/cli/ExplainCommand, docs/cli.md), run as a
// user runs them, as a separate process: the table and the JSON of a pixel's tree, its value
// against the pixel `raytrace --reference` writes, the tree drawn over a written image, and
// the refusals (exit 2, one message).
#include "image/ImageFile.h"
#include "support/TestSupport.h"

#include <QtTest>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <glm/geometric.hpp>

using namespace rt;

namespace {

struct Run {
    int status = -1;
    QString out, err;
};

Run raytrace(const QStringList &arguments)
{
    QProcess process;
    process.start(QStringLiteral(RT_RAYTRACE_BINARY), arguments);
    Run run;
    if (!process.waitForFinished(240000))
        return run;
    run.status = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    run.out = QString::fromUtf8(process.readAllStandardOutput());
    run.err = QString::fromUtf8(process.readAllStandardError());
    return run;
}

QString glassBall()
{
    return test::scenesDir() + QStringLiteral("/glass_ball.json");
}

// The glass ball fills the middle of glass_ball.json's view.
const QString size = QStringLiteral("64x48");
constexpr int pickX = 32, pickY = 24;

QString output(const QString &name)
{
    return test::outputDir() + QLatin1Char('/') + name;
}

// The primary ray's colour (raytree/RayTreePainter: yellow, 255 220 0), as a file holds it.
const glm::vec3 primaryColour(1.0f, 220.0f / 255.0f, 0.0f);

} // namespace

class RayTreeCliTest : public QObject {
    Q_OBJECT
private slots:
    void explainPrintsTheTable()
    {
        // The built-in scene at the default 640x480.
        const Run run = raytrace({QStringLiteral("--explain"), QStringLiteral("320,240")});
        QVERIFY2(run.status == 0, qPrintable(run.err));
        const QStringList lines = run.out.trimmed().split(QLatin1Char('\n'));
        qInfo("%s", qPrintable(run.out));
        QVERIFY(lines.first().startsWith(QStringLiteral("pixel 320,240 of 640x480")));
        QVERIFY(lines[2].contains(QStringLiteral("primary")));
        QVERIFY(lines.last().startsWith(QStringLiteral("pixel value (reference): ")));
        QVERIFY(lines[lines.size() - 2].startsWith(QStringLiteral("sum of contributions: ")));
    }

    void explainJsonValueIsTheReferencePixel()
    {
        const Run run = raytrace({QStringLiteral("--explain"), QStringLiteral("%1,%2").arg(pickX).arg(pickY),
            glassBall(), QStringLiteral("--size"), size, QStringLiteral("--json")});
        QVERIFY2(run.status == 0, qPrintable(run.err));
        QJsonParseError error;
        const QJsonObject tree = QJsonDocument::fromJson(run.out.toUtf8(), &error).object();
        QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(error.errorString()));
        const QJsonArray rays = tree.value(QStringLiteral("rays")).toArray();
        QVERIFY(rays.size() >= 3);
        QCOMPARE(rays.first().toObject().value(QStringLiteral("kind")).toString(), QStringLiteral("primary"));
        QCOMPARE(tree.value(QStringLiteral("sum")), tree.value(QStringLiteral("value")));

        // The CPU reference's own image of the scene, written by another run, holds the
        // same value at that pixel (as a float).
        const QString exr = output(QStringLiteral("glass-ball-reference.exr"));
        const Run reference = raytrace(
            {QStringLiteral("--reference"), glassBall(), QStringLiteral("--size"), size, QStringLiteral("-o"), exr});
        QVERIFY2(reference.status == 0, qPrintable(reference.err));
        const glm::vec3 written = readImage(exr.toStdString(), 4096).at(pickX, pickY);
        const QJsonArray value = tree.value(QStringLiteral("value")).toArray();
        const glm::vec3 explained(static_cast<float>(value[0].toDouble()), static_cast<float>(value[1].toDouble()),
            static_cast<float>(value[2].toDouble()));
        qInfo("explained (%.9g, %.9g, %.9g), written (%.9g, %.9g, %.9g)", explained.r, explained.g, explained.b,
            written.r, written.g, written.b);
        QCOMPARE(explained, written);
    }

    void rayTreeIsDrawnOverTheImage_data()
    {
        QTest::addColumn<QString>("command");
        QTest::newRow("reference") << QStringLiteral("--reference");
        QTest::newRow("render") << QStringLiteral("--render");
    }

    void rayTreeIsDrawnOverTheImage()
    {
        QFETCH(QString, command);
        const QString plainPath = output(command.mid(2) + QStringLiteral("-plain.exr"));
        const QString drawnPath = output(command.mid(2) + QStringLiteral("-ray-tree.exr"));
        const QStringList common {command, glassBall(), QStringLiteral("--size"), size};
        const Run plain = raytrace(common + QStringList {QStringLiteral("-o"), plainPath});
        QVERIFY2(plain.status == 0, qPrintable(plain.err));
        const Run drawn = raytrace(common
            + QStringList {QStringLiteral("-o"), drawnPath, QStringLiteral("--ray-tree"),
                QStringLiteral("%1,%2").arg(pickX).arg(pickY)});
        QVERIFY2(drawn.status == 0, qPrintable(drawn.err));
        const Image before = readImage(plainPath.toStdString(), 4096);
        const Image after = readImage(drawnPath.toStdString(), 4096);
        // The primary ray, seen end on, is a dot of its colour on the picked pixel; the
        // rest of the picture is the picture, but where a ray is drawn.
        QVERIFY(glm::length(after.at(pickX, pickY) - primaryColour) < 1.5f / 255.0f);
        int changed = 0;
        for (int y = 0; y < before.height; ++y)
            for (int x = 0; x < before.width; ++x)
                changed += before.at(x, y) != after.at(x, y) ? 1 : 0;
        qInfo("%s --ray-tree: %d of %d pixels drawn over", qPrintable(command), changed, before.width * before.height);
        QVERIFY(changed > 10);
        QVERIFY(changed < before.width * before.height / 2);
    }

    void badPixelsAndOptionsAreRefused_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("message");
        QTest::newRow("outside") << QStringList {QStringLiteral("--explain"), QStringLiteral("640,0")}
                                 << QStringLiteral("outside the 640x480 image");
        QTest::newRow("outside the size")
            << QStringList {QStringLiteral("--explain"), QStringLiteral("10,48"), QStringLiteral("--size"), size}
            << QStringLiteral("outside the 64x48 image");
        QTest::newRow("not X,Y") << QStringList {QStringLiteral("--explain"), QStringLiteral("3;4")}
                                 << QStringLiteral("wants X,Y");
        QTest::newRow("negative") << QStringList {QStringLiteral("--explain=-3,4")} << QStringLiteral("wants X,Y");
        QTest::newRow("two scenes") << QStringList {QStringLiteral("--explain"), QStringLiteral("1,1"), glassBall(),
            glassBall()} << QStringLiteral("takes one SCENE");
        QTest::newRow("with --render") << QStringList {QStringLiteral("--explain"), QStringLiteral("1,1"),
            QStringLiteral("--render"), glassBall()}
                                       << QStringLiteral("--render is not used with --explain");
        QTest::newRow("with -o") << QStringList {QStringLiteral("--explain"), QStringLiteral("1,1"),
            QStringLiteral("-o"), QStringLiteral("x.png")}
                                 << QStringLiteral("is not used with --explain");
        QTest::newRow("--json alone") << QStringList {QStringLiteral("--json")}
                                      << QStringLiteral("it is used with --explain");
        QTest::newRow("--ray-tree alone") << QStringList {QStringLiteral("--ray-tree"), QStringLiteral("1,1")}
                                          << QStringLiteral("it is used with --render, --reference");
        QTest::newRow("--ray-tree outside") << QStringList {QStringLiteral("--reference"), glassBall(),
            QStringLiteral("-o"), output("x.png"), QStringLiteral("--size"), size, QStringLiteral("--ray-tree"),
            QStringLiteral("64,0")} << QStringLiteral("outside the 64x48 image");
        QTest::newRow("--ray-tree --sequence") << QStringList {QStringLiteral("--reference"), glassBall(),
            QStringLiteral("-o"), output("f_%04d.png"), QStringLiteral("--size"), size, QStringLiteral("--sequence"),
            QStringLiteral("2"), QStringLiteral("1"), QStringLiteral("--ray-tree"), QStringLiteral("1,1")}
                                               << QStringLiteral("does not apply to --sequence");
        QTest::newRow("missing scene") << QStringList {QStringLiteral("--explain"), QStringLiteral("1,1"),
            QStringLiteral("no-such-scene.json")}
                                       << QStringLiteral("no-such-scene.json");
    }

    void badPixelsAndOptionsAreRefused()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QString, message);
        const Run run = raytrace(arguments);
        qInfo("%s -> %d: %s", qPrintable(arguments.join(QLatin1Char(' '))), run.status, qPrintable(run.err.trimmed()));
        QCOMPARE(run.status, 2);
        QVERIFY2(run.err.contains(message), qPrintable(run.err));
        QVERIFY(run.out.isEmpty());
    }
};

QTEST_GUILESS_MAIN(RayTreeCliTest)
#include "test_ray_tree_cli.moc"
