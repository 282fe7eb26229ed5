// Tests for app/bench: the benchmark's numbers are real. A tiny sweep of many_balls (mirrors,
// glass and Phong balls: it needs depth, and its edges need samples) is run as
// `raytrace --bench` runs it, and its files are read back: bench.csv has one row per
// planned point, the error falls as max_depth and samples_per_pixel rise, the Pareto
// flags are those of the numbers in the file, bench.png is a PNG of the expected size.
// The files stay in build/test-output/test_bench/sweep/ for a person to look at.
#include "bench/BenchCommand.h"
#include "bench/BenchPlan.h"
#include "bench/BenchPlot.h"
#include "bench/BenchReport.h"
#include "bench/BenchRunner.h"
#include "cli/CommandLine.h"
#include "image/ImageFile.h"
#include "scene/SceneLoader.h"
#include "support/TestSupport.h"

#include <QtTest>

#include <algorithm>
#include <set>
#include <tuple>

using namespace rt;

namespace {

constexpr int width = 64, height = 48;
const QString knobs = QStringLiteral("max_depth,samples_per_pixel,shader");

// A rise smaller than this share of the previous error is float rounding, not a trend:
// once every ray is kept, deeper sweeps repeat the same image to within 1e-6.
constexpr double riseTolerance = 0.01;

struct CsvRow {
    QString scene, knob, value;
    double ms = 0, rmse = 0, psnr = 0, fractionOver = 0;
    bool pareto = false;
};

QString manyBalls()
{
    return test::scenesDir() + QStringLiteral("/many_balls.json");
}

QString sweepDir()
{
    return test::outputDir() + QStringLiteral("/sweep");
}

std::vector<CsvRow> rowsOf(const std::vector<CsvRow> &rows, const QString &knob)
{
    std::vector<CsvRow> selected;
    std::copy_if(
        rows.begin(), rows.end(), std::back_inserter(selected), [&](const CsvRow &row) { return row.knob == knob; });
    return selected;
}

PointResult point(double ms, double rmse)
{
    PointResult result;
    result.msMedian = ms;
    result.error.rmse = rmse;
    return result;
}

} // namespace

class BenchTest : public QObject {
    Q_OBJECT

    QStringList m_header;
    std::vector<CsvRow> m_rows;

