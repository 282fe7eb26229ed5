// Tests for app/bench's PovRayExport and PovRayRun: an exported scene parses in POV-Ray
// 3.7 and shows what the CPU reference tracer shows where the formats agree — each ball
// where the reference puts it (centroids within a pixel: camera, handedness and field of
// view), and the sky and a textured floor where the reference puts them (face
// orientation of OpenGL's table 8.19, the plane's (u, v) mapping); a mesh2 (a generated
// icosphere) covers what the reference's analytic sphere of its radius covers, and a
// rotated box under POV-Ray's matrix what the reference's transformed box covers. The
// trace time is read from POV-Ray's statistics.
//
// The render checks need the povray program (Debian package povray, installed by
// .ci/install-deps, found on PATH or as $RAYTRACE_POVRAY); without it the test fails
// rather than skip, so a machine that lost it does not pass unseen. Images stay in
// build/test-output/test_povray_export/ for a person to look at.
#include "bench/PovRayExport.h"
#include "bench/PovRayRun.h"
#include "image/ImageCompare.h"
#include "image/ImageFile.h"
#include "meshgen/Icosphere.h"
#include "reference/ReferenceTracer.h"
#include "scene/SceneLoader.h"
#include "support/TestSupport.h"

#include <QDir>
#include <QtTest>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/vec2.hpp>

#include <functional>

using namespace rt;

namespace {

constexpr int width = 160, height = 120;

// Two Phong balls, red up right and blue down left of the view's centre, on black.
const char *twoBalls = R"({
  "version": 1,
  "camera": { "position": [0, 2, 8], "target": [0, 0.8, 0], "up": [0, 1, 0], "fov_y": 45 },
  "ambient": [0.2, 0.2, 0.2],
  "lights": [ { "position": [4, 6, 4] } ],
  "materials": {
    "red":  { "phong_factor": 1, "eta": 0, "ambient": [0.3, 0, 0], "diffuse": [0.9, 0, 0] },
    "blue": { "phong_factor": 1, "eta": 0, "ambient": [0, 0, 0.3], "diffuse": [0, 0, 0.9] }
  },
  "spheres": [
    { "center": [1.6, 1.5, -1], "radius": 0.6, "material": "red" },
    { "center": [-1.4, 0.3, 1.5], "radius": 0.35, "material": "blue" }
  ]
})";

// The orientation sky seen across three faces' corner, and a checker floor below lit
// from above (diffuse only: POV-Ray would also tint an ambient term with the texture).
const char *skyAndFloor = R"({
  "version": 1,
  "camera": { "position": [0, 1, 0], "target": [1, 1.3, -1], "up": [0, 1, 0], "fov_y": 90 },
  "skybox": "orientation",
  "lights": [ { "position": [1, 40, -1] } ],
  "materials": {
    "floor": { "phong_factor": 1, "eta": 0, "texture": "textures/checker.png" }
  },
  "planes": [ { "point": [-1, 0, 1], "width": [4, 0, 0], "height": [0, 0, -4], "material": "floor" } ]
})";

// A green Phong ball up right (the reference's analytic sphere; a mesh in its place for
// POV-Ray) and a blue box down left, turned 30 degrees about y and 20 about x.
const char *ballAndTurnedBox = R"({
  "version": 1,
  "camera": { "position": [0, 2, 8], "target": [0, 0.8, 0], "up": [0, 1, 0], "fov_y": 45 },
  "ambient": [0.2, 0.2, 0.2],
  "lights": [ { "position": [4, 6, 4] } ],
  "materials": {
    "green": { "phong_factor": 1, "eta": 0, "ambient": [0, 0.3, 0], "diffuse": [0, 0.9, 0] },
    "blue":  { "phong_factor": 1, "eta": 0, "ambient": [0, 0, 0.3], "diffuse": [0, 0, 0.9] }
  },
  "spheres": [ { "center": [1.3, 1.4, -0.5], "radius": 0.8, "material": "green" } ],
  "boxes": [ { "min": [-0.5, -0.5, -0.5], "max": [0.5, 0.5, 0.5], "material": "blue" } ]
})";

Scene parse(const char *json, const char *name)
{
    return parseScene(QByteArray(json), name, test::scenesDir().toStdString());
}

// The centroid of the pixels where select holds, and how many there are.
struct Centroid {
    glm::dvec2 at {0.0};
    int pixels = 0;
};
Centroid centroid(const Image &image, const std::function<bool(const glm::vec3 &)> &select)
{
    Centroid c;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            if (select(image.at(x, y))) {
                c.at += glm::dvec2(x + 0.5, y + 0.5);
                ++c.pixels;
            }
        }
    }
    if (c.pixels > 0)
        c.at /= static_cast<double>(c.pixels);
    return c;
}

