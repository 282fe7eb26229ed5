// Tests for app/bench's ScalingScene: the generated scenes are what the scaling sweep and
// the issue describe (N balls, the 70/15/15 % material split, on the floor, inside their
// cells, never overlapping), the same for the same seed, loaded by the scene loader up to
// its limit and refused past it with its message; the committed ball-field scenes are
// exactly what `raytrace --ball-field` writes.
#include "bench/ScalingScene.h"
#include "scene/SceneLoader.h"
#include "support/TestSupport.h"

#include <QFile>
#include <QJsonDocument>
#include <QtTest>

#include <glm/geometric.hpp>

#include <map>

using namespace rt;

namespace {

QJsonObject showcase()
{
    QFile file(test::scenesDir() + QStringLiteral("/default.json"));
    if (!file.open(QIODevice::ReadOnly))
        qFatal("cannot read %s", qPrintable(file.fileName()));
    return QJsonDocument::fromJson(file.readAll()).object();
}

Scene load(const GeneratedScene &generated, const std::string &name = "generated.json")
{
    return parseScene(generated.json(), name, test::scenesDir().toStdString());
}

// The smallest gap between two balls' surfaces (negative where they overlap).
double smallestGap(const Scene &scene)
{
    double gap = std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
        for (std::size_t j = i + 1; j < scene.spheres.size(); ++j) {
            const Sphere &a = scene.spheres[i], &b = scene.spheres[j];
            gap = std::min(gap, glm::length(a.center - b.center) - a.radius - b.radius);
        }
    }
    return gap;
}

// Balls by the role of their material: "phong", "mirror" or "glass".
std::map<std::string, int> roleCounts(const Scene &scene)
{
    std::map<std::string, int> counts;
    for (const Sphere &s : scene.spheres) {
        const Material &m = scene.materials[static_cast<std::size_t>(s.material)];
        counts[m.eta > 0.0 ? "glass" : (m.phongFactor == 0.0 ? "mirror" : "phong")]++;
    }
    return counts;
}

} // namespace

class ScalingSceneTest : public QObject {
    Q_OBJECT

private slots:
    void jitteredGridHasTheIssuesMaterialSplit_data()
    {
        QTest::addColumn<int>("count");
        for (const int n : {8, 64, 100, 256})
            QTest::newRow(qPrintable(QString::number(n))) << n;
    }
    void jitteredGridHasTheIssuesMaterialSplit()
    {
        QFETCH(int, count);
        const Scene scene = load(scalingScene(showcase(), count));
        QCOMPARE(static_cast<int>(scene.spheres.size()), count);
        std::map<std::string, int> counts = roleCounts(scene);
        qInfo("N = %d: %d Phong, %d mirror, %d glass", count, counts["phong"], counts["mirror"], counts["glass"]);
        QCOMPARE(counts["phong"], static_cast<int>(std::lround(0.7 * count)));
        QCOMPARE(counts["mirror"], static_cast<int>(std::lround(0.15 * count)));
        QCOMPARE(counts["phong"] + counts["mirror"] + counts["glass"], count);
        // The showcase's floor, light, sky and depth; none of its own balls or its box.
        QCOMPARE(scene.planes.size(), std::size_t(1));
        QVERIFY(scene.boxes.empty());
        QCOMPARE(scene.lights.size(), std::size_t(1));
        QVERIFY(scene.skybox.has_value());
        QCOMPARE(scene.render.maxDepth, 8);
    }

    void ballsRestOnTheFloorInsideItWithoutOverlapping()
    {
        const Scene scene = load(scalingScene(showcase(), 256));
        for (const Sphere &s : scene.spheres) {
            // Centres are written with four decimals: resting within 1e-4.
            QVERIFY2(std::abs(s.center.y - s.radius) <= 1e-4, qPrintable(QString::number(s.center.y)));
            QVERIFY(std::abs(s.center.x) + s.radius <= 4.5 + 1e-4);
            QVERIFY(std::abs(s.center.z) + s.radius <= 4.5 + 1e-4);
        }
        const double gap = smallestGap(scene);
        qInfo("smallest gap between two of 256 balls: %.4f", gap);
        QVERIFY(gap > 0.0);
    }

