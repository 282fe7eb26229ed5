// Tests for app/shader: a scene's features are exactly what it contains, and the
// assembled shader source carries them.
#include "scene/SceneLoader.h"
#include "shader/EffectMask.h"
#include "shader/ShaderFeatures.h"
#include "shader/ShaderSource.h"
#include "support/TestSupport.h"

#include <QDir>
#include <QtTest>

#include <algorithm>

using namespace rt;

namespace {

Material phong(double factor = 1.0)
{
    Material m;
    m.phongFactor = factor;
    m.diffuse = glm::dvec3(0.5);
    return m;
}

Material dielectric(double eta)
{
    Material m;
    m.phongFactor = 0.0;
    m.eta = eta;
    return m;
}

bool has(const ShaderFeatures &f, const std::string &name)
{
    const auto names = f.names();
    return std::find(names.begin(), names.end(), name) != names.end();
}

} // namespace

class ShaderFeaturesTest : public QObject {
    Q_OBJECT
private slots:
    void phongOnlySceneCompilesNoTransport()
    {
        Scene scene;
        scene.materials = {phong()};
        scene.spheres = {{{0, 0, 0}, 1, 0}};
        scene.lights = {{}};
        const ShaderFeatures f = featuresFor(scene);
        QVERIFY(f.local && f.shadows && f.spheres);
        QVERIFY(!f.transport && !f.refraction && !f.planes && !f.boxes && !f.textures && !f.skybox);
        QVERIFY(!f.softShadows && !f.supersampling);
        QCOMPARE(f.queueSize, 1);
    }

    void mirrorsNeedOneQueueEntryAndNoRefraction()
    {
        Scene scene;
        scene.materials = {dielectric(0.0), phong(0.5)};
        scene.render.queueSize = 16;
        const ShaderFeatures f = featuresFor(scene);
        QVERIFY(f.transport);
        QVERIFY(!has(f, "refraction"));
        // Each hit spawns at most one ray after its parent left the queue.
        QCOMPARE(f.queueSize, 1);
    }

    void glassStartsWithTheScenesQueueUpToWhatViewsFill()
    {
        Scene scene;
        scene.materials = {dielectric(1.5)};
        scene.render.queueSize = 12;
        const ShaderFeatures f = featuresFor(scene);
        QVERIFY(f.transport && f.refraction);
        QCOMPARE(f.queueSize, 12); // the renderer compiles fewer after the first frame
        QVERIFY(!f.local && !f.shadows);
        scene.render.queueSize = 3;
        QCOMPARE(featuresFor(scene).queueSize, 3);
        scene.render.queueSize = 64; // the renderer grows it where a view fills more
        QCOMPARE(featuresFor(scene).queueSize, firstFrameQueueEntries);
    }

    void softShadowsForEveryAreaLightEvenWithOneSample()
    {
        // One sample of an area light aims at the Vogel point k = 0 of m = 1, not at the
        // centre (docs/tracing-conventions.md): the disc sampling is needed for it too.
        Scene scene;
        scene.materials = {phong()};
        scene.lights = {{{0, 5, 0}, {1, 1, 1}, 0.5, 1}};
        QVERIFY(featuresFor(scene).softShadows);
        scene.lights[0].samples = 8;
        QVERIFY(featuresFor(scene).softShadows);
        scene.lights[0].radius = 0.0;
        QVERIFY(!featuresFor(scene).softShadows);
    }

    void phongShadingModeTracesNoSecondaryRays()
    {
        Scene scene;
        scene.materials = {dielectric(1.5), phong()};
        scene.lights = {{}};
        scene.render.shading = Shading::Phong;
        const ShaderFeatures f = featuresFor(scene);
        QVERIFY(f.phongShading && f.local);
        QVERIFY(!f.transport && !f.refraction && !f.shadows);
    }

    void textureCoordinatesOnlyForTheKindsOfObjectThatCarryATexture()
    {
        Scene scene;
        Material textured = phong();
        textured.texture = 0;
        scene.materials = {phong(), textured};
        scene.spheres = {{{0, 0, 0}, 1, 0}};
        scene.planes = {{{0, 0, 0}, {1, 0, 0}, {0, 0, -1}, 1}};
        scene.boxes = {{{0, 0, 0}, {1, 1, 1}, 0}};
        ShaderFeatures f = featuresFor(scene);
        QVERIFY(f.textures && f.planeTextures);
        QVERIFY(!f.sphereTextures && !f.boxTextures);
        QVERIFY(f.defines().find("#define FEATURE_PLANE_TEXTURES\n") != std::string::npos);
        QVERIFY(f.defines().find("FEATURE_SPHERE_TEXTURES") == std::string::npos);

        // A textured material that no object uses reads no texture.
        scene.planes[0].material = 0;
        f = featuresFor(scene);
        QVERIFY(!f.textures && !f.planeTextures);
    }