// The scene with its sphere replaced by the unit icosphere of level 5 (20 480 triangles,
// smooth normals) scaled to the sphere's radius: one Mesh, its triangles in world
// coordinates as the loader would give them.
Scene withSphereAsMesh(Scene scene)
{
    const Sphere sphere = scene.spheres.front();
    scene.spheres.clear();
    const GeneratedMesh icosahedral = icosphere(5);
    Mesh mesh;
    mesh.file = "icosphere-5.obj";
    mesh.material = sphere.material;
    mesh.transform.linear = glm::dmat3(sphere.radius);
    mesh.transform.translation = sphere.center;
    mesh.triangleCount = static_cast<int>(icosahedral.faces.size());
    for (const auto &face : icosahedral.faces) {
        Triangle triangle;
        for (std::size_t k = 0; k < 3; ++k) {
            triangle.vertices[k]
                = transformPoint(mesh.transform, icosahedral.positions[static_cast<std::size_t>(face[k].position)]);
            triangle.normals[k] = icosahedral.normals[static_cast<std::size_t>(face[k].normal)];
        }
        scene.triangles.push_back(triangle);
    }
    scene.meshes.push_back(mesh);
    return scene;
}

// The box turned 30 degrees about y, then 20 about x, and moved down left.
void turnBox(Scene &scene)
{
    Transform turn;
    turn.linear = glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(20.0), glm::dvec3(1, 0, 0))
        * glm::rotate(glm::dmat4(1.0), glm::radians(30.0), glm::dvec3(0, 1, 0)));
    turn.translation = glm::dvec3(-1.4, 0.4, 1.0);
    scene.boxes.front().transform = turn;
}

bool reddish(const glm::vec3 &c)
{
    return c.r > 0.1f && c.r > 4.0f * c.b && c.r > 4.0f * c.g;
}
bool bluish(const glm::vec3 &c)
{
    return c.b > 0.1f && c.b > 4.0f * c.r && c.b > 4.0f * c.g;
}
bool greenish(const glm::vec3 &c)
{
    return c.g > 0.1f && c.g > 4.0f * c.r && c.g > 4.0f * c.b;
}

// The pixels select picks in ours and in theirs: their centroids within maxDistance
// pixels, their numbers within maxCountShare of ours.
void verifySameCoverage(const char *what, const Image &ours, const Image &theirs,
    const std::function<bool(const glm::vec3 &)> &select, double maxDistance, double maxCountShare)
{
    const Centroid a = centroid(ours, select), b = centroid(theirs, select);
    const double distance = glm::length(a.at - b.at);
    qInfo("%s: reference (%.2f, %.2f) from %d pixels, POV-Ray (%.2f, %.2f) from %d: %.2f px apart", what, a.at.x,
        a.at.y, a.pixels, b.at.x, b.at.y, b.pixels, distance);
    QVERIFY(a.pixels > 50);
    QVERIFY2(std::abs(a.pixels - b.pixels) <= maxCountShare * a.pixels, "the covered area differs");
    QVERIFY2(distance < maxDistance, what);
}

} // namespace

class PovRayExportTest : public QObject {
    Q_OBJECT

    std::string m_povRay;

    // Exports scene, renders it with POV-Ray at width x height, reads the image back.
    Image renderWithPovRay(const Scene &scene, const QString &name)
    {
        const std::string dir = test::outputDir().toStdString();
        const std::string pov = writePovRayScene(povRayScene(scene, width, height), dir, name.toStdString());
        const std::string png = QDir(test::outputDir()).filePath(name + QStringLiteral("-povray.png")).toStdString();
        const PovRayResult result = runPovRay(m_povRay, pov, png, width, height, 2);
        if (!result.ok)
            qFatal("%s", result.error.c_str());
        qInfo("%s: POV-Ray traced it in %.1f ms", qPrintable(name), result.traceMs);
        return readImage(png, width);
    }

private slots:
    void initTestCase()
    {
        m_povRay = findPovRay();
        QVERIFY2(!m_povRay.empty(), "povray is not installed (Debian package povray; .ci/install-deps installs it)");
    }

    void traceTimeIsReadFromPovRaysStatistics()
    {
        const std::string statistics = "Render Time:\n"
                                       "  Photon Time:      No photons\n"
                                       "  Radiosity Time:   No radiosity\n"
                                       "  Trace Time:       0 hours  0 minutes  1 seconds (1.234 seconds)\n"
                                       "              using 2 thread(s) with 2.410 CPU-seconds total\n";
        const auto ms = parseTraceTimeMs(statistics);
        QVERIFY(ms.has_value());
        QCOMPARE(*ms, 1234.0);
        // The parse time above it is not the trace time; no trace line, no time.
        QVERIFY(!parseTraceTimeMs("  Parse Time:       0 hours  0 minutes  0 seconds (0.012 seconds)\n").has_value());
    }

