// Tests for app/gl: the GLSL tracer through the one renderer, against analytic values.
// (The comparison with the CPU reference, scene by scene, is test_sample_scenes.)
#include "context/HeadlessContext.h"
#include "gl/RayRenderer.h"
#include "gl/SceneBuffers.h"
#include "glcore/Framebuffer.h"
#include "glcore/GlFunctions.h"
#include "image/ImageCompare.h"
#include "reference/CameraRays.h"
#include "reference/ReferenceTracer.h"
#include "scene/SceneLoader.h"
#include "support/TestMeshes.h"
#include "support/TestSupport.h"

#include <QtTest>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <memory>
#include <optional>
#include <random>

using namespace rt;

namespace {

// Six faces of one flat colour each, so a lookup's face is known by its colour.
CubeMap flatCubeMap(int size)
{
    const glm::vec3 colors[6] = {{1, 0, 0}, {0, 1, 1}, {0, 1, 0}, {1, 0, 1}, {0, 0, 1}, {1, 1, 0}};
    CubeMap cube;
    for (int f = 0; f < 6; ++f) {
        cube.faces[f] = Image(size, size);
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x)
                cube.faces[f].set(x, y, colors[f]);
    }
    return cube;
}

// A square plane in z = 0 facing +Z, lit and seen head-on from (0, 0, 3).
Scene litPlaneScene()
{
    Scene scene;
    scene.camera.position = {0, 0, 3};
    scene.camera.target = {0, 0, 0};
    scene.camera.fovYDegrees = 40;
    scene.ambient = {0.5, 0.5, 0.5};
    Material m;
    m.phongFactor = 1.0;
    m.ambient = {0.2, 0.1, 0.0};
    m.diffuse = {0.3, 0.4, 0.5};
    m.specular = {0.25, 0.25, 0.25};
    m.shininess = 8;
    scene.materials = {m};
    scene.planes = {{{-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, 0}};
    scene.lights = {{{0, 0, 3}, {1, 1, 1}, 0.0, 1}};
    return scene;
}

// A crowd of small spheres and boxes of Phong, mirror and glass materials over a floor
// of planes, one light: the hierarchy's cases (fixed seed).
Scene crowdedScene(unsigned seed, int spheres, int boxes, int planes)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Scene scene;
    scene.camera.position = {0, 3, 9};
    scene.camera.target = {0, 0.5, 0};
    scene.camera.fovYDegrees = 45;
    scene.ambient = {0.3, 0.3, 0.3};
    Material red;
    red.phongFactor = 1.0;
    red.ambient = {0.2, 0.02, 0.02};
    red.diffuse = {0.8, 0.1, 0.1};
    red.specular = {0.5, 0.5, 0.5};
    red.shininess = 32;
    Material mirror;
    mirror.phongFactor = 0.0;
    Material glass;
    glass.phongFactor = 0.0;
    glass.eta = 1.5;
    Material floor = red;
    floor.diffuse = {0.5, 0.5, 0.45};
    scene.materials = {red, mirror, glass, floor};
    const auto material = [&] {
        const double m = unit(random);
        return m < 0.7 ? 0 : (m < 0.85 ? 1 : 2);
    };
    for (int i = 0; i < spheres; ++i) {
        const double r = 0.05 + 0.25 * unit(random);
        scene.spheres.push_back({{8 * unit(random) - 4, r + 2 * unit(random), 8 * unit(random) - 6}, r, material()});
    }
    for (int i = 0; i < boxes; ++i) {
        const glm::dvec3 lo(8 * unit(random) - 4, 2 * unit(random), 8 * unit(random) - 6);
        scene.boxes.push_back({lo, lo + glm::dvec3(0.1 + 0.3 * unit(random)), material()});
    }
    for (int i = 0; i < planes; ++i) // floor tiles, side by side
        scene.planes.push_back({{-5.0 + 10.0 * i / planes, 0, 4}, {10.0 / planes, 0, 0}, {0, 0, -12}, 3});
    scene.lights = {{{3, 8, 4}, {1, 1, 1}, 0.0, 1}};
    scene.render.maxDepth = 6;
    return scene;
}

// featuresFor(scene) with the kinds of object put into the hierarchy or the loops.
ShaderFeatures withHierarchy(const Scene &scene, bool spheres, bool planes, bool boxes)
{
    ShaderFeatures f = featuresFor(scene);
    f.sphereHierarchy = spheres;
    f.planeHierarchy = planes;
    f.boxHierarchy = boxes;
    f.hierarchy = spheres || planes || boxes;
    f.sphereCount = spheres ? -1 : static_cast<int>(scene.spheres.size());
    f.planeCount = planes ? -1 : static_cast<int>(scene.planes.size());
    f.boxCount = boxes ? -1 : static_cast<int>(scene.boxes.size());
    return f;
}

// test_sample_scenes' tolerances against the CPU reference: PSNR >= 38 dB and at most
// 0.3% of pixels with a channel off by more than 0.1 (edges where float and double
// disagree on a hit).
constexpr double referencePsnr = 38.0, edgeThreshold = 0.1, maxEdgeFraction = 0.003;
// docs/views.md's for the views: normals and depth within 1e-3, object numbers exactly,
// 1% of pixels allowed at silhouettes.
constexpr double viewThreshold = 1e-3, viewFraction = 0.01;

Material phongMaterial(const glm::dvec3 &diffuse)
{
    Material m;
    m.phongFactor = 1.0;
    m.ambient = 0.2 * diffuse;
    m.diffuse = diffuse;
    m.specular = {0.4, 0.4, 0.4};
    m.shininess = 24;
    return m;
}