    void kindsPastTheCrossoverGoThroughTheHierarchy()
    {
        Scene scene;
        scene.materials = {Material {}};
        scene.spheres.resize(hierarchyCrossoverObjects + 1);
        scene.boxes.resize(3);
        ShaderFeatures f = featuresFor(scene);
        QVERIFY(f.hierarchy && f.sphereHierarchy && !f.boxHierarchy);
        QCOMPARE(f.sphereCount, -1); // no count compiled in: one program for every size
        QCOMPARE(f.boxCount, 3);
        QVERIFY(has(f, "sphere_hierarchy") && has(f, "hierarchy"));
        scene.spheres.resize(hierarchyCrossoverObjects);
        f = featuresFor(scene);
        QVERIFY(!f.hierarchy && !f.sphereHierarchy);
        QCOMPARE(f.sphereCount, hierarchyCrossoverObjects);
    }

    void trianglesAlwaysGoThroughTheHierarchy()
    {
        // One triangle, or one box with a transform (twelve triangles), is enough: there is
        // no triangle loop. Axis-aligned boxes keep the slab test and their own count.
        Scene scene;
        Material textured = phong();
        textured.texture = 0;
        scene.materials = {phong(), textured};
        scene.boxes = {{{0, 0, 0}, {1, 1, 1}, 0}, {{0, 0, 0}, {1, 1, 1}, 1, Transform {}}};
        ShaderFeatures f = featuresFor(scene);
        QVERIFY(f.triangles && f.triangleHierarchy && f.hierarchy && f.boxes && !f.boxHierarchy);
        QVERIFY(f.triangleTextures && f.textures && !f.boxTextures); // the textured box is triangles
        QCOMPARE(f.boxCount, 1);
        for (const char *name : {"triangles", "triangle_hierarchy", "hierarchy", "triangle_textures", "boxes"})
            QVERIFY2(has(f, name), name);
        const std::string defines = f.defines();
        for (const char *define :
            {"#define FEATURE_TRIANGLES\n", "#define HIERARCHY_TRIANGLES\n", "#define FEATURE_TRIANGLE_TEXTURES\n"})
            QVERIFY2(defines.find(define) != std::string::npos, define);
        // Only transformed boxes: no slab test compiled in.
        scene.boxes.erase(scene.boxes.begin());
        f = featuresFor(scene);
        QVERIFY(f.triangles && !f.boxes);
        // A mesh's triangles, untextured.
        Scene mesh;
        mesh.materials = {phong()};
        mesh.meshes = {{"m.obj", 0, {}, 0, 1}};
        mesh.triangles.push_back(Triangle {});
        f = featuresFor(mesh);
        QVERIFY(f.triangles && f.triangleHierarchy && !f.triangleTextures && !f.textures && !f.boxes);
        QVERIFY(allFeatures(mesh).triangles && allFeatures(mesh).triangleHierarchy);
    }

    void sceneWithoutTrianglesCompilesWhatItDidBefore()
    {
        // Neither specialised nor unspecialised: the triangle path is compiled in only for
        // a scene that has triangles.
        Scene scene;
        scene.materials = {phong()};
        scene.spheres = {{{0, 0, 0}, 1, 0}};
        scene.boxes = {{{0, 0, 0}, {1, 1, 1}, 0}};
        for (const ShaderFeatures &f : {featuresFor(scene), allFeatures(scene)}) {
            QVERIFY(!f.triangles && !f.triangleHierarchy && !f.triangleTextures);
            QVERIFY(f.defines().find("TRIANGLE") == std::string::npos);
        }
    }

    void baselineHasEveryEffect()
    {
        Scene scene;
        scene.render.queueSize = 5;
        const ShaderFeatures all = allFeatures(scene);
        for (const char *name : {"spheres", "planes", "boxes", "local_shading", "shadows", "soft_shadows", "reflection",
                 "refraction", "textures", "sphere_textures", "plane_textures", "box_textures", "skybox",
                 "supersampling", "sphere_hierarchy", "plane_hierarchy", "box_hierarchy", "hierarchy"})
            QVERIFY2(has(all, name), name);
        QCOMPARE(all.queueSize, 5);
    }

