// Tests for app/skybox: the bundled skyboxes load as complete cube maps, the scene
// format's folder-or-bundled-name rule, and refusals that name the bad face.
#include "image/ImageFile.h"
#include "skybox/SkyboxLoader.h"
#include "support/TestSupport.h"

#include <QDir>
#include <QtTest>

#include <algorithm>
#include <chrono>

using namespace rt;

namespace {

constexpr int maxSide = 4096;

QString fixturesDir()
{
    return test::testDataDir() + QStringLiteral("/skybox_fixtures");
}

double meanValue(const Image &image)
{
    double sum = 0.0;
    for (float v : image.pixels)
        sum += v;
    return sum / double(image.pixels.size());
}

// The message loadCubeMap refuses `folder` with; empty if it loads.
QString refusal(const QString &folder)
{
    try {
        loadCubeMap(folder.toStdString(), maxSide);
    } catch (const ImageError &e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

} // namespace

class SkyboxLoaderTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        // The project's own skyboxes/, whatever the environment running the tests says.
        qunsetenv("RAYTRACE_SKYBOX_DIR");
    }

    void bundledSkyboxesAreListed()
    {
        const std::vector<std::string> names = bundledSkyboxNames();
        for (const char *name : {"lake", "orientation", "sunset"})
            QVERIFY2(std::find(names.begin(), names.end(), name) != names.end(), name);
    }

    void everyBundledSkyboxLoadsAsSixSquareFacesOf512()
    {
        for (const std::string &name : bundledSkyboxNames()) {
            const std::optional<std::string> folder = findSkyboxFolder(name, test::scenesDir().toStdString());
            QVERIFY2(folder, name.c_str());
            const CubeMap cube = loadCubeMap(*folder, maxSide);
            QCOMPARE(cube.size(), 512);
            for (std::size_t i = 0; i < cube.faces.size(); ++i) {
                const Image &face = cube.faces[i];
                QCOMPARE(face.width, 512);
                QCOMPARE(face.height, 512);
                const double mean = meanValue(face);
                qInfo("%s/%s mean %.3f", name.c_str(), cubeMapFaceNames[i], mean);
                QVERIFY2(
                    mean > 0.05, qPrintable(QStringLiteral("%1/%2 is black").arg(name.c_str(), cubeMapFaceNames[i])));
            }
        }
    }

    void lakeIsBmpBacked()
    {
        // The course document's skybox format: every face of the default skybox is a BMP.
        const QDir lake(QString::fromStdString(bundledSkyboxRoot()) + QStringLiteral("/lake"));
        for (const char *face : cubeMapFaceNames) {
            const QStringList files = lake.entryList({QString::fromLatin1(face) + QStringLiteral(".*")}, QDir::Files);
            QCOMPARE(files, QStringList {QString::fromLatin1(face) + QStringLiteral(".bmp")});
        }
    }

    void folderBesideTheSceneWinsOverABundledName()
    {
        // fixtures/lake/ holds six faces of (0.2, 0.4, 0.6): a scene in fixtures/ naming
        // "lake" gets those, not the bundled lake.
        const std::optional<std::string> folder = findSkyboxFolder("lake", fixturesDir().toStdString());
        QVERIFY(folder);
        QCOMPARE(QDir(QString::fromStdString(*folder)).canonicalPath(),
            QDir(fixturesDir() + QStringLiteral("/lake")).canonicalPath());
        const CubeMap cube = loadCubeMap(*folder, maxSide);
        QCOMPARE(cube.size(), 4);
        QVERIFY(std::abs(cube.faces[0].at(0, 0).b - 153.0f / 255.0f) < 1e-6f);
    }

    void bundledNameIsUsedWhereNoFolderIsBesideTheScene()
    {
        const std::optional<std::string> folder = findSkyboxFolder("sunset", fixturesDir().toStdString());
        QVERIFY(folder);
        QCOMPARE(QDir(QString::fromStdString(*folder)).canonicalPath(),
            QDir(QString::fromStdString(bundledSkyboxRoot()) + QStringLiteral("/sunset")).canonicalPath());
    }

    void unknownNameFindsNothing() { QVERIFY(!findSkyboxFolder("no_such_skybox", fixturesDir().toStdString())); }

    void missingFaceIsRefusedNamingTheFace()
    {
        const QString message = refusal(fixturesDir() + QStringLiteral("/missing_face"));
        qInfo("%s", qPrintable(message));
        QVERIFY2(message.contains(QStringLiteral("nz")), qPrintable(message));
    }

    void nonSquareFaceIsRefusedNamingTheFace()
    {
        const QString message = refusal(fixturesDir() + QStringLiteral("/non_square"));
        qInfo("%s", qPrintable(message));
        QVERIFY2(message.contains(QStringLiteral("/py.png")) && message.contains(QStringLiteral("not square")),
            qPrintable(message));
    }

    void mismatchedSizesAreRefusedNamingTheFace()
    {
        const QString message = refusal(fixturesDir() + QStringLiteral("/mismatched_sizes"));
        qInfo("%s", qPrintable(message));
        QVERIFY2(message.contains(QStringLiteral("/pz.png")), qPrintable(message));
    }

    // bounce_demo's SkyBox and the ray tracer load faces through loadCubeMap alike: a
    // face that is the 368-byte PNG whose text chunk claims 1.7 GB is refused by name.
    void damagedFaceIsRefusedBeforeDecoding()
    {
        const QString message = refusal(test::testDataDir() + QStringLiteral("/bad_scenes/skybox_damaged_face"));
        qInfo("%s", qPrintable(message));
        QVERIFY(message.contains(QStringLiteral("skybox_damaged_face/")));
        QVERIFY(message.contains(QStringLiteral("damaged PNG")));
    }

    // Six faces of a cube map share one budget: six faces over it are refused at the
    // face that crosses it, before that face is decoded.
    void facesOverTheirSharedBudgetAreRefused()
    {
        const QString folder = test::sourceDir() + QStringLiteral("/skyboxes/lake");
        ImageBudget budget({4096, 5 * 512 * 512, 1 << 30, std::chrono::milliseconds(10000)});
        try {
            loadCubeMap(folder.toStdString(), budget);
            QFAIL("six 512-pixel faces loaded under a budget of five");
        } catch (const ImageError &e) {
            qInfo("%s", e.what());
            QVERIFY(QString::fromUtf8(e.what()).contains(QStringLiteral("over the budget of 1310720 texels")));
        }
    }
};

QTEST_GUILESS_MAIN(SkyboxLoaderTest)
#include "test_skybox_loader.moc"
