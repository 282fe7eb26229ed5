// Tests for app/bench's MeshBench: `raytrace --bench --mesh` at a tiny size. The knot has
// about the triangles asked for; the scene goes end to end (the OBJ file and the scene
// file are written, and the scene file loads with the knot in glass, standing on the
// floor); the row is timed (first frame and warm frames), POV-Ray's column filled where
// povray is installed; the arguments that do not go with --mesh are refused. Files stay in
// build/test-output/test_mesh_bench/.
#include "bench/BenchCommand.h"
#include "bench/MeshBench.h"
#include "bench/PovRayRun.h"
#include "cli/CommandLine.h"
#include "scene/SceneLoader.h"
#include "support/TestSupport.h"

#include <QDir>
#include <QFile>
#include <QtTest>

#include <algorithm>

using namespace rt;

namespace {

constexpr int askedTriangles = 600;

QString benchDir()
{
    return test::outputDir() + QStringLiteral("/mesh");
}

} // namespace

class MeshBenchTest : public QObject {
    Q_OBJECT

    QStringList m_row;
    QString m_markdown;
    bool m_povRay = false;
    int m_triangles = 0;

private slots:
    void initTestCase()
    {
        m_povRay = !findPovRay().empty();
        if (!m_povRay)
            qInfo("povray is not installed (Debian package povray): its column stays empty");
        const TorusKnotShape knot = meshBenchKnot(askedTriangles);
        m_triangles = 2 * knot.segments * knot.sides;
        QDir(benchDir()).removeRecursively();
        const CliOptions options = parseCommandLine({QStringLiteral("raytrace"), QStringLiteral("--bench"),
            QStringLiteral("--mesh"), QStringLiteral("--triangles"), QString::number(askedTriangles),
            QStringLiteral("--size"), QStringLiteral("64x48"), QStringLiteral("--rounds"), QStringLiteral("2"),
            QStringLiteral("--out"), benchDir()});
        QVERIFY(options.benchMesh);
        QCOMPARE(options.meshTriangles, askedTriangles);
        QCOMPARE(runBench(options), 0);

        QFile csv(benchDir() + QStringLiteral("/mesh.csv"));
        QVERIFY2(csv.open(QIODevice::ReadOnly), qPrintable(csv.fileName()));
        const QStringList lines = QString::fromUtf8(csv.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 2);
        QCOMPARE(
            lines[0], QStringLiteral("triangles,segments,sides,raytrace_first_ms,raytrace_ms,povray_ms,ratio,note"));
        m_row = lines[1].split(QLatin1Char(','));
        QFile md(benchDir() + QStringLiteral("/mesh.md"));
        QVERIFY(md.open(QIODevice::ReadOnly));
        m_markdown = QString::fromUtf8(md.readAll());
    }

    void knotHasAboutTheTrianglesAskedFor()
    {
        for (const int asked : {100, 2000, 100000, 1000000}) {
            const TorusKnotShape knot = meshBenchKnot(asked);
            const int made = 2 * knot.segments * knot.sides;
            qInfo("%d asked: %d segments x %d sides, %d triangles", asked, knot.segments, knot.sides, made);
            // Rounding the segments moves the count by at most one ring of 2 · sides / 2.
            QVERIFY(std::abs(made - asked) <= knot.sides);
            // Near-equilateral triangles: the tube is about nine times as long as it is round
            // (from the fewest sides, 3, on).
            if (asked < 2000)
                continue;
            const double proportion = static_cast<double>(knot.segments) / knot.sides;
            QVERIFY(proportion > 8.0 && proportion < 10.0);
        }
    }

    void meshIsTimedWithItsFirstFrame()
    {
        qInfo("row: %s", qPrintable(m_row.join(QStringLiteral(" | "))));
        QCOMPARE(m_row.size(), 8);
        QCOMPARE(m_row[0].toInt(), m_triangles);
        const double first = m_row[3].toDouble(), warm = m_row[4].toDouble();
        QVERIFY(warm > 0.0);
        QVERIFY(first > warm);
        QCOMPARE(!m_row[5].isEmpty(), m_povRay);
        QCOMPARE(!m_row[6].isEmpty(), m_povRay);
        QVERIFY(m_row[7].isEmpty()); // POV-Ray did not fail
        QVERIFY(m_markdown.contains(QStringLiteral("| %1 | ").arg(m_triangles)));
    }