    void exportNamesEveryObjectAndTheDepth()
    {
        const Scene scene = parse(twoBalls, "two_balls.json");
        const PovRayScene pov = povRayScene(scene, width, height);
        QVERIFY(QString::fromStdString(pov.sdl).count(QStringLiteral("sphere {")) == 2);
        // max_depth 8 (the default): the primary ray and eight more levels.
        QVERIFY(pov.sdl.find("max_trace_level 9") != std::string::npos);
        QVERIFY(pov.images.empty());
        const PovRayScene sky = povRayScene(parse(skyAndFloor, "sky.json"), width, height);
        QCOMPARE(sky.images.size(), std::size_t(7)); // six faces and the checker
    }

    void ballsSitWhereTheReferencePutsThem()
    {
        const Scene scene = parse(twoBalls, "two_balls.json");
        const Image ours = renderReference(scene, width, height);
        writeImage((test::outputDir() + QStringLiteral("/two_balls-reference.png")).toStdString(), ours);
        const Image theirs = renderWithPovRay(scene, QStringLiteral("two_balls"));
        for (const auto &[colour, select] : {std::pair {"red ball", &reddish}, std::pair {"blue ball", &bluish}})
            verifySameCoverage(colour, ours, theirs, select, 1.0, 0.1);
    }

    void exportWritesAMeshAsMesh2AndATransformedBoxWithItsMatrix()
    {
        Scene scene = withSphereAsMesh(parse(ballAndTurnedBox, "ball_and_box.json"));
        turnBox(scene);
        const PovRayScene pov = povRayScene(scene, width, height);
        QCOMPARE(QString::fromStdString(pov.sdl).count(QStringLiteral("mesh2 {")), 1);
        QVERIFY(pov.sdl.find("face_indices { 20480,") != std::string::npos);
        QVERIFY(pov.sdl.find("normal_vectors {") != std::string::npos);
        QVERIFY(pov.sdl.find("uv_vectors {") != std::string::npos);
        QCOMPARE(QString::fromStdString(pov.sdl).count(QStringLiteral("box {")), 1);
        // The box in its own coordinates, then the images of x, y and z and the translation.
        const std::size_t box = pov.sdl.find("box { <-0.5, -0.5, -0.5>, <0.5, 0.5, 0.5> material {");
        QVERIFY(box != std::string::npos);
        QVERIFY(pov.sdl.find("} matrix <0.86602540378443871, ", box) < pov.sdl.find('\n', box));
    }

    void meshAndTurnedBoxCoverWhatTheReferencesShapesCover()
    {
        Scene scene = parse(ballAndTurnedBox, "ball_and_box.json");
        turnBox(scene);
        const Image ours = renderReference(scene, width, height);
        writeImage((test::outputDir() + QStringLiteral("/ball_and_box-reference.png")).toStdString(), ours);
        const Image theirs = renderWithPovRay(withSphereAsMesh(scene), QStringLiteral("ball_and_box"));
        // The icosphere is inscribed in the sphere: its silhouette is smaller by the
        // flattening of its edges, about 2.5e-4 of the radius at level 5, far below a pixel.
        // Edge pixels may go either way (the two tracers' sample positions and
        // anti-aliasing differ): 2 % of the area, a third of a pixel for the centroid.
        verifySameCoverage("green mesh ball", ours, theirs, greenish, 0.35, 0.02);
        verifySameCoverage("blue turned box", ours, theirs, bluish, 0.35, 0.02);
    }

    void skyAndFloorTextureMatchTheReference()
    {
        const Scene scene = parse(skyAndFloor, "sky_and_floor.json");
        const Image ours = renderReference(scene, width, height);
        const Image theirs = renderWithPovRay(scene, QStringLiteral("sky_and_floor"));
        // Both filter bilinearly, but not at the same texel offsets: the checker's and the
        // grid lines' edges may differ by a texel. A wrong face or a mirrored one differs
        // over most of the picture.
        const ImageDifference difference = compareImages(theirs, ours, 0.1);
        qInfo("sky and floor: RMSE %.4f, %.2f %% of pixels off by more than 0.1", difference.rmse,
            100.0 * difference.fractionOver);
        if (difference.fractionOver >= 0.01)
            QFAIL(qPrintable(QStringLiteral("POV-Ray's sky or floor differs; images in ")
                + test::saveFailedComparison(QStringLiteral("sky_and_floor"), theirs, ours)));
        writeImage((test::outputDir() + QStringLiteral("/sky_and_floor-reference.png")).toStdString(), ours);
    }
};

QTEST_GUILESS_MAIN(PovRayExportTest)
#include "test_povray_export.moc"