    void assembledSourceCarriesDefinesAndIncludes()
    {
        Scene scene;
        scene.materials = {dielectric(1.5)};
        scene.render.queueSize = 3;
        const std::string source = assembleShader("glsl.frag", featuresFor(scene).defines());
        QVERIFY(source.rfind("#version 410 core\n", 0) == 0); // OpenGL 4.1 core, the tracer's one dialect
        QVERIFY(source.find("#define FEATURE_REFRACTION\n") != std::string::npos);
        QVERIFY(source.find("#define QMAX 3\n") != std::string::npos);
        QVERIFY(source.find("#define FEATURE_LOCAL\n") == std::string::npos);
        // The include lines are replaced by the functions of the design document.
        QVERIFY(!QString::fromStdString(source).contains(
            QRegularExpression(QStringLiteral("^\\s*#include"), QRegularExpression::MultilineOption)));
        for (const char *function : {"line_sphere_intersection", "line_plane_intersection", "next_intersection",
                 "light_intersection", "float refraction("})
            QVERIFY2(source.find(function) != std::string::npos, function);
    }

    // tableAllows states the table's dependencies apart from its rules: every program the
    // renderer compiles for the sample and the invariant scenes (specialised, baseline,
    // each effect off) must be a set it allows.
    void tableAllowsEveryProgramOfTheScenes()
    {
        int programs = 0;
        for (const QString &folder : {test::scenesDir(), test::testDataDir() + QStringLiteral("/invariants")}) {
            for (const QFileInfo &file : QDir(folder).entryInfoList({QStringLiteral("*.json")}, QDir::Files)) {
                const Scene scene = loadSceneFile(file.filePath().toStdString());
                for (const ShaderFeatures &chosen : {featuresFor(scene), allFeatures(scene)}) {
                    QVERIFY2(tableAllows(chosen), qPrintable(file.fileName()));
                    for (const std::string &effect : effectNames()) {
                        Effects effects;
                        switchEffectOff(effects, effect);
                        QVERIFY2(tableAllows(withEffects(chosen, effects)), qPrintable(file.fileName()));
                        ++programs;
                    }
                }
            }
        }
        qInfo("%d programs allowed", programs);
        QVERIFY(programs >= 12 * 2 * 4);
    }

    void tableRefusesSetsNoSceneCallsFor()
    {
        Scene scene;
        scene.materials = {phong(0.5)};
        scene.spheres = {{{0, 0, 0}, 1, 0}};
        scene.lights = {{}};
        const ShaderFeatures base = featuresFor(scene);
        QVERIFY(tableAllows(base));
        const auto refused = [&](void (*change)(ShaderFeatures &)) {
            ShaderFeatures f = base;
            change(f);
            return !tableAllows(f);
        };
        QVERIFY(refused([](ShaderFeatures &f) { f.local = false; })); // shadows without local shading
        QVERIFY(refused([](ShaderFeatures &f) {
            f.transport = false; // refraction without the ray queue
            f.refraction = true;
        }));
        QVERIFY(refused([](ShaderFeatures &f) { f.planeTextures = true; })); // and no planes, no `textures`
        QVERIFY(refused([](ShaderFeatures &f) { f.textures = true; })); // no kind textured
        QVERIFY(refused([](ShaderFeatures &f) { f.triangles = true; })); // without their hierarchy
        QVERIFY(refused([](ShaderFeatures &f) { f.sphereHierarchy = true; })); // and not `hierarchy`
        QVERIFY(refused([](ShaderFeatures &f) {
            f.shadows = false; // soft shadows without shadow rays
            f.softShadows = true;
        }));
    }

    void glslVersionIsTheFirstLine()
    {
        for (const int version : glslVersions()) {
            const std::string source = assembleShader("glsl.frag", "", version);
            QVERIFY(source.rfind("#version " + std::to_string(version) + " core\n", 0) == 0);
        }
        QCOMPARE(glslVersions().front(), tracerGlslVersion);
    }

    void unknownShaderFileIsAnError()
    {
        QVERIFY_EXCEPTION_THROWN(assembleShader("missing.glsl", ""), ShaderSourceError);
    }
};

QTEST_GUILESS_MAIN(ShaderFeaturesTest)
#include "test_shader_features.moc"
