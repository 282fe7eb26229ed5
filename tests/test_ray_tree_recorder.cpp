// Tests for app/reference/RayTreeRecorder: the ray tree of one pixel, written down from the
// reference's own queue loop.
//   - The listed contributions add up to the reference's pixel to the bit (double), on every
//     pixel of small images of the sample scenes and of random scenes; and those pixels are
//     the reference image the differential test compares with the GLSL tracer (0.1 a channel,
//     disagreements explained by a hair's perturbation: tests/differential), so the sum is
//     within the differential tolerance of the GLSL pixel wherever the verdict agrees.
//   - Analytic trees worked out by hand: normal incidence into glass (Fresnel 4 % at eta 1.5,
//     the refracted ray straight through), total internal reflection inside glass, a mirror
//     pair's chain cut at max_depth, a shadow ray blocked by a known sphere, and the queue's
//     three reasons to drop a ray.
#include "differential/DifferentialRun.h"
#include "differential/SceneGenerator.h"
#include "reference/PixelTracer.h"
#include "reference/RayTreeRecorder.h"
#include "scene/SceneLoader.h"
#include "support/TestSupport.h"

#include <QtTest>

#include <glm/geometric.hpp>

#include <cmath>
#include <memory>

using namespace rt;
using namespace rt::reference;

namespace {

// Spawned rays start eps(P) = 1e-4 (1 + max |P_i|) off their surface (reference/RayOffset.h):
// a point a tree records is within that of the point worked out by hand.
constexpr double pointTolerance = 1e-3;
// Directions, hit points and Fresnel shares are computed in double from exact inputs.
constexpr double exactTolerance = 1e-9;

// The random scenes: 30 seeds, three to a structure (ten programs to compile), at 24x18.
constexpr int randomSeeds = 30, scenesPerStructure = 3;
constexpr int randomWidth = 24, randomHeight = 18;
// The sample scenes at 32x24: every pixel's tree.
constexpr int sampleWidth = 32, sampleHeight = 24;

Material transport(double eta, double phongFactor = 0.0)
{
    Material m;
    m.phongFactor = phongFactor;
    m.eta = eta;
    return m;
}

int addMaterial(Scene &scene, const Material &material)
{
    scene.materials.push_back(material);
    return static_cast<int>(scene.materials.size()) - 1;
}

// A 1x1 image: its pixel centre looks straight along the camera's forward direction.
Scene cameraScene(const glm::dvec3 &position, const glm::dvec3 &target)
{
    Scene scene;
    scene.fileName = "test";
    scene.camera.position = position;
    scene.camera.target = target;
    scene.skybox = test::paintedSky(8, [](const glm::dvec3 &d) { return 0.5 + 0.5 * d; });
    return scene;
}

// The rows whose parent is row `parent`, in table order.
std::vector<RayRecord> childrenOf(const RayTree &tree, int parent)
{
    std::vector<RayRecord> children;
    for (const RayRecord &ray : tree.rays)
        if (ray.parent == parent)
            children.push_back(ray);
    return children;
}

RayTree onePixelTree(const Scene &scene)
{
    return RayTreeTracer(scene, 1, 1).trace(0, 0);
}

bool near(const glm::dvec3 &a, const glm::dvec3 &b, double tolerance)
{
    return glm::length(a - b) <= tolerance;
}

QString describe(const glm::dvec3 &v)
{
    return QStringLiteral("(%1, %2, %3)").arg(v.x, 0, 'g', 17).arg(v.y, 0, 'g', 17).arg(v.z, 0, 'g', 17);
}

// Every pixel's tree: its sum is the tree's value and the value a PixelTracer without an
// observer gives, to the bit; the reference image holds that value as a float.
void checkSumsEqualTheReference(const QString &name, const Scene &scene, int width, int height, const Image *reference)
{
    const RayTreeTracer trees(scene, width, height);
    const SceneIntersector intersector(scene);
    const CameraRays camera(scene.camera, width, height);
    PixelTracer plain(scene, intersector, camera);
    int rays = 0;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const RayTree tree = trees.trace(x, y);
            const glm::dvec3 expected = plain.pixel(x, y);
            const glm::dvec3 sum = tree.contributionSum();
            rays += static_cast<int>(tree.rays.size());
            if (sum != expected || tree.value != expected)
                QFAIL(qPrintable(QStringLiteral("%1 pixel %2,%3: contributions sum to %4, the tree's value %5, the "
                                                "reference %6")
                                     .arg(name)
                                     .arg(x)
                                     .arg(y)
                                     .arg(describe(sum), describe(tree.value), describe(expected))));
            if (reference && reference->at(x, y) != glm::vec3(sum))
                QFAIL(qPrintable(QStringLiteral("%1 pixel %2,%3: the sum %4 is not the reference image's pixel")
                                     .arg(name)
                                     .arg(x)
                                     .arg(y)
                                     .arg(describe(sum))));
        }
    }
    qInfo("%s: %dx%d pixels, %d rays listed, every sum equal to the reference pixel", qPrintable(name), width, height,
        rays);
}

} // namespace