    void sameSeedSameSceneOtherSeedOtherScene()
    {
        const QByteArray a = scalingScene(showcase(), 64, 7).json();
        QCOMPARE(scalingScene(showcase(), 64, 7).json(), a);
        QVERIFY(scalingScene(showcase(), 64, 8).json() != a);
    }

    void loaderTakesTheLimitAndRefusesOneMore()
    {
        const int limit = limits::maxSpheres;
        QCOMPARE(static_cast<int>(load(scalingScene(showcase(), limit)).spheres.size()), limit);
        try {
            load(scalingScene(showcase(), limit + 1), "scaling.json");
            QFAIL("a scene over the sphere limit was accepted");
        } catch (const SceneError &e) {
            qInfo("%s", e.what());
            QCOMPARE(QString::fromStdString(e.jsonPath()), QStringLiteral("spheres"));
            QVERIFY(QString::fromStdString(e.what()).startsWith(QStringLiteral("scaling.json: spheres: has ")));
        }
    }

    void sceneBeyondLimitsHasEveryBallOfTheFile()
    {
        const GeneratedScene generated = scalingScene(showcase(), limits::maxSpheres + 44);
        const Scene beyond = sceneBeyondLimits(generated, "beyond.json", test::scenesDir().toStdString());
        QCOMPARE(static_cast<int>(beyond.spheres.size()), limits::maxSpheres + 44);
        // Where the loader takes the file, both give the same balls.
        const GeneratedScene small = scalingScene(showcase(), 40);
        const Scene loaded = load(small);
        const Scene built = sceneBeyondLimits(small, "beyond.json", test::scenesDir().toStdString());
        QCOMPARE(built.spheres.size(), loaded.spheres.size());
        for (std::size_t i = 0; i < loaded.spheres.size(); ++i) {
            QCOMPARE(built.spheres[i].center, loaded.spheres[i].center);
            QCOMPARE(built.spheres[i].radius, loaded.spheres[i].radius);
            QCOMPARE(built.spheres[i].material, loaded.spheres[i].material);
        }
    }

    void ballFieldKeepsClearOfItsLargeBalls()
    {
        const Scene scene = load(ballField(showcase(), 200));
        QCOMPARE(scene.spheres.size(), std::size_t(203));
        const double gap = smallestGap(scene);
        qInfo("smallest gap in the ball field: %.4f", gap);
        QVERIFY(gap > 0.0);
        std::map<std::string, int> counts = roleCounts(scene);
        QCOMPARE(counts["phong"], 140 + 1); // and the large brass ball
    }

    // The committed sample scenes are the generator's output, so a change to it shows.
    void committedBallFieldsAreWhatTheGeneratorWrites_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("smallBalls");
        QTest::newRow("ball_field") << QStringLiteral("ball_field.json") << 3000;
        QTest::newRow("ball_field_small") << QStringLiteral("ball_field_small.json") << 240;
    }
    void committedBallFieldsAreWhatTheGeneratorWrites()
    {
        QFETCH(QString, file);
        QFETCH(int, smallBalls);
        const QString folder = test::scenesDir() + QStringLiteral("/generated");
        QFile committed(folder + QLatin1Char('/') + file);
        QVERIFY2(committed.open(QIODevice::ReadOnly), qPrintable(committed.fileName()));
        GeneratedScene field = ballField(showcase(), smallBalls);
        rebaseTexturePaths(field, test::scenesDir().toStdString(), folder.toStdString());
        const QByteArray json = committed.readAll();
        QVERIFY2(json == field.json(),
            qPrintable(file + QStringLiteral(" differs from raytrace --ball-field ") + QString::number(smallBalls)));
        // Each loads from where it is committed (the texture path is rebased to its
        // folder), within the loader's sphere limit.
        if (smallBalls + 3 <= limits::maxSpheres) {
            const Scene scene = parseScene(json, file.toStdString(), folder.toStdString());
            QCOMPARE(static_cast<int>(scene.spheres.size()), smallBalls + 3);
            QCOMPARE(scene.textures.size(), std::size_t(1));
        }
    }
};

QTEST_GUILESS_MAIN(ScalingSceneTest)
#include "test_scaling_scene.moc"
