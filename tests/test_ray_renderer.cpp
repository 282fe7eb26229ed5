// Tests for app/gl: the GLSL tracer through the one renderer, against analytic values.
// (The comparison with the CPU reference, scene by scene, is test_sample_scenes.)
#include "context/HeadlessContext.h"
#include "gl/RayRenderer.h"
#include "gl/SceneBuffers.h"
#include "image/ImageCompare.h"
#include "scene/SceneLoader.h"
#include "support/TestSupport.h"

#include <QtTest>

#include <glm/geometric.hpp>

#include <memory>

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

} // namespace

class RayRendererTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;
    std::unique_ptr<RayRenderer> m_renderer;

private slots:
    void initTestCase()
    {
        // No GL here is a broken machine, not a reason to skip: createHeadlessContext throws.
        m_context = createHeadlessContext(Backend::Egl, GlProfile::Core45);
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

    // The specialised shader starts with a few queue entries and grows them while some
    // pixel wants more; the image must then be that of the scene's whole queue. The
    // lenses scene fills all 16 entries of its queue_size.
    void queueEntriesGrowUntilNoPixelWantsMore()
    {
        const Scene scene = loadSceneFile((test::scenesDir() + QStringLiteral("/lenses.json")).toStdString());
        QCOMPARE(scene.render.queueSize, 16);
        m_renderer->setScene(scene, false);
        const Image wholeQueue = m_renderer->renderImage(160, 120);
        QCOMPARE(m_renderer->features().queueSize, 16);

        m_renderer->setScene(scene);
        QCOMPARE(m_renderer->features().queueSize, initialQueueEntries);
        const Image grown = m_renderer->renderImage(160, 120);
        QCOMPARE(m_renderer->features().queueSize, 16);
        const ImageDifference d = compareImages(grown, wholeQueue, 1e-5);
        QVERIFY2(d.maxAbs <= 1e-5, d.summary().c_str());

        // And the growth was needed: a queue of initialQueueEntries drops rays here.
        Scene small = scene;
        small.render.queueSize = initialQueueEntries;
        m_renderer->setScene(small);
        const Image dropped = m_renderer->renderImage(160, 120);
        QCOMPARE(m_renderer->features().queueSize, initialQueueEntries);
        QVERIFY(compareImages(dropped, wholeQueue, 1e-3).fractionOver > 0.001);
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