class RayTreeRecorderTest : public QObject {
    Q_OBJECT
    std::unique_ptr<differential::DifferentialRunner> m_runner;

private slots:
    void initTestCase()
    {
        // No GL is a broken machine, not a reason to skip: the context's creation throws.
        m_runner = std::make_unique<differential::DifferentialRunner>(test::testDataDir() + "/differential");
    }

    void cleanupTestCase() { m_runner.reset(); }

    void sampleSceneContributionsSumToThePixel_data()
    {
        QTest::addColumn<QString>("path");
        const QStringList files
            = QDir(test::scenesDir()).entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
        QVERIFY2(files.size() >= 8, "scenes/ holds the sample scenes");
        for (const QString &file : files)
            QTest::newRow(qPrintable(file)) << test::scenesDir() + QLatin1Char('/') + file;
    }

    void sampleSceneContributionsSumToThePixel()
    {
        QFETCH(QString, path);
        const Scene scene = loadSceneFile(path.toStdString());
        const differential::Verdict verdict = m_runner->compare(scene, sampleWidth, sampleHeight);
        qInfo("GLSL against the reference: %s", qPrintable(verdict.summary()));
        QVERIFY2(verdict.agrees, qPrintable(verdict.summary()));
        checkSumsEqualTheReference(QFileInfo(path).fileName(), scene, sampleWidth, sampleHeight, &verdict.reference);
    }

    void randomSceneContributionsSumToThePixel_data()
    {
        QTest::addColumn<int>("seed");
        for (int seed = 0; seed < randomSeeds; ++seed)
            QTest::newRow(qPrintable(QStringLiteral("seed %1").arg(seed))) << seed;
    }

    void randomSceneContributionsSumToThePixel()
    {
        QFETCH(int, seed);
        differential::GeneratorOptions options;
        options.scenesPerStructure = scenesPerStructure;
        const QJsonObject json = differential::generateScene(static_cast<std::uint64_t>(seed), options);
        const Scene scene = m_runner->load(json, QStringLiteral("seed%1.json").arg(seed));
        const differential::Verdict verdict = m_runner->compare(scene, randomWidth, randomHeight);
        qInfo("GLSL against the reference: %s", qPrintable(verdict.summary()));
        QVERIFY2(verdict.agrees, qPrintable(verdict.summary()));
        checkSumsEqualTheReference(
            QStringLiteral("seed %1").arg(seed), scene, randomWidth, randomHeight, &verdict.reference);
    }

    void normalIncidenceIntoGlassReflectsFourPercent()
    {
        // The unit glass ball at the origin seen from +Z: the ray meets it head on at (0, 0, 1).
        Scene scene = cameraScene({0, 0, 5}, {0, 0, 0});
        scene.spheres.push_back({glm::dvec3(0.0), 1.0, addMaterial(scene, transport(1.5))});
        scene.render.maxDepth = 1;
        const RayTree tree = onePixelTree(scene);
        QCOMPARE(tree.contributionSum(), tree.value);

        // Row 0: the primary ray, entering at (0, 0, 1); kr = ((1 - 1.5) / (1 + 1.5))^2 = 0.04.
        QVERIFY(tree.rays.size() >= 3);
        const RayRecord &primary = tree.rays[0];
        QCOMPARE(primary.kind, RayKind::Primary);
        QVERIFY(primary.entering);
        QCOMPARE(primary.object, 0);
        QVERIFY(near(primary.end, {0, 0, 1}, exactTolerance));
        QVERIFY(std::abs(primary.distance - 4.0) < exactTolerance);
        QVERIFY(primary.split && primary.powerSplit.dielectric && !primary.powerSplit.totalInternalReflection);
        QVERIFY2(std::abs(primary.powerSplit.kr - 0.04) < exactTolerance,
            qPrintable(QString::number(primary.powerSplit.kr, 'g', 17)));

        // The stronger child is queued first, so taken first: the refracted ray, 0.96,
        // straight on through the ball to (0, 0, -1), row 1; then the reflected one, 0.04,
        // straight back to the sky, after the refracted ray's own children.
        const std::vector<RayRecord> children = childrenOf(tree, 0);
        QCOMPARE(static_cast<int>(children.size()), 2);
        const RayRecord &refracted = children[0];
        QCOMPARE(refracted.index, 1);
        QCOMPARE(refracted.kind, RayKind::Refracted);
        QCOMPARE(refracted.depth, 1);
        QVERIFY(std::abs(refracted.power - 0.96) < exactTolerance);
        QVERIFY(near(refracted.direction, {0, 0, -1}, exactTolerance));
        QVERIFY(!refracted.entering);
        QVERIFY(near(refracted.end, {0, 0, -1}, pointTolerance));
        const RayRecord &reflected = children[1];
        QCOMPARE(reflected.kind, RayKind::Reflected);
        QVERIFY(std::abs(reflected.power - 0.04) < exactTolerance);
        QVERIFY(near(reflected.direction, {0, 0, 1}, exactTolerance));
        QVERIFY(reflected.reachedSky());
        QVERIFY(std::isinf(reflected.distance));
        // The sky adds power x sky(direction): 0.04 (0.5 + 0.5 (0, 0, 1)), its texel's colour.
        QVERIFY(near(reflected.contribution, 0.04 * glm::dvec3(0.5, 0.5, 1.0), 0.04 * 0.2));
        // Leaving the ball at depth 1 = max_depth, the refracted ray's children (leaving
        // straight on, 0.96 x 0.96, and back inside, 0.96 x 0.04) are dropped as too deep.
        const std::vector<RayRecord> grandchildren = childrenOf(tree, 1);
        QCOMPARE(static_cast<int>(grandchildren.size()), 2);
        for (const RayRecord &ray : grandchildren)
            QCOMPARE(ray.dropped, RayDrop::TooDeep);
        QVERIFY(std::abs(grandchildren[0].power - 0.96 * 0.96) < exactTolerance);
        QCOMPARE(static_cast<int>(tree.rays.size()), 5);
    }

