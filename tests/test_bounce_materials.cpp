// Tests for bounce_demo/Materials: the five materials are the design document's tables
// §3.2 (1), (2), number for number (the numbers below are typed from the document),
// and the ray-traced ball of scenes/bouncing_ball.json has them as its key materials.
#include "Materials.h"
#include "scene/SceneLoader.h"
#include "support/TestSupport.h"

#include <QtTest>

using namespace rt;
using namespace rt::bounce;

namespace {

const float documentAmb[5][4] = {{0.250000f, 0.250000f, 0.250000f, 1.0f}, {0.329412f, 0.223529f, 0.027451f, 1.0f},
    {0.212500f, 0.127500f, 0.054000f, 1.0f}, {0.053750f, 0.050000f, 0.066250f, 1.0f}, {0.0f, 1.0f, 1.0f, 1.0f}};
const float documentDiff[5][4] = {{0.400000f, 0.400000f, 0.400000f, 1.0f}, {0.780392f, 0.568627f, 0.113725f, 1.0f},
    {0.714000f, 0.428400f, 0.181440f, 1.0f}, {0.182759f, 0.170000f, 0.225250f, 1.0f}, {1.0f, 0.0f, 1.0f, 0.6f}};
const float documentSpec[5][4] = {{0.774597f, 0.774597f, 0.774597f, 1.0f}, {0.992157f, 0.941176f, 0.807843f, 1.0f},
    {0.393548f, 0.271906f, 0.166721f, 1.0f}, {0.332741f, 0.328634f, 0.346435f, 1.0f}, {1.0f, 1.0f, 0.0f, 1.0f}};
const float documentShinn[5] = {76.800003f, 27.8974f, 55.6f, 38.4f, 100.0f};

} // namespace

class MaterialsTest : public QObject {
    Q_OBJECT
private slots:
    void tablesAreTheDocumentsNumbers_data()
    {
        QTest::addColumn<int>("k");
        for (int k = 0; k < 5; ++k)
            QTest::newRow(materialNames[k]) << k;
    }
    void tablesAreTheDocumentsNumbers()
    {
        QFETCH(int, k);
        for (int c = 0; c < 4; ++c) {
            QCOMPARE(m_amb[k][c], documentAmb[k][c]);
            QCOMPARE(m_diff[k][c], documentDiff[k][c]);
            QCOMPARE(m_spec[k][c], documentSpec[k][c]);
        }
        QCOMPARE(m_shinn[k][0], documentShinn[k]);
    }

    void fiveMaterialsInTheDocumentsOrder()
    {
        QCOMPARE(materialCount, 5);
        QCOMPARE(QString::fromLatin1(materialNames[0]), QStringLiteral("chrome"));
        QCOMPARE(QString::fromLatin1(materialNames[1]), QStringLiteral("brass"));
        QCOMPARE(QString::fromLatin1(materialNames[2]), QStringLiteral("bronze"));
        QCOMPARE(QString::fromLatin1(materialNames[3]), QStringLiteral("obsidian"));
    }

    void rayTracedBallHasTheTablesAsItsKeyMaterials()
    {
        // scenes/bouncing_ball.json is bounce_demo's ball in the ray tracer: its keys 1 to 5
        // must give the ball these tables' rows, in this order (the scene format has no
        // alpha: the fifth diffuse's 0.6 is bounce_demo's translucency, not a colour).
        const Scene scene
            = loadSceneFile((rt::test::scenesDir() + QStringLiteral("/bouncing_ball.json")).toStdString());
        QCOMPARE(scene.keyMaterials.size(), std::size_t(1));
        const KeyMaterials &keys = scene.keyMaterials.front();
        QCOMPARE(keys.materials.size(), std::size_t(materialCount));
        QCOMPARE(scene.spheres[static_cast<std::size_t>(keys.sphere)].material, keys.materials.front());
        for (int k = 0; k < materialCount; ++k) {
            const Material &m = scene.materials[static_cast<std::size_t>(keys.materials[static_cast<std::size_t>(k)])];
            for (int c = 0; c < 3; ++c) {
                QCOMPARE(static_cast<float>(m.ambient[c]), m_amb[k][c]);
                QCOMPARE(static_cast<float>(m.diffuse[c]), m_diff[k][c]);
                QCOMPARE(static_cast<float>(m.specular[c]), m_spec[k][c]);
            }
            QCOMPARE(static_cast<float>(m.shininess), m_shinn[k][0]);
            QCOMPARE(m.phongFactor, 1.0); // the tables are the whole of the local term
        }
        QCOMPARE(scene.motions.size(), std::size_t(1));
        QCOMPARE(scene.motions.front().sphere, keys.sphere);
    }

    void shininessIsWithinWhatOpenGlAccepts()
    {
        // glMaterial refuses GL_SHININESS outside [0, 128] with GL_INVALID_VALUE.
        for (int k = 0; k < materialCount; ++k)
            QVERIFY(m_shinn[k][0] >= 0.0f && m_shinn[k][0] <= 128.0f);
    }
};

QTEST_GUILESS_MAIN(MaterialsTest)
#include "test_bounce_materials.moc"