    void sceneFileLoadsWithTheKnotInGlassOnTheFloor()
    {
        const QString name = QStringLiteral("/images/mesh-%1").arg(m_triangles);
        QVERIFY(QFile::exists(benchDir() + name + QStringLiteral(".obj")));
        const Scene scene = loadSceneFile((benchDir() + name + QStringLiteral(".json")).toStdString());
        QCOMPARE(scene.meshes.size(), std::size_t(1));
        QCOMPARE(scene.triangles.size(), std::size_t(m_triangles));
        QVERIFY(scene.materials[static_cast<std::size_t>(scene.meshes[0].material)].eta > 0.0); // glass
        QCOMPARE(scene.planes.size(), std::size_t(1));
        QVERIFY(scene.spheres.empty() && scene.boxes.empty());
        double lowest = 1e9;
        for (const Triangle &t : scene.triangles)
            for (const glm::dvec3 &v : t.vertices)
                lowest = std::min(lowest, v.y);
        qInfo("the knot's lowest point is %.4f above the floor", lowest - scene.planes[0].point.y);
        QVERIFY(lowest > scene.planes[0].point.y && lowest < scene.planes[0].point.y + 0.1);
    }

    void framesOfBothTracersAreKeptForALook()
    {
        const QString name = benchDir() + QStringLiteral("/images/mesh-%1").arg(m_triangles);
        QVERIFY(QFile::exists(name + QStringLiteral("-raytrace.png")));
        QCOMPARE(QFile::exists(name + QStringLiteral("-povray.png")), m_povRay);
    }

    void loadBenchTimesTheStepsAndKeepsTheTreeOnReload()
    {
        // --load: every step timed, and the reload of the file with its light edited keeps
        // the hierarchy and the buffers (one build in all).
        const QString dir = test::outputDir() + QStringLiteral("/mesh-load");
        QDir(dir).removeRecursively();
        const CliOptions options
            = parseCommandLine({QStringLiteral("raytrace"), QStringLiteral("--bench"), QStringLiteral("--mesh"),
                QStringLiteral("--load"), QStringLiteral("--triangles"), QString::number(askedTriangles),
                QStringLiteral("--size"), QStringLiteral("64x48"), QStringLiteral("--out"), dir});
        QVERIFY(options.benchMeshLoad);
        QCOMPARE(runBench(options), 0);
        QFile csv(dir + QStringLiteral("/mesh-load.csv"));
        QVERIFY2(csv.open(QIODevice::ReadOnly), qPrintable(csv.fileName()));
        const QStringList lines = QString::fromUtf8(csv.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.first(), QStringLiteral("step,ms"));
        QCOMPARE(lines.size(), 12);
        QFile md(dir + QStringLiteral("/mesh-load.md"));
        QVERIFY(md.open(QIODevice::ReadOnly));
        const QString markdown = QString::fromUtf8(md.readAll());
        QVERIFY2(markdown.contains(QStringLiteral("hierarchy kept, buffers kept")), qPrintable(markdown));
        QVERIFY2(markdown.contains(QStringLiteral("hierarchy builds: 1;")), qPrintable(markdown));
    }

    void argumentsThatDoNotGoWithMeshAreRefused_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::newRow("a scene") << QStringList {"--bench", "--mesh", "scenes/default.json"};
        QTest::newRow("scaling") << QStringList {"--bench", "--mesh", "--scaling"};
        QTest::newRow("knobs") << QStringList {"--bench", "--mesh", "--knobs", "max_depth"};
        QTest::newRow("counts") << QStringList {"--bench", "--mesh", "--counts", "8"};
        QTest::newRow("triangles without mesh") << QStringList {"--bench", "--scaling", "--triangles", "1000"};
        QTest::newRow("no triangles") << QStringList {"--bench", "--mesh", "--triangles", "0"};
        QTest::newRow("over the limit") << QStringList {"--bench", "--mesh", "--triangles", "1048577"};
        QTest::newRow("mesh without bench") << QStringList {"--mesh"};
        QTest::newRow("triangles without bench") << QStringList {"--triangles", "10"};
        QTest::newRow("load without mesh") << QStringList {"--bench", "--scaling", "--load"};
        QTest::newRow("load without bench") << QStringList {"--load"};
    }
    void argumentsThatDoNotGoWithMeshAreRefused()
    {
        QFETCH(QStringList, arguments);
        arguments.prepend(QStringLiteral("raytrace"));
        QVERIFY_EXCEPTION_THROWN(parseCommandLine(arguments), UsageError);
    }
};

QTEST_MAIN(MeshBenchTest)
#include "test_mesh_bench.moc"