    void pastTheCriticalAngleIsTotalInternalReflection()
    {
        // The camera inside the unit glass ball at (0.9, 0, 0), looking along -Z: the ray
        // meets the surface from inside with sin(theta) = 0.9 > 1 / 1.5, past the critical angle.
        Scene scene = cameraScene({0.9, 0, 0}, {0.9, 0, -1});
        scene.spheres.push_back({glm::dvec3(0.0), 1.0, addMaterial(scene, transport(1.5))});
        scene.render.maxDepth = 1;
        const RayTree tree = onePixelTree(scene);
        QCOMPARE(tree.contributionSum(), tree.value);

        const RayRecord &primary = tree.rays.at(0);
        QVERIFY(!primary.entering);
        QVERIFY(near(primary.end, {0.9, 0, -std::sqrt(1 - 0.81)}, exactTolerance));
        QVERIFY(primary.split && primary.powerSplit.dielectric && primary.powerSplit.totalInternalReflection);
        QCOMPARE(primary.powerSplit.kr, 1.0);
        // One child only, the reflected ray with all the power, mirrored about the normal.
        int children = 0;
        for (const RayRecord &ray : tree.rays)
            if (ray.parent == 0) {
                ++children;
                QCOMPARE(ray.kind, RayKind::Reflected);
                QCOMPARE(ray.power, 1.0);
                const glm::dvec3 n = glm::normalize(primary.end);
                const glm::dvec3 mirrored = primary.direction - 2.0 * glm::dot(primary.direction, n) * n;
                QVERIFY(near(ray.direction, mirrored, exactTolerance));
            }
        QCOMPARE(children, 1);
    }

    void mirrorPairChainStopsAtMaxDepth()
    {
        // Two mirrors facing each other at z = -1 and z = +1, the camera between them looking
        // at one: the ray bounces straight back and forth, one depth per bounce.
        Scene scene = cameraScene({0, 0, 0}, {0, 0, -1});
        const int mirror = addMaterial(scene, transport(0.0));
        scene.planes.push_back({{-5, -5, -1}, {10, 0, 0}, {0, 10, 0}, mirror});
        scene.planes.push_back({{-5, -5, 1}, {0, 10, 0}, {10, 0, 0}, mirror});
        constexpr int maxDepth = 5;
        scene.render.maxDepth = maxDepth;
        const RayTree tree = onePixelTree(scene);
        QCOMPARE(tree.contributionSum(), tree.value);

        // max_depth + 1 traced rays (depths 0 to 5), each the child of the one before, each
        // meeting the other mirror; then the depth-6 ray is dropped as too deep.
        QCOMPARE(static_cast<int>(tree.rays.size()), maxDepth + 2);
        for (int k = 0; k <= maxDepth; ++k) {
            const RayRecord &ray = tree.rays[static_cast<std::size_t>(k)];
            QCOMPARE(ray.kind, k == 0 ? RayKind::Primary : RayKind::Reflected);
            QCOMPARE(ray.parent, k - 1);
            QCOMPARE(ray.depth, k);
            QCOMPARE(ray.power, 1.0);
            QCOMPARE(ray.object, k % 2);
            QVERIFY(std::abs(ray.end.z - (k % 2 == 0 ? -1.0 : 1.0)) < pointTolerance);
            QVERIFY(ray.split && !ray.powerSplit.dielectric);
        }
        const RayRecord &last = tree.rays.back();
        QCOMPARE(last.dropped, RayDrop::TooDeep);
        QCOMPARE(last.depth, maxDepth + 1);
        QCOMPARE(last.parent, maxDepth);
        QCOMPARE(tree.value, glm::dvec3(0.0)); // mirrors add nothing of their own, no sky is seen
    }