// A checker texture of n x n squares, 8 texels each, two colours.
Image checkerTexture(int n)
{
    Image image(8 * n, 8 * n);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            image.set(x, y, (x / 8 + y / 8) % 2 ? glm::vec3(0.9f, 0.85f, 0.2f) : glm::vec3(0.1f, 0.3f, 0.8f));
    return image;
}

// A lit stage for the triangle scenes: a textured floor, a point light, ambient light,
// a sky of six flat colours, the camera looking down at the origin. Materials: 0 the
// floor, 1 red Phong, 2 mirror, 3 glass (eta 1.5), 4 textured Phong.
Scene triangleStage()
{
    Scene scene;
    scene.camera.position = {0.5, 2.2, 5.5};
    scene.camera.target = {0, 0.6, 0};
    scene.camera.fovYDegrees = 45;
    scene.ambient = {0.3, 0.3, 0.3};
    Material floor = phongMaterial({0.8, 0.8, 0.8});
    floor.texture = 0;
    Material mirror;
    mirror.phongFactor = 0.0;
    Material glass;
    glass.phongFactor = 0.0;
    glass.eta = 1.5;
    Material textured = phongMaterial({1, 1, 1});
    textured.texture = 0;
    scene.materials = {floor, phongMaterial({0.8, 0.15, 0.1}), mirror, glass, textured};
    scene.textures = {checkerTexture(4)};
    scene.planes = {{{-4, 0, 3}, {8, 0, 0}, {0, 0, -8}, 0}};
    scene.lights = {{{2, 5, 4}, {1, 1, 1}, 0.0, 1}};
    scene.skybox = flatCubeMap(4);
    scene.render.maxDepth = 6;
    return scene;
}

// The nearest hit of a ray with a triangle in double precision (Moller and Trumbore
// 1997, an algorithm other than the shader's): t and the barycentric weights of a, b, c.
struct DoubleTriangleHit {
    double t = 0;
    glm::dvec3 barycentric {0.0};
};
std::optional<DoubleTriangleHit> doubleTriangleHit(
    const reference::Ray &ray, const glm::dvec3 &a, const glm::dvec3 &b, const glm::dvec3 &c)
{
    const glm::dvec3 e1 = b - a, e2 = c - a;
    const glm::dvec3 p = glm::cross(ray.direction, e2);
    const double det = glm::dot(e1, p);
    if (det == 0.0)
        return std::nullopt;
    const glm::dvec3 s = ray.origin - a;
    const double u = glm::dot(s, p) / det;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(ray.direction, q) / det;
    const double t = glm::dot(e2, q) / det;
    if (u < 0.0 || v < 0.0 || u + v > 1.0 || t <= 0.0)
        return std::nullopt;
    return DoubleTriangleHit {t, {1.0 - u - v, u, v}};
}

// The normals, depth and object-id views of a scene with meshes, in double precision:
// the CPU reference's view of the scene without its meshes, with the meshes' nearest
// triangle (doubleTriangleHit, every triangle tested) put in front where it is nearer.
// The mesh's normal is N_s (its vertex normals interpolated, on N_g's side), its object
// number the scene's spheres + planes + boxes + its mesh index (docs/views.md).
Image expectedMeshView(const Scene &scene, FrameView view, int width, int height)
{
    Scene withoutMeshes = scene;
    withoutMeshes.meshes.clear();
    withoutMeshes.triangles = {};
    const Image depth = renderReferenceView(withoutMeshes, FrameView::Depth, width, height);
    Image result = renderReferenceView(withoutMeshes, view, width, height);
    const reference::CameraRays rays(scene.camera, width, height);
    const int firstMesh = static_cast<int>(scene.spheres.size() + scene.planes.size() + scene.boxes.size());
    for (int j = 0; j < height; ++j) {
        for (int i = 0; i < width; ++i) {
            const reference::Ray ray = rays.ray(i, j, {});
            double nearest = depth.at(i, j).x > 0.0f ? double(depth.at(i, j).x) : INFINITY;
            std::optional<glm::vec3> value;
            for (const Triangle &t : scene.triangles) {
                const std::optional<DoubleTriangleHit> hit
                    = doubleTriangleHit(ray, t.vertices[0], t.vertices[1], t.vertices[2]);
                if (!hit || hit->t >= nearest)
                    continue;
                nearest = hit->t;
                const glm::dvec3 geometric
                    = glm::normalize(glm::cross(t.vertices[1] - t.vertices[0], t.vertices[2] - t.vertices[0]));
                glm::dvec3 shading = glm::normalize(hit->barycentric.x * t.normals[0]
                    + hit->barycentric.y * t.normals[1] + hit->barycentric.z * t.normals[2]);
                if (glm::dot(shading, geometric) < 0.0)
                    shading = -shading;
                value = view == FrameView::Normals ? glm::vec3(shading)
                    : view == FrameView::Depth     ? glm::vec3(float(hit->t))
                                                   : glm::vec3(float(firstMesh + t.mesh + 1), 0.0f, 0.0f);
            }
            if (value)
                result.set(i, j, *value);
        }
    }
    return result;
}

// A box turned about a slanted axis and stretched (or, mirrored, also reflected in x).
Transform turnedBoxTransform(bool mirrored, const glm::dvec3 &translation)
{
    Transform t;
    t.linear = glm::dmat3(glm::rotate(glm::dmat4(1.0), 0.6, glm::normalize(glm::dvec3(0.3, 1, 0.2))))
        * glm::dmat3(glm::dvec3(1.2, 0, 0), glm::dvec3(0, 0.8, 0), glm::dvec3(0, 0.2, 1));
    if (mirrored)
        t.linear = t.linear * glm::dmat3(glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1));
    t.translation = translation;
    return t;
}

