// Scene-level invariants of the hard cases, rendered by both tracers: the GLSL tracer
// (rt::RayRenderer on EGL, single precision) and the CPU reference (double precision).
// Each invariant compares a tracer with itself, so it holds whatever the two disagree on:
//   - objects of index 1 and phong_factor 0 are invisible: the image is the sky alone;
//   - a scene translated by (1000, 0, -1000) renders as untranslated;
//   - a mirror-symmetric scene renders mirror-symmetric;
//   - no shadow acne on a ground sphere of radius 1e4 or on planes seen at grazing angles:
//     with nothing occluding the lights, the image equals its "phong" shading (the local
//     term with no shadow test); no self-hit in a mirror seen edge-on;
//   - concentric spheres a hair apart do not leak: clear shells around balls are invisible;
//   - no NaN or Inf in any image of any scene here; and in the reference, the powers
//     every hit spawns add up to what arrived (ReferenceStats::maxEnergyError).
// Scenes are tests/data/invariants/*.json; the skies (and a texture) are made here, so that
// their symmetry is exact. docs/numerical-stability.md lists the techniques each one tests.
// Images of a failed comparison go to build/test-output/test_scene_invariants/.
#include "context/HeadlessContext.h"
#include "gl/RayRenderer.h"
#include "image/ImageCompare.h"
#include "reference/ReferenceTracer.h"
#include "scene/SceneLoader.h"
#include "support/TestSupport.h"

#include <QtTest>

#include <glm/geometric.hpp>

#include <functional>
#include <memory>

using namespace rt;

namespace {

constexpr int width = 96, height = 72;

// Energy: the spawned powers of every mirror and dielectric hit add up to q to rounding.
constexpr double maxEnergyError = 1e-12;

QString invariantScene(const char *name)
{
    return test::testDataDir() + QStringLiteral("/invariants/") + QLatin1String(name) + QStringLiteral(".json");
}

// No two directions far apart look alike: a wrong ray direction shows.
CubeMap directionalSky()
{
    return test::paintedSky(32, [](const glm::dvec3 &d) { return 0.5 + 0.5 * d; });
}

// Symmetric under x -> -x, and still telling up from down and front from back.
CubeMap mirrorSymmetricSky()
{
    return test::paintedSky(
        32, [](const glm::dvec3 &d) { return glm::dvec3(0.3 + 0.6 * d.x * d.x, 0.5 + 0.45 * d.y, 0.5 + 0.45 * d.z); });
}

Scene loadInvariantScene(const char *name)
{
    Scene scene = loadSceneFile(invariantScene(name).toStdString());
    scene.skybox = directionalSky();
    return scene;
}

// Every position of the scene moved by shift; directions and sizes stay.
Scene translated(Scene scene, const glm::dvec3 &shift)
{
    scene.camera.position += shift;
    scene.camera.target += shift;
    for (Light &light : scene.lights)
        light.position += shift;
    for (Sphere &sphere : scene.spheres)
        sphere.center += shift;
    for (Plane &plane : scene.planes)
        plane.point += shift;
    for (Box &box : scene.boxes) {
        box.min += shift;
        box.max += shift;
    }
    return scene;
}

Image mirroredLeftRight(const Image &image)
{
    Image out(image.width, image.height);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            out.set(image.width - 1 - x, y, image.at(x, y));
    return out;
}

// The scene without the objects of index 1 and phong_factor 0 (what must be invisible).
Scene withoutClearObjects(Scene scene)
{
    const auto clear = [&](int material) {
        const Material &m = scene.materials[static_cast<std::size_t>(material)];
        return m.phongFactor == 0.0 && m.eta == 1.0;
    };
    const auto erase = [&](auto &objects) {
        objects.erase(std::remove_if(objects.begin(), objects.end(), [&](const auto &o) { return clear(o.material); }),
            objects.end());
    };
    erase(scene.spheres);
    erase(scene.planes);
    erase(scene.boxes);
    return scene;
}

// What an invariant allows: every channel within `tolerance`, except at most `fraction`
// of the pixels (silhouettes, where a float and a double hit can fall either side of an
// edge, and a pixel's value jumps).
struct Allowance {
    double tolerance;
    double fraction;
};

} // namespace

class SceneInvariantsTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;
    std::unique_ptr<RayRenderer> m_renderer;

    // The two tracers; every image of the test comes through here and is checked finite.
    Image renderGlsl(const Scene &scene, const QString &name)
    {
        m_renderer->setScene(scene);
        Image image = m_renderer->renderImage(width, height);
        const long long nonFinite = countNonFinite(image);
        if (nonFinite != 0)
            test::saveFailedComparison(name + QStringLiteral("-glsl-nonfinite"), image, image);
        [&] { QVERIFY2(nonFinite == 0, qPrintable(name + QStringLiteral(": NaN or Inf in the GLSL image"))); }();
        return image;
    }

    Image renderCpu(const Scene &scene, const QString &name)
    {
        ReferenceStats stats;
        Image image = renderReference(scene, width, height, 0, &stats);
        [&] {
            QVERIFY2(countNonFinite(image) == 0, qPrintable(name + QStringLiteral(": NaN or Inf in the reference")));
            QVERIFY2(stats.maxEnergyError <= maxEnergyError,
                qPrintable(name + QStringLiteral(": energy error %1").arg(stats.maxEnergyError)));
        }();
        return image;
    }

    // Compares an image with what the invariant says it must equal, prints by how much,
    // and saves the images when it does not hold.
    void checkEqual(const QString &name, const Image &actual, const Image &expected, Allowance allowed)
    {
        const ImageDifference d = compareImages(actual, expected, allowed.tolerance);
        qInfo("%-44s %s", qPrintable(name), d.summary().c_str());
        if (d.fractionOver > allowed.fraction || d.nonFinite != 0) {
            const QString folder = test::saveFailedComparison(name, actual, expected);
            QFAIL(qPrintable(QStringLiteral("%1: %2 (allowed: %3 of pixels over %4); images in %5")
                                 .arg(name, QString::fromStdString(d.summary()))
                                 .arg(allowed.fraction)
                                 .arg(allowed.tolerance)
                                 .arg(folder)));
        }
    }

    // Runs an invariant on both tracers: render(tracer) must equal expect(tracer).
    using Render = std::function<Image(const Scene &, const QString &)>;
    void checkBothTracers(const QString &name, const std::function<void(const Render &, const QString &)> &invariant)
    {
        invariant(
            [this](const Scene &s, const QString &n) { return renderGlsl(s, n); }, name + QStringLiteral("-glsl"));
        if (QTest::currentTestFailed())
            return;
        invariant(
            [this](const Scene &s, const QString &n) { return renderCpu(s, n); }, name + QStringLiteral("-reference"));
    }