    void blockedShadowRayEndsAtTheBlocker()
    {
        // A chalk floor y = 0 seen at the origin, a point light at (0, 5, 0) and a ball of
        // radius 0.5 at (0, 2.5, 0) between them: the shadow ray is blocked at (0, 2, 0).
        Scene scene = cameraScene({0, 1, 5}, {0, 0, 0});
        Material chalk;
        chalk.phongFactor = 1.0;
        chalk.ambient = {0.2, 0.2, 0.2};
        chalk.diffuse = {0.8, 0.8, 0.8};
        const int floor = addMaterial(scene, chalk);
        scene.planes.push_back({{-10, 0, 10}, {20, 0, 0}, {0, 0, -20}, floor});
        scene.spheres.push_back({{0, 2.5, 0}, 0.5, floor});
        Light light;
        light.position = {0, 5, 0};
        scene.lights.push_back(light);
        scene.ambient = {1, 1, 1};
        const RayTree tree = onePixelTree(scene);
        QCOMPARE(tree.contributionSum(), tree.value);

        QCOMPARE(static_cast<int>(tree.rays.size()), 2);
        const RayRecord &primary = tree.rays[0];
        QCOMPARE(primary.object, 1); // spheres first, then planes
        QVERIFY(near(primary.end, {0, 0, 0}, exactTolerance));
        QVERIFY(!primary.split); // phong_factor 1: nothing spawned
        const RayRecord &shadow = tree.rays[1];
        QCOMPARE(shadow.kind, RayKind::Shadow);
        QCOMPARE(shadow.parent, 0);
        QCOMPARE(shadow.light, 0);
        QVERIFY(shadow.blocked);
        QCOMPARE(shadow.object, 0);
        QVERIFY2(near(shadow.end, {0, 2, 0}, pointTolerance), qPrintable(describe(shadow.end)));
        // In shadow: the ambient term only, ambient (.) scene ambient.
        QVERIFY(near(primary.contribution, {0.2, 0.2, 0.2}, exactTolerance));
    }

    void droppedRaysSayWhy()
    {
        // The glass ball of normalIncidence...: with a queue of one entry the reflected ray
        // (the weaker, queued second) finds no room.
        Scene glass = cameraScene({0, 0, 5}, {0, 0, 0});
        glass.spheres.push_back({glm::dvec3(0.0), 1.0, addMaterial(glass, transport(1.5))});
        glass.render.maxDepth = 1;
        glass.render.queueSize = 1;
        const RayTree full = onePixelTree(glass);
        const std::vector<RayRecord> children = childrenOf(full, 0);
        QCOMPARE(static_cast<int>(children.size()), 2);
        // Dropped at once, so listed before the refracted ray is taken from the queue.
        QCOMPARE(children[0].kind, RayKind::Reflected);
        QCOMPARE(children[0].dropped, RayDrop::QueueFull);
        QCOMPARE(children[1].kind, RayKind::Refracted);
        QVERIFY(children[1].traced());
        QCOMPARE(full.contributionSum(), full.value);

        // A half-Phong mirror pair halves the power at each bounce: 1, 0.5, 0.25, 0.125,
        // 0.0625 < min_power 0.1, dropped as too weak after three bounces.
        Scene pair = cameraScene({0, 0, 0}, {0, 0, -1});
        const int mirror = addMaterial(pair, transport(0.0, 0.5));
        pair.planes.push_back({{-5, -5, -1}, {10, 0, 0}, {0, 10, 0}, mirror});
        pair.planes.push_back({{-5, -5, 1}, {0, 10, 0}, {10, 0, 0}, mirror});
        pair.render.minPower = 0.1;
        const RayTree weak = onePixelTree(pair);
        QCOMPARE(static_cast<int>(weak.rays.size()), 5);
        QCOMPARE(weak.rays[3].power, 0.125);
        QCOMPARE(weak.rays[4].dropped, RayDrop::TooWeak);
        QCOMPARE(weak.rays[4].power, 0.0625);
        QCOMPARE(weak.droppedCount(), 1);
        QCOMPARE(weak.contributionSum(), weak.value);
    }
};

QTEST_GUILESS_MAIN(RayTreeRecorderTest)
#include "test_ray_tree_recorder.moc"