// The differential tester's two crossing octahedra at 140 samples per pixel, whose
// costliest pixels run out of llvmpipe's loop budget in one draw (loop_budget.glsl).
Scene loopBudgetScene()
{
    return loadSceneFile(
        (test::testDataDir() + QStringLiteral("/differential/two_octahedra_crossing_supersampled.json")).toStdString());
}

// The loop-budget tests' check: `image` of the octahedra is the CPU reference's picture
// to 1e-3 (a failure saves both as `name`); `what` names the image in the log.
void verifyLoopBudgetImageMatchesTheReference(
    const Image &image, const Scene &scene, const char *what, int samplesPerDraw, const QString &name)
{
    const Image reference = renderReference(scene, image.width, image.height);
    const ImageDifference d = compareImages(image, reference, 1e-3);
    qInfo("%s, %d samples a draw: max |diff| %.2e", what, samplesPerDraw, d.maxAbs);
    if (d.maxAbs > 1e-3)
        test::saveFailedComparison(name, image, reference);
    QVERIFY2(d.maxAbs <= 1e-3, d.summary().c_str());
}

} // namespace

class RayRendererTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;
    std::unique_ptr<RayRenderer> m_renderer;

private slots:
    void initTestCase()
    {
        // No GL here is a broken machine, not a reason to skip: createHeadlessContext throws.
        m_context = createHeadlessContext(Backend::Egl, GlProfile::Core);
        m_renderer = std::make_unique<RayRenderer>(m_context->resolver());
        qInfo("GL: %s, %s", m_renderer->glRenderer().c_str(), m_renderer->glVersion().c_str());
    }

    void cleanupTestCase()
    {
        m_renderer.reset(); // GL objects go while the context is current
        m_context.reset();
    }

    void skyOnlySceneShowsTheFaceTheCameraLooksAt_data()
    {
        QTest::addColumn<double>("dx");
        QTest::addColumn<double>("dy");
        QTest::addColumn<double>("dz");
        QTest::addColumn<int>("face");
        QTest::newRow("+X") << 1.0 << 0.0 << 0.0 << 0;
        QTest::newRow("-X") << -1.0 << 0.0 << 0.0 << 1;
        QTest::newRow("+Y") << 0.0 << 1.0 << 0.0 << 2;
        QTest::newRow("-Y") << 0.0 << -1.0 << 0.0 << 3;
        QTest::newRow("+Z") << 0.0 << 0.0 << 1.0 << 4;
        QTest::newRow("-Z") << 0.0 << 0.0 << -1.0 << 5;
    }

    void skyOnlySceneShowsTheFaceTheCameraLooksAt()
    {
        QFETCH(double, dx);
        QFETCH(double, dy);
        QFETCH(double, dz);
        QFETCH(int, face);
        Scene scene;
        scene.skybox = flatCubeMap(8);
        scene.camera.position = {0, 0, 0};
        scene.camera.target = {dx, dy, dz};
        scene.camera.up = dy != 0.0 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
        scene.camera.fovYDegrees = 30; // the whole view stays within one face
        m_renderer->setScene(scene);
        const Image image = m_renderer->renderImage(17, 13);
        const glm::vec3 expected = scene.skybox->faces[face].at(0, 0);
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x)
                QVERIFY2(glm::length(image.at(x, y) - expected) < 1e-5f,
                    qPrintable(QStringLiteral("pixel %1,%2").arg(x).arg(y)));
    }

    // setScene skips the texel upload when the images are those already uploaded; a
    // skybox of the same size with other texels must still show.
    void aChangedSkyboxOfTheSameSizeIsShown()
    {
        Scene scene;
        scene.skybox = flatCubeMap(8);
        scene.camera.position = {0, 0, 0};
        scene.camera.target = {0, 0, -1};
        scene.camera.fovYDegrees = 30;
        m_renderer->setScene(scene);
        QVERIFY(glm::length(m_renderer->renderImage(9, 7).at(4, 3) - scene.skybox->faces[5].at(0, 0)) < 1e-5f);
        for (Image &face : scene.skybox->faces)
            for (float &channel : face.pixels)
                channel = 0.25f;
        m_renderer->setScene(scene);
        QVERIFY(glm::length(m_renderer->renderImage(9, 7).at(4, 3) - glm::vec3(0.25f)) < 1e-5f);
    }

    void texelCountIsWhatTheTexturesAndTheSkyboxPack()
    {
        Scene scene;
        scene.textures = {Image(3, 2), Image(5, 1)};
        scene.skybox = flatCubeMap(4);
        const PackedTextures packed = packTextures(scene);
        QCOMPARE(packedTexelCount(scene), packed.texels.size());
        QCOMPARE(packed.texels.size(), std::size_t(3 * 2 + 5 + 6 * 4 * 4));
        QCOMPARE(packed.skyFaces.x, 3 * 2 + 5);
        QCOMPARE(packed.skyFaces.y, 4);
    }

    void litPlaneMatchesThePhongFormula()
    {
        // Centre pixel of an odd-sized image looks straight down -Z at the plane's centre:
        // N = L = H = +Z, so the pixel is ambient * scene ambient + diffuse + specular.
        const Scene scene = litPlaneScene();
        m_renderer->setScene(scene);
        const Image image = m_renderer->renderImage(33, 33);
        const Material &m = scene.materials[0];
        const glm::vec3 expected(m.ambient * scene.ambient + m.diffuse + m.specular);
        const glm::vec3 got = image.at(16, 16);
        qInfo("centre pixel (%g %g %g), analytic (%g %g %g)", got.r, got.g, got.b, expected.r, expected.g, expected.b);
        QVERIFY(glm::length(got - expected) < 1e-5f);
    }

    void lightBehindThePlaneLeavesOnlyTheAmbientTerm()
    {
        Scene scene = litPlaneScene();
        scene.lights[0].position = {0, 0, -3};
        m_renderer->setScene(scene);
        const Image image = m_renderer->renderImage(33, 33);
        const glm::vec3 expected(scene.materials[0].ambient * scene.ambient);
        QVERIFY(glm::length(image.at(16, 16) - expected) < 1e-6f);
    }

    void occluderCastsAHardShadow()
    {
        Scene scene = litPlaneScene();
        Material blocker = scene.materials[0];
        scene.materials.push_back(blocker);
        // The light above and in front of the plane, a small ball on the line from the
        // plane's centre to the light (and off the camera's line of sight).
        scene.lights[0].position = {0, 3, 0.5};
        scene.spheres = {{{0, 1.5, 0.25}, 0.2, 1}};
        m_renderer->setScene(scene);
        const Image image = m_renderer->renderImage(33, 33);
        // The plane point straight ahead (0, 0, 0) sees the light through the ball's centre.
        const glm::dvec3 toLight = glm::normalize(scene.lights[0].position - glm::dvec3(0, 0, 0));
        const glm::dvec3 toBall = glm::normalize(scene.spheres[0].center - glm::dvec3(0, 0, 0));
        QVERIFY(glm::dot(toLight, toBall) > 0.999);
        const glm::vec3 expected(scene.materials[0].ambient * scene.ambient);
        QVERIFY(glm::length(image.at(16, 16) - expected) < 1e-6f);
    }

    void sceneFarFromTheOriginRendersAsNearIt()
    {
        // Camera-relative coordinates on the GPU: shifting everything by (1e5, 0, -1e5)
        // must not change the picture (floats near 1e5 have steps of 0.008).
        Scene near = litPlaneScene();
        near.spheres = {{{0.3, 0.2, 0.5}, 0.25, 0}};
        Scene far = near;
        const glm::dvec3 shift(1e5, 0, -1e5);
        far.camera.position += shift;
        far.camera.target += shift;
        far.planes[0].point += shift;
        far.spheres[0].center += shift;
        far.lights[0].position += shift;
        m_renderer->setScene(near);
        const Image expected = m_renderer->renderImage(64, 48);
        m_renderer->setScene(far);
        const Image shifted = m_renderer->renderImage(64, 48);
        const ImageDifference d = compareImages(shifted, expected, 1e-3);
        qInfo("shifted vs near: %s", d.summary().c_str());
        if (d.maxAbs > 1e-3)
            test::saveFailedComparison(QStringLiteral("far_from_origin"), shifted, expected);
        QVERIFY(d.maxAbs <= 1e-3);
    }

    void programsAreCachedPerFeatureSet()
    {
        const Scene scene = litPlaneScene();
        m_renderer->setScene(scene);
        const std::size_t before = m_renderer->cachedProgramCount();
        m_renderer->setScene(scene);
        QCOMPARE(m_renderer->cachedProgramCount(), before);
        m_renderer->setScene(scene, false);
        QCOMPARE(m_renderer->cachedProgramCount(), before + 1);
    }

    // The specialised shader traces a scene's first frame with its whole queue, then
    // compiles the entries that frame filled; the image must stay that of the whole queue.
    // Frames smaller than 320x240 (RayRenderer.cpp's queueLearningPixels) keep it.
    void queueEntriesShrinkToWhatTheFirstFrameFilled()
    {
        constexpr int w = 320, h = 240;
        const Scene scene = loadSceneFile((test::scenesDir() + QStringLiteral("/default.json")).toStdString());
        QCOMPARE(scene.render.queueSize, 16);
        m_renderer->setScene(scene, false);
        const Image wholeQueue = m_renderer->renderImage(w, h);

        m_renderer->setScene(scene);
        QCOMPARE(m_renderer->features().queueSize, 16);
        m_renderer->renderImage(w / 2, h / 2);
        m_renderer->renderImage(w / 2, h / 2);
        QCOMPARE(m_renderer->features().queueSize, 16); // too small a frame to learn from
        const Image first = m_renderer->renderImage(w, h);
        QCOMPARE(m_renderer->features().queueSize, 16); // the smaller program waits for the next frame
        const std::size_t programsBefore = m_renderer->cachedProgramCount();
        const Image second = m_renderer->renderImage(w, h);
        const int learned = m_renderer->features().queueSize;
        qInfo("queue entries after the first frame: %d", learned);
        QVERIFY(learned >= minimumQueueEntries && learned < 16);
        // One program more: the learned entries held every pixel, none had to grow.
        QCOMPARE(m_renderer->cachedProgramCount(), programsBefore + 1);
        for (const Image *frame : {&first, &second}) {
            const ImageDifference d = compareImages(*frame, wholeQueue, 1e-5);
            QVERIFY2(d.maxAbs <= 1e-5, d.summary().c_str());
        }
        // And they are the fewest (a power of two) that do: the contract's queue of half
        // as many drops rays the whole queue traces.
        Scene half = scene;
        half.render.queueSize = learned / 2;
        m_renderer->setScene(half);
        QVERIFY(compareImages(m_renderer->renderImage(w, h), wholeQueue, 1e-3).maxAbs > 1e-3);
        // A scene set again starts with what it learned: no whole-queue compile again.
        m_renderer->setScene(scene);
        QCOMPARE(m_renderer->features().queueSize, learned);
    }

    // Where a later view wants more entries than the first frame filled, they grow until
    // no pixel wants more, and the image is again that of the whole queue. The lenses
    // fill all 16 entries of their queue_size; the first frame looks away, at the sky.
    void queueEntriesGrowWhereALaterViewWantsMore()
    {
        const Scene scene = loadSceneFile((test::scenesDir() + QStringLiteral("/lenses.json")).toStdString());
        QCOMPARE(scene.render.queueSize, 16);
        m_renderer->setScene(scene, false);
        const Image wholeQueue = m_renderer->renderImage(160, 120);

        Scene away = scene;
        away.camera.target = away.camera.position + glm::dvec3(0.0, 0.0, 1.0);
        m_renderer->setScene(away);
        m_renderer->renderImage(320, 240); // large enough to learn from
        m_renderer->setScene(scene); // the same features: the camera is not compiled in
        QCOMPARE(m_renderer->features().queueSize, minimumQueueEntries);
        const Image grown = m_renderer->renderImage(160, 120);
        QCOMPARE(m_renderer->features().queueSize, 16);
        const ImageDifference d = compareImages(grown, wholeQueue, 1e-5);
        QVERIFY2(d.maxAbs <= 1e-5, d.summary().c_str());

        // And the growth was needed: a queue of minimumQueueEntries drops rays here.
        Scene small = scene;
        small.render.queueSize = minimumQueueEntries;
        m_renderer->setScene(small);
        const Image dropped = m_renderer->renderImage(160, 120);
        QCOMPARE(m_renderer->features().queueSize, minimumQueueEntries);
        QVERIFY(compareImages(dropped, wholeQueue, 1e-3).fractionOver > 0.001);
    }

    // The hierarchy finds what testing every object finds: the same image as the
    // brute-force loops (GLSL) and as the CPU reference's brute force (double precision).
    void hierarchyGivesTheBruteForceImage()
    {
        constexpr int w = 96, h = 72;
        for (unsigned seed : {1u, 2u, 3u}) {
            const Scene scene = crowdedScene(seed, 220, 50, 7);
            m_renderer->setScene(scene, withHierarchy(scene, false, false, false));
            const Image loops = m_renderer->renderImage(w, h);
            m_renderer->setScene(scene, withHierarchy(scene, true, true, true));
            const Image hierarchy = m_renderer->renderImage(w, h);
            m_renderer->setScene(scene); // the scene's own choice: spheres and boxes in it
            QVERIFY(m_renderer->features().sphereHierarchy && !m_renderer->features().planeHierarchy);
            const Image chosen = m_renderer->renderImage(w, h);
            const Image reference = renderReference(scene, w, h);
            const QString name = QStringLiteral("hierarchy_seed_%1").arg(seed);
            // Hierarchy and loops run the same float tests on the same objects: only the
            // order of exact ties can differ.
            const ImageDifference same = compareImages(hierarchy, loops, 1e-4);
            const ImageDifference sameChosen = compareImages(chosen, loops, 1e-4);
            // Against the reference, the differential tester's tolerance.
            const ImageDifference agree = compareImages(hierarchy, reference, 0.1);
            qInfo("seed %u: hierarchy vs loops %.4f%% of pixels over 1e-4, chosen vs loops %.4f%%, vs reference "
                  "%.3f%% over 0.1 (PSNR %.1f dB)",
                seed, 100 * same.fractionOver, 100 * sameChosen.fractionOver, 100 * agree.fractionOver, agree.psnr);
            if (same.fractionOver > 0.0005 || sameChosen.fractionOver > 0.0005 || agree.fractionOver > 0.002)
                test::saveFailedComparison(name, hierarchy, agree.fractionOver > 0.002 ? reference : loops);
            QVERIFY(same.fractionOver <= 0.0005);
            QVERIFY(sameChosen.fractionOver <= 0.0005);
            QVERIFY(agree.fractionOver <= 0.002);
        }
    }

    // llvmpipe gives all loops of an invocation 65 535 trips together (raytrace_shaders/
    // loop_budget.glsl). The differential tester's two crossing octahedra at 140 samples
    // per pixel, each of 15 hierarchy walks, run out of them in their costliest pixels
    // (0.109 off before the split); the renderer must notice, split the samples over
    // draws and give the reference's picture. On a GPU there is no budget and no split.
    void samplesThatRunOutOfTheLoopBudgetAreSplitOverDraws()
    {
        constexpr int w = 32, h = 24;
        const Scene scene = loopBudgetScene();
        QCOMPARE(scene.render.samplesPerPixel, 140);
        m_renderer->setScene(scene);
        const Image image = m_renderer->renderImage(w, h);
        QCOMPARE(m_renderer->loopCutPixels(), 0u);
        if (m_renderer->glRenderer().find("llvmpipe") != std::string::npos)
            QVERIFY(m_renderer->samplesPerDraw() < scene.render.samplesPerPixel);
        verifyLoopBudgetImageMatchesTheReference(image, scene, "140 samples per pixel", m_renderer->samplesPerDraw(),
            QStringLiteral("loop_budget_octahedra"));
    }

    // The window's progressive passes run into the same budget and are split the same
    // way: the first pass of the octahedra is the reference's picture too.
    void progressivePassesSplitTheirSamplesToo()
    {
        constexpr int w = 32, h = 24;
        const Scene scene = loopBudgetScene();
        m_renderer->setScene(scene);
        const GlFunctions gl(m_context->resolver());
        const Framebuffer shown(gl, w, h, GL_RGBA8);
        m_renderer->drawProgressive(shown.name(), w, h, w, h);
        QCOMPARE(m_renderer->accumulatedPasses(), 1);
        QCOMPARE(m_renderer->loopCutPixels(), 0u);
        verifyLoopBudgetImageMatchesTheReference(m_renderer->accumulatedImage(), scene, "progressive pass 0",
            m_renderer->samplesPerDraw(), QStringLiteral("loop_budget_octahedra_progressive"));
    }

    // Past the loops' uniform blocks (256 spheres) only the hierarchy can trace a scene.
    void thousandsOfSpheresAgreeWithTheReference()
    {
        constexpr int w = 64, h = 48;
        const Scene scene = crowdedScene(9, 3000, 0, 1);
        m_renderer->setScene(scene);
        QVERIFY(m_renderer->features().sphereHierarchy);
        const Image image = m_renderer->renderImage(w, h);
        const Image reference = renderReference(scene, w, h);
        const ImageDifference agree = compareImages(image, reference, 0.1);
        qInfo(
            "3000 spheres: %.3f%% of pixels off by more than 0.1 (PSNR %.1f dB)", 100 * agree.fractionOver, agree.psnr);
        if (agree.fractionOver > 0.002)
            test::saveFailedComparison(QStringLiteral("hierarchy_3000_spheres"), image, reference);
        QVERIFY(agree.fractionOver <= 0.002);
    }

    // Boxes with a transform are twelve triangles on the GPU and six faces in the CPU
    // reference (docs/tracing-conventions.md): turned, stretched and mirrored ones, of a
    // textured, a mirror and a glass material, over a textured floor.
    void transformedBoxesMatchTheReference()
    {
        constexpr int w = 128, h = 96;
        Scene scene = triangleStage();
        scene.boxes.push_back({{-0.5, 0, -0.5}, {0.5, 1, 0.5}, 4, turnedBoxTransform(false, {-1.4, 0.3, -0.5})});
        scene.boxes.push_back({{-0.4, 0, -0.4}, {0.4, 0.9, 0.4}, 2, turnedBoxTransform(true, {1.3, 0.05, -0.8})});
        scene.boxes.push_back({{-0.3, 0, -0.3}, {0.3, 0.6, 0.3}, 3, turnedBoxTransform(false, {0.1, 0.1, 0.8})});
        scene.boxes.push_back({{-2.5, 0, -2.5}, {-2.0, 0.5, -2.0}, 1}); // axis-aligned: the slab test
        m_renderer->setScene(scene);
        const ShaderFeatures &f = m_renderer->features();
        QVERIFY(f.triangles && f.triangleHierarchy && f.triangleTextures && f.boxes && !f.boxTextures);
        const Image image = m_renderer->renderImage(w, h);
        const Image reference = renderReference(scene, w, h);
        const QString why = test::imagesDisagree(
            QStringLiteral("transformed_boxes"), image, reference, edgeThreshold, maxEdgeFraction, referencePsnr);
        QVERIFY2(why.isEmpty(), qPrintable(why));
        // The object-id view numbers them as boxes (spheres, planes, then boxes).
        m_renderer->setView(FrameView::ObjectId);
        const Image ids = m_renderer->renderImage(w, h);
        m_renderer->setView(FrameView::Shaded);
        const Image expectedIds = renderReferenceView(scene, FrameView::ObjectId, w, h);
        const QString whyIds
            = test::imagesDisagree(QStringLiteral("transformed_boxes_id"), ids, expectedIds, 0.5, viewFraction);
        QVERIFY2(whyIds.isEmpty(), qPrintable(whyIds));
    }

    // The normals (N_s), depth and object-id views of flat and smooth meshes among the
    // other kinds, against a double-precision trace (expectedMeshView).
    void meshViewsMatchADoublePrecisionTrace()
    {
        constexpr int w = 96, h = 72;
        Scene scene = triangleStage();
        scene.spheres.push_back({{-1.6, 0.5, -1.0}, 0.5, 1});
        scene.boxes.push_back({{1.2, 0, -1.5}, {1.8, 0.6, -0.9}, 1});
        scene.boxes.push_back({{-0.3, 0, -0.3}, {0.3, 0.6, 0.3}, 1, turnedBoxTransform(false, {1.6, 0.1, 0.9})});
        test::addMesh(scene, test::icosphere(2), {-0.4, 0.7, -0.2}, 0.7, 1, test::Normals::Flat);
        test::addMesh(scene, test::icosphere(2), {0.6, 0.5, 1.0}, 0.5, 1, test::Normals::Smooth);
        test::addMesh(scene, test::torus(0.5, 0.15, 24, 12), {-1.3, 0.15, 1.2}, 1.0, 1, test::torusNormals(24, 12));
        m_renderer->setScene(scene);
        for (const FrameView view : {FrameView::Normals, FrameView::Depth, FrameView::ObjectId}) {
            m_renderer->setView(view);
            const Image image = m_renderer->renderImage(w, h);
            const Image expected = expectedMeshView(scene, view, w, h);
            const QString why = test::imagesDisagree(QStringLiteral("mesh_view_%1").arg(int(view)), image, expected,
                view == FrameView::ObjectId ? 0.5 : viewThreshold, viewFraction);
            QVERIFY2(why.isEmpty(), qPrintable(why));
        }
        m_renderer->setView(FrameView::Shaded);
    }

    // A flat mesh of two triangles spanning a plane's parallelogram, with the plane's (u, v)
    // at its corners, is that plane: textured, lit and mirrored in, against the reference's
    // plane (the mesh's texture coordinates, flat normals and offsets).
    void flatTexturedMeshIsThePlaneItSpans()
    {
        constexpr int w = 128, h = 96;
        Scene planeScene = triangleStage();
        const Plane wall {{-1.5, 0.0, -1.5}, {3.0, 0.0, 0.0}, {0.0, 2.0, 0.0}, 4};
        planeScene.planes.push_back(wall);
        planeScene.spheres.push_back({{0.4, 0.5, 0.3}, 0.5, 2}); // a mirror that sees it
        Scene meshScene = planeScene;
        meshScene.planes.pop_back();
        Triangle lower, upper;
        const glm::dvec3 p00 = wall.point, p10 = wall.point + wall.width, p01 = wall.point + wall.height;
        const glm::dvec3 p11 = p10 + wall.height, n = glm::normalize(glm::cross(wall.width, wall.height));
        lower.vertices = {p00, p10, p11};
        lower.uvs = {glm::dvec2(0, 0), glm::dvec2(1, 0), glm::dvec2(1, 1)};
        upper.vertices = {p00, p11, p01};
        upper.uvs = {glm::dvec2(0, 0), glm::dvec2(1, 1), glm::dvec2(0, 1)};
        lower.normals = upper.normals = {n, n, n};
        meshScene.triangles = {lower, upper};
        meshScene.meshes = {{"wall", 4, {}, 0, 2}};
        m_renderer->setScene(meshScene);
        QVERIFY(m_renderer->features().triangleTextures);
        const Image image = m_renderer->renderImage(w, h);
        const Image reference = renderReference(planeScene, w, h);
        const QString why = test::imagesDisagree(
            QStringLiteral("textured_mesh_wall"), image, reference, edgeThreshold, maxEdgeFraction, referencePsnr);
        QVERIFY2(why.isEmpty(), qPrintable(why));
    }

    // A smooth-shaded icosphere of 5 120 triangles shades as the sphere whose surface its
    // vertices sample (N_s: the local term, mirror and glass), and closer to it than the
    // same mesh flat-shaded: against the reference's sphere, the mirror and glass ones over
    // the textured floor.
    void smoothMeshShadesAsTheSphereItApproximates_data()
    {
        QTest::addColumn<int>("material");
        QTest::newRow("phong") << 1;
        QTest::newRow("mirror") << 2;
        QTest::newRow("glass") << 3;
    }
    void smoothMeshShadesAsTheSphereItApproximates()
    {
        QFETCH(int, material);
        constexpr int w = 128, h = 96;
        const glm::dvec3 center(0.0, 0.8, 0.0);
        Scene sphereScene = triangleStage();
        sphereScene.spheres.push_back({center, 0.8, material});
        const Image reference = renderReference(sphereScene, w, h);
        Scene smooth = triangleStage(), flat = triangleStage();
        test::addMesh(smooth, test::icosphere(4), center, 0.8, material, test::Normals::Smooth);
        test::addMesh(flat, test::icosphere(4), center, 0.8, material, test::Normals::Flat);
        m_renderer->setScene(smooth);
        const Image smoothImage = m_renderer->renderImage(w, h);
        m_renderer->setScene(flat);
        const Image flatImage = m_renderer->renderImage(w, h);
        const ImageDifference smoothDifference = compareImages(smoothImage, reference, edgeThreshold);
        const ImageDifference flatDifference = compareImages(flatImage, reference, edgeThreshold);
        qInfo("icosphere of 5120 against the sphere: smooth %.3f%% of pixels over %.2f (PSNR %.1f dB), flat %.3f%% "
              "(PSNR %.1f dB)",
            100 * smoothDifference.fractionOver, edgeThreshold, smoothDifference.psnr,
            100 * flatDifference.fractionOver, flatDifference.psnr);
        // The sample scenes' tolerances hold (measured: 0.008% of pixels over 0.1, 42.6 to
        // 51.1 dB); flat, the facets show in the mirror and through the glass (30 to 33 dB).
        const QString why = test::imagesDisagree(QStringLiteral("smooth_icosphere_%1").arg(material), smoothImage,
            reference, edgeThreshold, maxEdgeFraction, referencePsnr);
        QVERIFY2(why.isEmpty(), qPrintable(why));
        QVERIFY(smoothDifference.psnr > flatDifference.psnr);
    }

    // --no-specialize has the triangle path too for a scene with triangles (every kind
    // in the hierarchy, counts from uniforms): the same image, to test_sample_scenes'
    // specialisation tolerance (1e-5).
    void unspecialisedProgramGivesTheSpecialisedMeshImage()
    {
        constexpr int w = 64, h = 48;
        Scene scene = triangleStage();
        scene.spheres.push_back({{-1.6, 0.5, -1.0}, 0.5, 2});
        scene.boxes.push_back({{-0.3, 0, -0.3}, {0.3, 0.6, 0.3}, 4, turnedBoxTransform(true, {1.3, 0.05, 0.6})});
        test::addMesh(scene, test::icosphere(3), {0.0, 0.8, 0.0}, 0.8, 3, test::Normals::Smooth);
        m_renderer->setScene(scene);
        const Image specialised = m_renderer->renderImage(w, h);
        m_renderer->setScene(scene, false);
        QVERIFY(m_renderer->features().triangles && m_renderer->features().sphereHierarchy);
        const Image full = m_renderer->renderImage(w, h);
        const QString why = test::imagesDisagree(QStringLiteral("unspecialised_mesh"), full, specialised, 1e-5, 0.0);
        QVERIFY2(why.isEmpty(), qPrintable(why));
    }

    // A reload that edited a light and a material (the loader hands over the same triangles
    // where the meshes' files and transforms are unchanged: scene/MeshCache.h) builds no
    // hierarchy, and with the camera where it was keeps the packed buffers too; the
    // picture is the edited scene's as the CPU reference traces it. A moved mesh, or a
    // moved sphere, is built again.
    void aReloadWithTheSameShapesBuildsNoHierarchy()
    {
        constexpr int w = 96, h = 72;
        Scene scene = triangleStage();
        scene.spheres.push_back({{-1.6, 0.5, -1.0}, 0.5, 2});
        test::addMesh(scene, test::icosphere(3), {0.0, 0.8, 0.0}, 0.8, 1, test::Normals::Smooth);
        m_renderer->setScene(scene);
        const int builds = m_renderer->hierarchyBuilds();
        QVERIFY(!m_renderer->lastSetupTimes().hierarchyKept);

        Scene edited = scene;
        edited.lights.at(0).color = {0.9, 0.6, 0.3};
        edited.materials.at(1).diffuse = {0.2, 0.7, 0.3};
        m_renderer->setScene(edited);
        QCOMPARE(m_renderer->hierarchyBuilds(), builds);
        QVERIFY(m_renderer->lastSetupTimes().hierarchyKept && m_renderer->lastSetupTimes().buffersKept);
        const Image image = m_renderer->renderImage(w, h);
        const QString why = test::imagesDisagree(QStringLiteral("reload_kept_hierarchy"), image,
            renderReference(edited, w, h), edgeThreshold, maxEdgeFraction, referencePsnr);
        QVERIFY2(why.isEmpty(), qPrintable(why));

        // Another material for the mesh: the same tree, its buffers packed again.
        Scene recoloured = edited;
        recoloured.meshes.at(0).material = 2;
        m_renderer->setScene(recoloured);
        QCOMPARE(m_renderer->hierarchyBuilds(), builds);
        QVERIFY(m_renderer->lastSetupTimes().hierarchyKept && !m_renderer->lastSetupTimes().buffersKept);

        // The mesh's triangles made again (a changed transform gives new ones): built again.
        Scene moved = triangleStage();
        moved.spheres.push_back({{-1.6, 0.5, -1.0}, 0.5, 2});
        test::addMesh(moved, test::icosphere(3), {0.0, 0.9, 0.0}, 0.8, 1, test::Normals::Smooth);
        m_renderer->setScene(moved);
        QCOMPARE(m_renderer->hierarchyBuilds(), builds + 1);
        QVERIFY(!m_renderer->lastSetupTimes().hierarchyKept);
        const Image movedImage = m_renderer->renderImage(w, h);
        const QString movedWhy = test::imagesDisagree(QStringLiteral("reload_moved_mesh"), movedImage,
            renderReference(moved, w, h), edgeThreshold, maxEdgeFraction, referencePsnr);
        QVERIFY2(movedWhy.isEmpty(), qPrintable(movedWhy));
    }

    // Meshes against the CPU reference's triangles (app/reference: exact-sign edge tests,
    // its own hierarchy), the same scene on both: a closed icosphere in glass and in mirror
    // over the textured floor, a flat and a smooth torus, a textured mesh.
    void meshScenesMatchTheReference_data()
    {
        QTest::addColumn<int>("mesh");
        QTest::addColumn<int>("material");
        QTest::addColumn<int>("normals");
        QTest::newRow("glass icosphere") << 0 << 3 << int(test::Normals::Smooth);
        QTest::newRow("mirror icosphere") << 0 << 2 << int(test::Normals::Smooth);
        QTest::newRow("flat torus") << 1 << 1 << int(test::Normals::Flat);
        QTest::newRow("smooth torus") << 1 << 1 << int(test::Normals::Smooth);
        QTest::newRow("glass torus") << 1 << 3 << int(test::Normals::Smooth);
        QTest::newRow("textured icosphere") << 0 << 4 << int(test::Normals::Flat);
    }
    void meshScenesMatchTheReference()
    {
        QFETCH(int, mesh);
        QFETCH(int, material);
        QFETCH(int, normals);
        constexpr int w = 128, h = 96;
        constexpr int rings = 48, sides = 24;
        Scene scene = triangleStage();
        scene.spheres.push_back({{-1.7, 0.45, -1.2}, 0.45, 1}); // seen in the mirror and through the glass
        if (mesh == 0)
            test::addMesh(scene, test::icosphere(3), {0.0, 0.8, 0.0}, 0.8, material, test::Normals(normals));
        else
            test::addMesh(scene, test::torus(0.8, 0.3, rings, sides), {0.0, 0.5, 0.0}, 1.0, material,
                test::Normals(normals) == test::Normals::Smooth ? test::torusNormals(rings, sides)
                                                                : std::vector<glm::dvec3> {});
        m_renderer->setScene(scene);
        QVERIFY(m_renderer->features().triangles);
        const Image image = m_renderer->renderImage(w, h);
        const Image reference = renderReference(scene, w, h);
        const QString why = test::imagesDisagree(QStringLiteral("mesh_%1_%2_%3").arg(mesh).arg(material).arg(normals),
            image, reference, edgeThreshold, maxEdgeFraction, referencePsnr);
        QVERIFY2(why.isEmpty(), qPrintable(why));
    }

    void cameraFrameFollowsTheContract()
    {
        Camera camera;
        camera.position = {0, 0, 0};
        camera.target = {0, 0, -5};
        camera.up = {0, 1, 0};
        camera.fovYDegrees = 90;
        const CameraFrame frame = cameraFrame(camera, 2.0);
        // F = -Z, R = F x up = +X scaled by aspect * tan(45 deg) = 2, U = +Y scaled by 1.
        QVERIFY(glm::length(frame.forward - glm::vec3(0, 0, -1)) < 1e-7f);
        QVERIFY(glm::length(frame.right - glm::vec3(2, 0, 0)) < 1e-6f);
        QVERIFY(glm::length(frame.up - glm::vec3(0, 1, 0)) < 1e-6f);
    }
};

QTEST_GUILESS_MAIN(RayRendererTest)
#include "test_ray_renderer.moc"