private slots:
    void initTestCase()
    {
        // No GL is a broken machine, not a reason to skip: createHeadlessContext throws.
        m_context = createHeadlessContext(Backend::Egl, GlProfile::Core);
        m_renderer = std::make_unique<RayRenderer>(m_context->resolver());
        qInfo("GL: %s, %s; %d x %d images", m_renderer->glRenderer().c_str(), m_renderer->glVersion().c_str(), width,
            height);
    }

    void cleanupTestCase()
    {
        m_renderer.reset(); // GL objects go while the context is current
        m_context.reset();
    }

    void clearObjectsAreInvisible()
    {
        // Index 1 refracts nothing and reflects nothing (kr = 0, t = v, exactly: the
        // refraction's eta >= 1 form), at every angle down to the silhouettes' grazing rays;
        // the offsets move each ray's start, never its direction, so the sky is the same.
        const Scene scene = loadInvariantScene("invisible");
        const Scene sky = withoutClearObjects(scene);
        QVERIFY(sky.spheres.empty() && sky.planes.empty() && sky.boxes.empty());
        checkBothTracers(QStringLiteral("invisible"), [&](const Render &render, const QString &name) {
            checkEqual(name, render(scene, name), render(sky, name + QStringLiteral("-sky")), {1e-5, 0.0});
        });
    }

    void translatedSceneRendersAsUntranslated()
    {
        // The GPU works camera-relative (positions shifted in double before they become
        // floats) and the offsets scale with camera-relative size: moving everything by
        // (1000, 0, -1000), where floats have steps of 6e-5, changes nothing.
        Scene scene = loadInvariantScene("showcase");
        const Scene moved = translated(scene, {1000.0, 0.0, -1000.0});
        checkBothTracers(QStringLiteral("translated"), [&](const Render &render, const QString &name) {
            checkEqual(name, render(moved, name), render(scene, name + QStringLiteral("-untranslated")), {1e-4, 0.0});
        });
    }

    void mirrorSymmetricSceneRendersMirrorSymmetric()
    {
        // Everything symmetric under x -> -x, the sky and the floor's texture too; the
        // camera on the plane of symmetry, so pixel column i and W - 1 - i see mirror images.
        Scene scene = loadSceneFile(invariantScene("symmetric").toStdString());
        scene.skybox = mirrorSymmetricSky();
        // A checker symmetric in u (columns 0..7 mirror 15..8), with a gradient in v.
        Image checker(16, 16);
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x) {
                const int column = x < 8 ? x : 15 - x;
                const float shade = (column / 2 + y / 2) % 2 ? 0.9f : 0.3f;
                checker.set(x, y, {shade, shade * (0.5f + y / 32.0f), 0.4f});
            }
        scene.textures = {checker};
        for (Material &m : scene.materials)
            if (m.phongFactor == 1.0)
                m.texture = 0;
        checkBothTracers(QStringLiteral("symmetric"), [&](const Render &render, const QString &name) {
            const Image image = render(scene, name);
            // Silhouettes and shadow edges may round differently on the two sides: a pixel's
            // ray there is the mirror image of the other's to rounding, not exactly.
            checkEqual(name, mirroredLeftRight(image), image, {1e-3, 0.005});
        });
    }

    void noAcneOnAGroundSphereOfRadius1e4()
    {
        // Nothing occludes the lights, so shadow rays must all get through: the image with
        // shadow tests equals the one without ("phong" shading). A shadow ray that started
        // inside the ground (the hit point's rounding beyond the offset) would be blocked
        // by the ground itself: acne. Here float resolves points near the ground's surface
        // only to ~1e-3 (its centre is 1e4 away), more than 1e-4 (1 + |P|) for points near the
        // camera: the sphere's least offset eps_S = 2^-20 R (~0.0095) is what keeps them clear.
        const Scene scene = loadInvariantScene("ground_sphere");
        Scene unshadowed = scene;
        unshadowed.render.shading = Shading::Phong;
        checkBothTracers(QStringLiteral("ground_sphere_acne"), [&](const Render &render, const QString &name) {
            checkEqual(
                name, render(scene, name), render(unshadowed, name + QStringLiteral("-unshadowed")), {1e-5, 0.0});
        });
    }

    void noAcneOnPlanesAtGrazingAngles()
    {
        // The floor alone, seen and lit at grazing angles: shadow tests must change nothing.
        Scene floor = loadInvariantScene("grazing_planes");
        floor.planes.resize(1);
        Scene unshadowed = floor;
        unshadowed.render.shading = Shading::Phong;
        checkBothTracers(QStringLiteral("grazing_floor_acne"), [&](const Render &render, const QString &name) {
            checkEqual(
                name, render(floor, name), render(unshadowed, name + QStringLiteral("-unshadowed")), {1e-5, 0.0});
        });
    }

    void mirrorSeenEdgeOnShowsNoSelfHit()
    {
        // The mirror wall beside the floor, seen edge-on: a reflected ray that re-hit the
        // mirror it left would reflect again, a wrong colour. The tracers agree with each
        // other; only where a float and a double ray straddle the mirror's edge, or the
        // floor's far edge near the horizon, may a pixel differ.
        const Scene scene = loadInvariantScene("grazing_planes");
        const Image glsl = renderGlsl(scene, QStringLiteral("grazing_mirror-glsl"));
        const Image cpu = renderCpu(scene, QStringLiteral("grazing_mirror-reference"));
        checkEqual(QStringLiteral("grazing_mirror-glsl-vs-reference"), glsl, cpu, {0.02, 0.001});
    }

    void concentricSpheresAHairApartDoNotLeak()
    {
        // Clear shells 2e-3 outside a chalk, a mirror and a glass ball: invisible, so the image
        // equals the balls alone. The rays entering a shell start 6e-4 inside it and must
        // then meet the ball, not jump the gap; those leaving the ball must cross the shell.
        const Scene scene = loadInvariantScene("concentric_spheres");
        const Scene balls = withoutClearObjects(scene);
        QCOMPARE(balls.spheres.size(), std::size_t(3));
        // What is not a leak: a clear surface moves a ray's line by up to eps(P) (the normal
        // offset), and bends nothing, so a glass ball's image shifts by ~1e-3 and a ray within
        // eps(P) of a ball's silhouette may meet or miss it: ~1% of a pixel along each
        // outline, a few pixels in all. A leak changes whole regions.
        checkBothTracers(QStringLiteral("concentric"), [&](const Render &render, const QString &name) {
            checkEqual(name, render(scene, name), render(balls, name + QStringLiteral("-balls-alone")), {0.05, 0.002});
        });
    }

    void noNanOrInfInAnyScene_data()
    {
        QTest::addColumn<QString>("path");
        const QString folder = test::testDataDir() + QStringLiteral("/invariants");
        const QStringList files = QDir(folder).entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
        QVERIFY(files.size() >= 7);
        for (const QString &file : files)
            QTest::newRow(qPrintable(file)) << folder + QLatin1Char('/') + file;
    }

    void noNanOrInfInAnyScene()
    {
        // Every scene here through both tracers (renderGlsl and renderCpu check every image
        // finite and the reference's energy), and the two tracers agreeing as closely as the
        // sample scenes do (test_sample_scenes): PSNR >= 30 dB, at most 2% of pixels off by
        // more than 0.1 (the awkward scene's extreme indices make float and double part
        // ways at more edges than a sample scene has).
        QFETCH(QString, path);
        Scene scene = loadSceneFile(path.toStdString());
        scene.skybox = directionalSky();
        const QString name = QFileInfo(path).completeBaseName();
        const Image glsl = renderGlsl(scene, name + QStringLiteral("-glsl"));
        const Image cpu = renderCpu(scene, name + QStringLiteral("-reference"));
        const ImageDifference d = compareImages(glsl, cpu, 0.1);
        qInfo("%-44s %s", qPrintable(name + QStringLiteral("-glsl-vs-reference")), d.summary().c_str());
        if (d.psnr < 30.0 || d.fractionOver > 0.02) {
            const QString folder = test::saveFailedComparison(name + QStringLiteral("-glsl-vs-reference"), glsl, cpu);
            QFAIL(qPrintable(name + QStringLiteral(": ") + QString::fromStdString(d.summary())
                + QStringLiteral("; images in ") + folder));
        }
    }

    void cameraOnASurfaceStaysFinite_data()
    {
        QTest::addColumn<int>("where");
        QTest::newRow("on a sphere, looking in") << 0;
        QTest::newRow("on a sphere, looking along it") << 1;
        QTest::newRow("on a plane, looking along it") << 2;
        QTest::newRow("on a box's edge") << 3;
    }

    void cameraOnASurfaceStaysFinite()
    {
        // The camera exactly on a surface: primary rays start at c = 0 or at u, v on an
        // edge, where the roots and the edge rule meet their limits.
        QFETCH(int, where);
        Scene scene = loadInvariantScene("showcase");
        const glm::dvec3 positions[] = {{0, 1.2, 0}, {0, 1.2, 0}, {0, 0, 3}, {0.9, 0.82, -0.4}};
        const glm::dvec3 targets[] = {{0.4, 0.6, 0.3}, {2, 1.2, -0.3}, {0, 0, -3}, {0, 0.4, 0}};
        scene.camera.position = positions[where];
        scene.camera.target = targets[where];
        const QString name = QStringLiteral("camera_on_surface_%1").arg(where);
        renderGlsl(scene, name + QStringLiteral("-glsl"));
        renderCpu(scene, name + QStringLiteral("-reference"));
    }
};

QTEST_GUILESS_MAIN(SceneInvariantsTest)
#include "test_scene_invariants.moc"
