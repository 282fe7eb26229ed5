// Tests for app/bench's ScalingSweep: `raytrace --bench --scaling` at a tiny size, one
// scene the loader takes and one one sphere over its limit. The table has a row per N;
// the first is timed (first frame and warm frames), the second says "refused" with the
// loader's own message; POV-Ray's column is filled where povray is installed (and says
// so where it is not); the plot is a PNG of the documented size. The arguments that do
// not go with --scaling are refused; the frames of both tracers are kept. Files stay in
// build/test-output/test_scaling_sweep/.
#include "bench/BenchCommand.h"
#include "bench/BenchPlot.h"
#include "bench/PovRayRun.h"
#include "cli/CommandLine.h"
#include "image/ImageFile.h"
#include "scene/Scene.h"
#include "support/TestSupport.h"

#include <QDir>
#include <QFile>
#include <QtTest>

using namespace rt;

namespace {

QString sweepDir()
{
    return test::outputDir() + QStringLiteral("/sweep");
}

QStringList csvFields(const QString &line)
{
    // The note, the last field, may be quoted and hold commas.
    QStringList fields = line.section(QLatin1Char(','), 0, 4).split(QLatin1Char(','));
    QString note = line.section(QLatin1Char(','), 5);
    if (note.startsWith(QLatin1Char('"')))
        note = note.mid(1, note.size() - 2).replace(QStringLiteral("\"\""), QStringLiteral("\""));
    fields.append(note);
    return fields;
}

} // namespace

class ScalingSweepTest : public QObject {
    Q_OBJECT

    std::vector<QStringList> m_rows;
    QString m_markdown;
    bool m_povRay = false;

private slots:
    void initTestCase()
    {
        m_povRay = !findPovRay().empty();
        if (!m_povRay)
            qInfo("povray is not installed (Debian package povray): its column stays empty");
        QDir(sweepDir()).removeRecursively();
        // 4 spheres go through the brute-force loops, 64 through the bounding hierarchy
        // (past hierarchyCrossoverObjects). No count can pass the loader's limit any more:
        // --counts stops at 100 000, below the 262 144 spheres a scene may hold.
        const CliOptions options
            = parseCommandLine({QStringLiteral("raytrace"), QStringLiteral("--bench"), QStringLiteral("--scaling"),
                QStringLiteral("--counts"), QStringLiteral("4,64"), QStringLiteral("--size"), QStringLiteral("64x48"),
                QStringLiteral("--rounds"), QStringLiteral("2"), QStringLiteral("--out"), sweepDir()});
        QVERIFY(options.benchScaling);
        QCOMPARE(runBench(options), 0);

        QFile csv(sweepDir() + QStringLiteral("/scaling.csv"));
        QVERIFY2(csv.open(QIODevice::ReadOnly), qPrintable(csv.fileName()));
        const QStringList lines = QString::fromUtf8(csv.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.value(0), QStringLiteral("spheres,raytrace_first_ms,raytrace_ms,povray_ms,ratio,note"));
        for (int i = 1; i < lines.size(); ++i)
            m_rows.push_back(csvFields(lines[i]));
        QFile md(sweepDir() + QStringLiteral("/scaling.md"));
        QVERIFY(md.open(QIODevice::ReadOnly));
        m_markdown = QString::fromUtf8(md.readAll());
    }

    void loadedSceneIsTimedWithItsFirstFrame()
    {
        QCOMPARE(m_rows.size(), std::size_t(2));
        const QStringList &row = m_rows[0];
        qInfo("N = 4: %s", qPrintable(row.join(QStringLiteral(" | "))));
        QCOMPARE(row[0], QStringLiteral("4"));
        const double first = row[1].toDouble(), warm = row[2].toDouble();
        // The first frame includes the warm frame's work and the program's compilation.
        QVERIFY(warm > 0.0);
        QVERIFY(first > warm);
        QCOMPARE(!row[3].isEmpty(), m_povRay);
        QCOMPARE(!row[4].isEmpty(), m_povRay);
        if (m_povRay)
            QVERIFY(std::abs(row[4].toDouble() - warm / row[3].toDouble()) < 1e-3 * warm / row[3].toDouble() + 1e-3);
    }

    void sceneThroughTheHierarchyIsTimedToo()
    {
        const QStringList &row = m_rows.at(1);
        qInfo("N = 64: %s", qPrintable(row.join(QStringLiteral(" | "))));
        QCOMPARE(row[0], QStringLiteral("64"));
        QVERIFY(row[2].toDouble() > 0.0);
        QVERIFY(row[5].isEmpty()); // no refusal note
        QCOMPARE(!row[3].isEmpty(), m_povRay);
        QVERIFY(m_markdown.contains(QStringLiteral("| raytrace | ")));
        QVERIFY(!m_markdown.contains(QStringLiteral(" refused |")));
    }

    void framesOfBothTracersAreKeptForALook()
    {
        const QString images = sweepDir() + QStringLiteral("/images/");
        QVERIFY(QFile::exists(images + QStringLiteral("scaling-4-raytrace.png")));
        QVERIFY(QFile::exists(images + QStringLiteral("scaling-64-raytrace.png")));
        QCOMPARE(QFile::exists(images + QStringLiteral("scaling-4-povray.png")), m_povRay);
    }

    void plotIsWritten()
    {
        const Image plot = readImage((sweepDir() + QStringLiteral("/scaling.png")).toStdString(), 4096);
        QCOMPARE(plot.width, plotPanelWidth);
        QCOMPARE(plot.height, plotPanelHeight);
    }

    void argumentsThatDoNotGoWithScalingAreRefused_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::newRow("a scene") << QStringList {"--bench", "--scaling", "scenes/default.json"};
        QTest::newRow("knobs") << QStringList {"--bench", "--scaling", "--knobs", "max_depth"};
        QTest::newRow("counts without scaling") << QStringList {"--bench", "scenes/default.json", "--counts", "8"};
        QTest::newRow("no counts") << QStringList {"--bench", "--scaling", "--counts", ","};
        QTest::newRow("zero spheres") << QStringList {"--bench", "--scaling", "--counts", "8,0"};
        QTest::newRow("scaling without bench") << QStringList {"--scaling"};
    }
    void argumentsThatDoNotGoWithScalingAreRefused()
    {
        QFETCH(QStringList, arguments);
        arguments.prepend(QStringLiteral("raytrace"));
        QVERIFY_EXCEPTION_THROWN(parseCommandLine(arguments), UsageError);
    }
};

QTEST_MAIN(ScalingSweepTest)
#include "test_scaling_sweep.moc"
