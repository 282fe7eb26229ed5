// Differential testing: random scenes over the whole scene format (tests/differential/
// SceneGenerator), each traced by glsl.frag and by the CPU reference at a tiny size and
// compared (tests/differential/DifferentialRun: a pixel may differ by more than 0.1 only
// within the range the reference spans when the scene moves by float's uncertainty about
// it, the camera by 1e-5 of the viewing distance and spheres' radii by up to 2^-22, i.e. where
// the ray passes within rounding of a discontinuity). Then every minimised
// finding of earlier hunts, tests/data/differential/*.json, at the size it was found at.
// docs/differential-testing.md says what the fixed seeds cover and what only a long hunt
// (differential_tester --minutes N) does. Images of a failed comparison, and the scene,
// go to build/test-output/test_differential/.
#include "differential/DifferentialRun.h"
#include "differential/SceneGenerator.h"
#include "scene/SceneLoader.h"
#include "support/TestSupport.h"

#include <QtTest>

#include <QJsonDocument>

#include <memory>

using namespace rt;
using namespace rt::differential;

namespace {

// The fixed set: 300 seeds, three scenes to a structure (100 structures to compile on
// llvmpipe, where each first draw costs 1-2 s), at 24x18.
constexpr int firstSeed = 0, seedCount = 300, scenesPerStructure = 3;
constexpr int width = 24, height = 18;

QString differentialDir()
{
    return test::testDataDir() + QStringLiteral("/differential");
}

} // namespace

class DifferentialTest : public QObject {
    Q_OBJECT
    std::unique_ptr<DifferentialRunner> m_runner;

    void check(const QString &name, const QJsonObject &json, const Verdict &verdict, const QString &hint)
    {
        qInfo("%s: %s", qPrintable(name), qPrintable(verdict.summary()));
        if (verdict.agrees)
            return;
        const QString folder = test::saveFailedComparison(name, verdict.glsl, verdict.reference);
        QFile file(folder + QLatin1Char('/') + name + QStringLiteral(".json"));
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(QJsonDocument(json).toJson());
        QFAIL(qPrintable(
            name + QStringLiteral(" ") + verdict.summary() + QStringLiteral("; scene and images in ") + folder + hint));
    }

private slots:
    void initTestCase()
    {
        // No GL is a broken machine, not a reason to skip: the context's creation throws.
        m_runner = std::make_unique<DifferentialRunner>(differentialDir());
    }

    void cleanupTestCase()
    {
        qInfo("%zu programs compiled", m_runner->programsCompiled());
        m_runner.reset();
    }

    void randomScenesAgreeWithTheReference_data()
    {
        QTest::addColumn<int>("seed");
        for (int seed = firstSeed; seed < firstSeed + seedCount; ++seed)
            QTest::newRow(qPrintable(QStringLiteral("seed %1").arg(seed))) << seed;
    }

    void randomScenesAgreeWithTheReference()
    {
        QFETCH(int, seed);
        GeneratorOptions options;
        options.scenesPerStructure = scenesPerStructure;
        const QJsonObject json = generateScene(static_cast<std::uint64_t>(seed), options);
        check(QStringLiteral("seed-%1").arg(seed), withSize(json, width, height),
            m_runner->compare(json, width, height),
            QStringLiteral("; shrink it: differential_tester --seeds %1..%1 --size %2x%3 --scenes-per-structure %4")
                .arg(seed)
                .arg(width)
                .arg(height)
                .arg(scenesPerStructure));
    }

    void regressionScenesAgreeWithTheReference_data()
    {
        QTest::addColumn<QString>("path");
        const QStringList files
            = QDir(differentialDir()).entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
        QVERIFY2(!files.isEmpty(), "tests/data/differential holds the minimised findings");
        for (const QString &file : files)
            QTest::newRow(qPrintable(file)) << differentialDir() + QLatin1Char('/') + file;
    }

    void regressionScenesAgreeWithTheReference()
    {
        QFETCH(QString, path);
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
        int w = 0, h = 0;
        QVERIFY2(sizeOf(json, w, h), "a regression scene names its size in extra.differential");
        const Scene scene = loadSceneFile(path.toStdString());
        check(QFileInfo(path).completeBaseName(), json, m_runner->compare(scene, w, h), QString());
    }
};

QTEST_GUILESS_MAIN(DifferentialTest)
#include "test_differential.moc"