    // The error must not rise along the sweep (within riseTolerance) and must fall overall.
    void checkErrorFalls(const QString &knob, double requiredDrop)
    {
        const std::vector<CsvRow> rows = rowsOf(m_rows, knob);
        QVERIFY(rows.size() >= 3);
        for (std::size_t i = 1; i < rows.size(); ++i) {
            qInfo("%s %s -> %s: RMSE %.6g -> %.6g", qPrintable(knob), qPrintable(rows[i - 1].value),
                qPrintable(rows[i].value), rows[i - 1].rmse, rows[i].rmse);
            QVERIFY2(rows[i].rmse <= rows[i - 1].rmse * (1.0 + riseTolerance),
                qPrintable(knob + QStringLiteral(" ") + rows[i].value + QStringLiteral(": the error rose")));
        }
        QVERIFY2(rows.back().rmse < requiredDrop * rows.front().rmse,
            qPrintable(QStringLiteral("%1: RMSE %2 at the top, %3 at the bottom")
                           .arg(knob)
                           .arg(rows.back().rmse)
                           .arg(rows.front().rmse)));
    }

private slots:
    void initTestCase()
    {
        QDir(sweepDir()).removeRecursively();
        const CliOptions options = parseCommandLine({QStringLiteral("raytrace"), QStringLiteral("--bench"), manyBalls(),
            QStringLiteral("--size"), QStringLiteral("%1x%2").arg(width).arg(height), QStringLiteral("--rounds"),
            QStringLiteral("2"), QStringLiteral("--knobs"), knobs, QStringLiteral("--out"), sweepDir()});
        QCOMPARE(options.mode, CliOptions::Mode::Bench);
        QCOMPARE(runBench(options), 0);

        QFile csv(sweepDir() + QStringLiteral("/bench.csv"));
        QVERIFY2(csv.open(QIODevice::ReadOnly), qPrintable(csv.fileName()));
        QStringList lines = QString::fromUtf8(csv.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QVERIFY(!lines.isEmpty());
        m_header = lines.takeFirst().split(QLatin1Char(','));
        for (const QString &line : lines) {
            const QStringList f = line.split(QLatin1Char(','));
            QCOMPARE(f.size(), 8);
            CsvRow row {f[0], f[1], f[2], f[3].toDouble(), f[4].toDouble(),
                f[5] == QLatin1String("inf") ? qInf() : f[5].toDouble(), f[6].toDouble(), f[7] == QLatin1String("1")};
            m_rows.push_back(row);
        }
    }

    void csvHasOneRowPerPlannedPoint()
    {
        QCOMPARE(m_header,
            QStringList({"scene", "knob", "value", "ms_median", "rmse", "psnr", "fraction_over_1_255", "pareto"}));
        const Scene scene = loadSceneFile(manyBalls().toStdString());
        const BenchPlan plan = planBench(scene, {Knob::MaxDepth, Knob::SamplesPerPixel, Knob::Shader}, width, height);
        std::vector<std::pair<QString, QString>> expected;
        for (const KnobSweep &sweep : plan.sweeps) {
            for (const BenchPoint &p : sweep.points)
                expected.emplace_back(QString::fromStdString(knobName(p.knob)), QString::fromStdString(p.value));
        }
        std::vector<std::pair<QString, QString>> written;
        for (const CsvRow &row : m_rows) {
            QCOMPARE(row.scene, QStringLiteral("many_balls"));
            written.emplace_back(row.knob, row.value);
            QVERIFY2(row.ms > 0.0 && std::isfinite(row.ms), qPrintable(row.knob + QLatin1Char('=') + row.value));
            QVERIFY(row.rmse >= 0.0 && row.fractionOver >= 0.0 && row.fractionOver <= 1.0);
        }
        QCOMPARE(written, expected);
        // The ladders: depth from 0 to 16, samples from 1 to 16, both with the scene's 8 and 1.
        QCOMPARE(rowsOf(m_rows, QStringLiteral("max_depth")).size(), std::size_t(9));
        QCOMPARE(rowsOf(m_rows, QStringLiteral("samples_per_pixel")).size(), std::size_t(5));
        QCOMPARE(rowsOf(m_rows, QStringLiteral("shader")).size(), std::size_t(2));
    }

    void errorFallsAsDepthRises()
    {
        // Depth 0 sees no reflection at all: the mirror ball is black.
        checkErrorFalls(QStringLiteral("max_depth"), 0.5);
    }

    void errorFallsAsSamplesPerPixelRise() { checkErrorFalls(QStringLiteral("samples_per_pixel"), 0.5); }

    void psnrAgreesWithRmse()
    {
        for (const CsvRow &row : m_rows) {
            if (row.rmse > 0.0)
                QVERIFY2(std::abs(row.psnr + 20.0 * std::log10(row.rmse)) < 0.01, qPrintable(row.knob + row.value));
        }
    }

    void specialisedAndFullShaderGiveOneImage()
    {
        const std::vector<CsvRow> rows = rowsOf(m_rows, QStringLiteral("shader"));
        QCOMPARE(rows.size(), std::size_t(2));
        QVERIFY(std::abs(rows[0].rmse - rows[1].rmse) < 1e-5);
    }

    void paretoFlagsAreThoseOfTheNumbers()
    {
        const auto fastest = std::min_element(
            m_rows.begin(), m_rows.end(), [](const CsvRow &a, const CsvRow &b) { return a.ms < b.ms; });
        const auto mostAccurate = std::min_element(
            m_rows.begin(), m_rows.end(), [](const CsvRow &a, const CsvRow &b) { return a.rmse < b.rmse; });
        QVERIFY2(fastest->pareto, qPrintable(fastest->knob + QLatin1Char('=') + fastest->value));
        QVERIFY2(mostAccurate->pareto, qPrintable(mostAccurate->knob + QLatin1Char('=') + mostAccurate->value));
        // Recomputed from the file's rounded numbers, with their rounding as slack.
        for (const CsvRow &row : m_rows) {
            const bool dominated = std::any_of(m_rows.begin(), m_rows.end(),
                [&](const CsvRow &other) { return other.ms < row.ms - 0.001 && other.rmse < row.rmse * (1.0 - 1e-5); });
            if (dominated)
                QVERIFY2(!row.pareto, qPrintable(row.knob + QLatin1Char('=') + row.value));
        }
    }

    void plotIsAReadablePngOfTheExpectedSize()
    {
        const Image plot = readImage((sweepDir() + QStringLiteral("/bench.png")).toStdString(), 4096);
        QCOMPARE(plot.width, plotPanelWidth);
        QCOMPARE(plot.height, plotPanelHeight);
        // Curves in colour, not a blank page: count the distinct colours drawn.
        std::set<std::tuple<float, float, float>> colours;
        for (int y = 0; y < plot.height; y += 2) {
            for (int x = 0; x < plot.width; x += 2) {
                const glm::vec3 c = plot.at(x, y);
                colours.insert({c.r, c.g, c.b});
            }
        }
        qInfo("bench.png: %dx%d, %zu distinct colours", plot.width, plot.height, colours.size());
        QVERIFY(colours.size() > 20);
    }

    void markdownHasTheTableAndTheSpeedup()
    {
        QFile md(sweepDir() + QStringLiteral("/bench.md"));
        QVERIFY(md.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(md.readAll());
        QVERIFY(text.contains(QStringLiteral("## many_balls")));
        QVERIFY(text.contains(QStringLiteral("**Specialised vs full shader:** full ")));
        QVERIFY(text.contains(QStringLiteral("| max_depth | **8** (scene) |")));
        QVERIFY(text.contains(QStringLiteral("llvmpipe")));
    }

    void unknownKnobIsRefusedWithExit2()
    {
        const CliOptions options = parseCommandLine(
            {QStringLiteral("raytrace"), QStringLiteral("--bench"), manyBalls(), QStringLiteral("--knobs"),
                QStringLiteral("max_dept"), QStringLiteral("--out"), sweepDir() + QStringLiteral("-refused")});
        QCOMPARE(runBench(options), 2);
        QVERIFY(!QFile::exists(sweepDir() + QStringLiteral("-refused/bench.csv")));
    }

    void benchOptionsAreParsedAndChecked()
    {
        const CliOptions options = parseCommandLine({QStringLiteral("raytrace"), QStringLiteral("--bench"),
            QStringLiteral("a.json"), QStringLiteral("b.json")});
        QCOMPARE(options.benchScenes, std::vector<std::string>({"a.json", "b.json"}));
        QCOMPARE(options.width, 320);
        QCOMPARE(options.height, 240);
        QCOMPARE(options.benchOutDir, std::string("bench-out"));
        QVERIFY(options.benchKnobs.empty());
        QVERIFY_EXCEPTION_THROWN(parseCommandLine({QStringLiteral("raytrace"), QStringLiteral("--bench")}), UsageError);
        QVERIFY_EXCEPTION_THROWN(parseCommandLine({QStringLiteral("raytrace"), QStringLiteral("--out"),
                                     QStringLiteral("d"), QStringLiteral("a.json")}),
            UsageError);
        QVERIFY_EXCEPTION_THROWN(parseCommandLine({QStringLiteral("raytrace"), QStringLiteral("--bench"),
                                     QStringLiteral("a.json"), QStringLiteral("--frames"), QStringLiteral("3")}),
            UsageError);
        QVERIFY_EXCEPTION_THROWN(parseCommandLine({QStringLiteral("raytrace"), QStringLiteral("--bench"),
                                     QStringLiteral("a.json"), QStringLiteral("--rounds"), QStringLiteral("0")}),
            UsageError);
    }

    void sceneWithoutTransportSkipsTheKnobsThatCannotChangeIt()
    {
        // soft_shadows: Phong balls only, one area light of 16 samples.
        const Scene scene = loadSceneFile((test::scenesDir() + QStringLiteral("/soft_shadows.json")).toStdString());
        const BenchPlan plan = planBench(scene, allKnobs(), 320, 240);
        std::set<Knob> swept, skipped;
        for (const KnobSweep &sweep : plan.sweeps)
            swept.insert(sweep.knob);
        for (const SkippedKnob &s : plan.skipped)
            skipped.insert(s.knob);
        QCOMPARE(skipped, std::set<Knob>({Knob::MaxDepth, Knob::QueueSize, Knob::MinPower}));
        QVERIFY(swept.count(Knob::LightSamples) && swept.count(Knob::SamplesPerPixel) && swept.count(Knob::Resolution));
        const auto lights = std::find_if(
            plan.sweeps.begin(), plan.sweeps.end(), [](const KnobSweep &s) { return s.knob == Knob::LightSamples; });
        const auto sceneSetting = std::find_if(
            lights->points.begin(), lights->points.end(), [](const BenchPoint &p) { return p.isSceneSetting; });
        QVERIFY(sceneSetting != lights->points.end());
        QCOMPARE(sceneSetting->value, std::string("16"));
        // The reference takes more light samples than the top of the sweep.
        QCOMPARE(plan.converged.lightSamples, std::vector<int>({64}));
        QCOMPARE(lights->points.back().variant.lightSamples, std::vector<int>({32}));
    }

    void resolutionPointsAreSharesOfTheBenchSize()
    {
        const Scene scene = loadSceneFile(manyBalls().toStdString());
        const BenchPlan plan = planBench(scene, {Knob::Resolution}, 320, 240);
        QCOMPARE(plan.sweeps.size(), std::size_t(1));
        std::vector<std::string> values;
        for (const BenchPoint &p : plan.sweeps[0].points)
            values.push_back(p.value);
        QCOMPARE(values, std::vector<std::string>({"80x60", "160x120", "240x180", "320x240"}));
    }

    void paretoFrontKeepsTiesAndDropsDominatedPoints()
    {
        std::vector<PointResult> points
            = {point(10, 0.1), point(20, 0.05), point(20, 0.08), point(40, 0.05), point(10, 0.1), point(80, 0.01)};
        markParetoFront(points);
        const std::vector<bool> expected = {true, true, false, false, true, true};
        for (std::size_t i = 0; i < points.size(); ++i)
            QCOMPARE(points[i].pareto, expected[i]);
    }

    void bilinearScalingKeepsAFlatImageAndASameSizeImage()
    {
        Image flat(4, 3);
        for (int y = 0; y < 3; ++y) {
            for (int x = 0; x < 4; ++x)
                flat.set(x, y, {0.25f, 0.5f, 0.75f});
        }
        const Image scaled = scaleBilinear(flat, 16, 12);
        QCOMPARE(scaled.width, 16);
        QCOMPARE(scaled.height, 12);
        for (float v : scaled.pixels)
            QVERIFY(v == 0.25f || v == 0.5f || v == 0.75f);
        Image ramp(2, 1);
        ramp.set(0, 0, glm::vec3(0.0f));
        ramp.set(1, 0, glm::vec3(1.0f));
        const Image same = scaleBilinear(ramp, 2, 1);
        QCOMPARE(same.pixels, ramp.pixels);
        // Texel centres: target x = 1 of 4 lies at source 0.25, three quarters of texel 0.
        QCOMPARE(scaleBilinear(ramp, 4, 1).at(1, 0).r, 0.25f);
    }
};

QTEST_MAIN(BenchTest)
#include "test_bench.moc"
