// Tests for app/reference/ReferenceTracer: whole images of small scenes built in C++, each
// against what the contract (docs/scene-format.md) and the conventions
// (docs/tracing-conventions.md) say it must show, worked out here by hand.
#include "image/ImageCompare.h"
#include "reference/ReferenceTracer.h"
#include "reference/SkyboxLookup.h"
#include "reference/TextureLookup.h"
#include "support/TestMeshes.h"
#include "support/TestSupport.h"

#include <QtTest>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <functional>

using namespace rt;

namespace {

// Float images hold the double results to ~6e-8 relative; 1e-6 leaves room for that and
// for the last-bit differences between the test's formulas and the tracer's.
constexpr double pixelTolerance = 1e-6;

// ---- scene building -------------------------------------------------------------------

// A direction-coloured sky: every texel holds 0.5 + 0.5 d for the direction d of its
// centre by table 8.19 (as the contract tells a generator to paint one), so the sky
// varies smoothly and no two directions far apart look alike.
CubeMap directionalSky(int size)
{
    return test::paintedSky(size, [](const glm::dvec3 &d) { return 0.5 + 0.5 * d; });
}

// Camera on +Z looking at the origin, 45 degrees, a direction-coloured sky, no objects.
Scene skyScene()
{
    Scene scene;
    scene.fileName = "test";
    scene.camera.position = {0, 0, 5};
    scene.camera.target = {0, 0, 0};
    scene.skybox = directionalSky(8);
    return scene;
}

int addMaterial(Scene &scene, const Material &material)
{
    scene.materials.push_back(material);
    return static_cast<int>(scene.materials.size()) - 1;
}

Material transport(double eta)
{
    Material m;
    m.phongFactor = 0.0;
    m.eta = eta;
    return m;
}

Material chalk(double phongFactor)
{
    Material m;
    m.phongFactor = phongFactor;
    m.ambient = {0.2, 0.1, 0.05};
    m.diffuse = {0.6, 0.5, 0.4};
    m.specular = {0.3, 0.35, 0.4};
    m.shininess = 16;
    return m;
}

// 2 x 2 texels of four colours (red, green in row 0; blue, white in row 1), so that a u
// or v read the wrong way round, or the two swapped, shows as another colour.
Image fourColourTexture()
{
    Image texture(2, 2);
    texture.set(0, 0, {1, 0, 0});
    texture.set(1, 0, {0, 1, 0});
    texture.set(0, 1, {0, 0, 1});
    texture.set(1, 1, {1, 1, 1});
    return texture;
}

Light pointLight(const glm::dvec3 &position, const glm::dvec3 &color)
{
    Light light;
    light.position = position;
    light.color = color;
    return light;
}

// The unit sphere at the origin.
void addUnitSphere(Scene &scene, int material)
{
    scene.spheres.push_back({glm::dvec3(0.0), 1.0, material});
}

// ---- the contract's formulas, restated ------------------------------------------------

// Camera, pixel (i, j) at sub-pixel (ox, oy): normalize(x R + y U + F).
glm::dvec3 cameraDirection(const Camera &camera, int width, int height, int i, int j, double ox = 0.5, double oy = 0.5)
{
    const glm::dvec3 f = glm::normalize(camera.target - camera.position);
    const glm::dvec3 r = glm::normalize(glm::cross(f, camera.up));
    const glm::dvec3 u = glm::cross(r, f);
    const double tanHalf = std::tan(glm::radians(camera.fovYDegrees) / 2.0);
    const double x = (2.0 * (i + ox) / width - 1.0) * (double(width) / height) * tanHalf;
    const double y = (1.0 - 2.0 * (j + oy) / height) * tanHalf;
    return glm::normalize(x * r + y * u + f);
}

// The local term at P with normal N (toward the viewer) seen along D, V per light given.
glm::dvec3 phongTerm(const Scene &scene, const Material &m, const glm::dvec3 &diffuse, const glm::dvec3 &p,
    const glm::dvec3 &n, const glm::dvec3 &d, const std::function<double(const Light &)> &visibility)
{
    glm::dvec3 sum = m.ambient * scene.ambient;
    for (const Light &light : scene.lights) {
        const glm::dvec3 l = glm::normalize(light.position - p);
        if (glm::dot(n, l) <= 0.0)
            continue;
        const glm::dvec3 h = glm::normalize(l - d);
        sum += visibility(light) * light.color
            * (diffuse * glm::dot(n, l) + m.specular * std::pow(std::max(0.0, glm::dot(n, h)), m.shininess));
    }
    return m.phongFactor * sum;
}

double fullyVisible(const Light &)
{
    return 1.0;
}

// Where the ray from O along unit D meets the unit sphere at the origin from outside.
std::optional<double> unitSphereHit(const glm::dvec3 &o, const glm::dvec3 &d)
{
    const double b = glm::dot(o, d), c = glm::dot(o, o) - 1.0;
    if (b * b - c < 0.0)
        return std::nullopt;
    return -b - std::sqrt(b * b - c);
}

// ---- image checks ---------------------------------------------------------------------

// An image of one expected colour per pixel.
Image expectedImage(int width, int height, const std::function<glm::dvec3(int, int)> &colour)
{
    Image image(width, height);
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i)
            image.set(i, j, glm::vec3(colour(i, j)));
    return image;
}

// Compares, prints what was compared, and on failure saves the three images.
bool matches(const QString &name, const Image &rendered, const Image &expected, double tolerance)
{
    const ImageDifference d = compareImages(rendered, expected, tolerance);
    qInfo("%s: %s", qPrintable(name), d.summary().c_str());
    const bool ok = d.nonFinite == 0 && d.fractionOver == 0.0;
    if (!ok)
        qWarning("images saved in %s", qPrintable(test::saveFailedComparison(name, rendered, expected)));
    return ok;
}

glm::dvec3 pixel(const Image &image, int i, int j)
{
    return glm::dvec3(image.at(i, j));
}

bool near(const glm::dvec3 &a, const glm::dvec3 &b, double tolerance = pixelTolerance)
{
    return glm::length(a - b) < tolerance;
}

QString describe(const glm::dvec3 &v)
{
    return QStringLiteral("(%1, %2, %3)").arg(v.x, 0, 'g', 9).arg(v.y, 0, 'g', 9).arg(v.z, 0, 'g', 9);
}

// ---- meshes and transforms ------------------------------------------------------------

Triangle triangleOf(const glm::dvec3 &a, const glm::dvec3 &b, const glm::dvec3 &c)
{
    Triangle triangle;
    triangle.vertices = {a, b, c};
    const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
    triangle.normals = {n, n, n};
    return triangle;
}

// Rotations counter-clockwise looking down the axis toward the origin (glm is column-major).
glm::dmat3 rotationX(double degrees)
{
    const double c = std::cos(glm::radians(degrees)), s = std::sin(glm::radians(degrees));
    return glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, c, s), glm::dvec3(0, -s, c));
}

glm::dmat3 rotationY(double degrees)
{
    const double c = std::cos(glm::radians(degrees)), s = std::sin(glm::radians(degrees));
    return glm::dmat3(glm::dvec3(c, 0, -s), glm::dvec3(0, 1, 0), glm::dvec3(s, 0, c));
}

// The pixel whose centre's ray passes nearest the world point p (the camera formula inverted).
glm::ivec2 pixelOf(const Camera &camera, int width, int height, const glm::dvec3 &p)
{
    const glm::dvec3 f = glm::normalize(camera.target - camera.position);
    const glm::dvec3 r = glm::normalize(glm::cross(f, camera.up));
    const glm::dvec3 u = glm::cross(r, f);
    const glm::dvec3 q = p - camera.position;
    const double tanHalf = std::tan(glm::radians(camera.fovYDegrees) / 2.0);
    const double x = glm::dot(q, r) / glm::dot(q, f) / (tanHalf * width / height);
    const double y = glm::dot(q, u) / glm::dot(q, f) / tanHalf;
    return {
        static_cast<int>(std::floor((x + 1.0) * width / 2.0)), static_cast<int>(std::floor((1.0 - y) * height / 2.0))};
}

// Fresnel and Snell for unit d meeting unit n turned against it, relative index eta (§5.5):
// kr, and the refracted direction unless totally reflected.
struct Interface {
    double kr;
    std::optional<glm::dvec3> refracted;
};

Interface dielectric(const glm::dvec3 &d, const glm::dvec3 &n, double eta)
{
    const double cosI = -glm::dot(n, d);
    const double sin2T = (1.0 - cosI * cosI) / (eta * eta);
    if (sin2T >= 1.0)
        return {1.0, std::nullopt};
    const double cosT = std::sqrt(1.0 - sin2T);
    const double rs = (cosI - eta * cosT) / (cosI + eta * cosT);
    const double rp = (eta * cosI - cosT) / (eta * cosI + cosT);
    return {(rs * rs + rp * rp) / 2.0, glm::normalize(d / eta + (cosI / eta - cosT) * n)};
}

} // namespace

class ReferenceTracerTest : public QObject {
    Q_OBJECT
private slots:
    void phongLitPlaneMatchesTheFormula()
    {
        // A plane z = 0 filling the view, two point lights, phong_factor 0.7 of a mirror
        // whose reflected rays go to a black sky: every pixel is 0.7 times the local term.
        Scene scene = skyScene();
        scene.skybox.reset();
        scene.ambient = {0.5, 0.4, 0.3};
        Material m = chalk(0.7);
        m.eta = 0.0;
        const int material = addMaterial(scene, m);
        scene.planes.push_back({{-10, -10, 0}, {20, 0, 0}, {0, 20, 0}, material});
        scene.lights = {pointLight({1, 2, 4}, {1, 0.9, 0.8}), pointLight({-3, 1, 2}, {0.2, 0.3, 0.4})};
        const int w = 48, h = 32;
        const Image rendered = renderReference(scene, w, h);
        const Image expected = expectedImage(w, h, [&](int i, int j) {
            const glm::dvec3 d = cameraDirection(scene.camera, w, h, i, j);
            const glm::dvec3 p = scene.camera.position + (-scene.camera.position.z / d.z) * d;
            return phongTerm(scene, m, m.diffuse, p, {0, 0, 1}, d, fullyVisible);
        });
        QVERIFY(matches("phong-plane", rendered, expected, pixelTolerance));
    }

    void texturedPlaneReadsDiffuseFromTheTexture()
    {
        // A 2 x 2 texture over the plane: the diffuse colour at P = point + u w + v h is the
        // texture's bilinear colour at (u, v); ambient and specular stay the material's.
        Scene scene = skyScene();
        scene.ambient = {0.3, 0.3, 0.3};
        const Image texture = fourColourTexture();
        scene.textures.push_back(texture);
        Material m = chalk(1.0);
        m.texture = 0;
        const int material = addMaterial(scene, m);
        const glm::dvec3 corner(-3, -2, 0), width(6, 0, 0), height(0, 4, 0);
        scene.planes.push_back({corner, width, height, material});
        scene.lights = {pointLight({0.5, 1, 3}, {1, 1, 1})};
        const int w = 32, h = 24;
        const Image rendered = renderReference(scene, w, h);
        const Image expected = expectedImage(w, h, [&](int i, int j) {
            const glm::dvec3 d = cameraDirection(scene.camera, w, h, i, j);
            const glm::dvec3 p = scene.camera.position + (-scene.camera.position.z / d.z) * d;
            const double u = (p.x - corner.x) / width.x, v = (p.y - corner.y) / height.y;
            if (u < 0.0 || u > 1.0 || v < 0.0 || v > 1.0)
                return reference::skyboxLookup(scene.skybox, d);
            const glm::dvec3 diffuse = reference::textureLookup(texture, {u, v});
            return phongTerm(scene, m, diffuse, p, {0, 0, 1}, d, fullyVisible);
        });
        QVERIFY(matches("textured-plane", rendered, expected, pixelTolerance));
    }

    void boxFrontFaceIsLitHeadOn()
    {
        // A cube around the origin, light at the camera: the centre pixel sees the +Z face
        // at N.L = N.H = 1, ambient + diffuse + specular in full.
        Scene scene = skyScene();
        scene.ambient = {0.5, 0.5, 0.5};
        const Material m = chalk(1.0);
        scene.boxes.push_back({{-1, -1, -1}, {1, 1, 1}, addMaterial(scene, m)});
        scene.lights = {pointLight(scene.camera.position, {1, 1, 1})};
        const Image rendered = renderReference(scene, 33, 33);
        const glm::dvec3 expected = m.ambient * scene.ambient + m.diffuse + m.specular;
        QVERIFY2(near(pixel(rendered, 16, 16), expected), qPrintable(describe(pixel(rendered, 16, 16))));
        QCOMPARE(countNonFinite(rendered), 0LL);
    }

    void skyOnlySceneIsTheSkyboxLookup()
    {
        const Scene scene = skyScene();
        const int w = 40, h = 30;
        const Image rendered = renderReference(scene, w, h);
        const Image expected = expectedImage(w, h, [&](int i, int j) {
            return reference::skyboxLookup(*scene.skybox, cameraDirection(scene.camera, w, h, i, j));
        });
        QVERIFY(matches("sky-only", rendered, expected, pixelTolerance));
    }

    void pixelIsTheMeanOfItsLatticeSamples()
    {
        // samples_per_pixel 4: offsets ((k + 0.5)/4, fract(0.5 + k 0.618...)), plain mean.
        Scene scene = skyScene();
        scene.render.samplesPerPixel = 4;
        const int w = 16, h = 12;
        const Image rendered = renderReference(scene, w, h);
        const Image expected = expectedImage(w, h, [&](int i, int j) {
            glm::dvec3 sum(0.0);
            for (int k = 0; k < 4; ++k) {
                const double oy = 0.5 + k * 0.6180339887498949;
                const glm::dvec3 d = cameraDirection(scene.camera, w, h, i, j, (k + 0.5) / 4.0, oy - std::floor(oy));
                sum += reference::skyboxLookup(*scene.skybox, d);
            }
            return sum / 4.0;
        });
        QVERIFY(matches("four-samples", rendered, expected, pixelTolerance));
    }

    void indexOneSphereIsInvisible()
    {
        // eta = 1, phong_factor 0: no reflection, no bending; the picture is the sky's.
        Scene scene = skyScene();
        addUnitSphere(scene, addMaterial(scene, transport(1.0)));
        const int w = 48, h = 36;
        ReferenceStats stats;
        const Image rendered = renderReference(scene, w, h, 0, &stats);
        const Image sky = renderReference(skyScene(), w, h);
        QVERIFY(matches("invisible-sphere", rendered, sky, pixelTolerance));
        QVERIFY(stats.raysTraced > w * h); // the sphere was there to be crossed
    }

    void mirrorSphereReflectsTheSky()
    {
        // A mirror ball: the centre pixel's ray comes straight back along +Z and reads the
        // sky there exactly; every other pixel on the ball shows the sky along the mirror
        // direction of its ray about the ball's normal, and the rest is plain sky.
        Scene scene = skyScene();
        addUnitSphere(scene, addMaterial(scene, transport(0.0)));
        const int w = 33, h = 33;
        const Image rendered = renderReference(scene, w, h);
        QCOMPARE(rendered.at(16, 16), glm::vec3(reference::skyboxLookup(*scene.skybox, {0, 0, 1})));
        const Image expected = expectedImage(w, h, [&](int i, int j) {
            const glm::dvec3 d = cameraDirection(scene.camera, w, h, i, j);
            const std::optional<double> t = unitSphereHit(scene.camera.position, d);
            if (!t)
                return reference::skyboxLookup(*scene.skybox, d);
            const glm::dvec3 n = scene.camera.position + *t * d;
            return reference::skyboxLookup(*scene.skybox, d - 2.0 * glm::dot(d, n) * n);
        });
        QVERIFY(matches("mirror-sphere", rendered, expected, 1e-5));
    }

    void maxDepthZeroKeepsOnlyThePrimaryRays()
    {
        // max_depth 0: the ball's reflected rays (depth 1) are dropped and it turns black,
        // one dropped ray per pixel on it; with max_depth 1 they are all traced.
        Scene scene = skyScene();
        addUnitSphere(scene, addMaterial(scene, transport(0.0)));
        const int w = 33, h = 33;
        int ballPixels = 0;
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i)
                ballPixels += unitSphereHit(scene.camera.position, cameraDirection(scene.camera, w, h, i, j)) ? 1 : 0;

        scene.render.maxDepth = 0;
        ReferenceStats shallow;
        const Image black = renderReference(scene, w, h, 0, &shallow);
        scene.render.maxDepth = 1;
        ReferenceStats deep;
        const Image reflected = renderReference(scene, w, h, 0, &deep);

        qInfo("%d ball pixels; depth 0: %lld traced, %lld dropped; depth 1: %lld traced, %lld dropped", ballPixels,
            shallow.raysTraced, shallow.raysDropped, deep.raysTraced, deep.raysDropped);
        QCOMPARE(black.at(16, 16), glm::vec3(0.0f));
        QCOMPARE(reflected.at(16, 16), glm::vec3(reference::skyboxLookup(*scene.skybox, {0, 0, 1})));
        QCOMPARE(black.at(0, 0), reflected.at(0, 0));
        QCOMPARE(shallow.raysTraced, static_cast<long long>(w * h));
        QCOMPARE(shallow.raysDropped, static_cast<long long>(ballPixels));
        QCOMPARE(deep.raysTraced, static_cast<long long>(w * h + ballPixels));
        QCOMPARE(deep.raysDropped, 0LL);
    }

    void queueOfOneKeepsOnlyTheStrongestRay()
    {
        // Head-on at the centre pixel kr = ((1 - eta)/(1 + eta))^2. eta = 10: kr = 81/121 >
        // 1/2, the reflected ray wins the one place and the refracted ray is dropped: the
        // pixel is kr sky(+Z). eta = 1.5: kr = 0.04, the refracted ray wins at the front and
        // again at the back (leaving, 1/eta, the same kr): the pixel is (1 - kr)^2 sky(-Z).
        for (const double eta : {10.0, 1.5}) {
            Scene scene = skyScene();
            addUnitSphere(scene, addMaterial(scene, transport(eta)));
            scene.render.queueSize = 1;
            ReferenceStats stats;
            const Image rendered = renderReference(scene, 33, 33, 0, &stats);
            const double kr = std::pow((1.0 - eta) / (1.0 + eta), 2.0);
            const glm::dvec3 expected = eta > 1.5
                ? kr * reference::skyboxLookup(*scene.skybox, {0, 0, 1})
                : (1.0 - kr) * (1.0 - kr) * reference::skyboxLookup(*scene.skybox, {0, 0, -1});
            qInfo("eta %g: centre %s, expected %s, %lld dropped", eta, qPrintable(describe(pixel(rendered, 16, 16))),
                qPrintable(describe(expected)), stats.raysDropped);
            QVERIFY(near(pixel(rendered, 16, 16), expected));
            QVERIFY(stats.raysDropped > 0);
            QCOMPARE(countNonFinite(rendered), 0LL);

            // With room for both, the dropped ray's light is back.
            scene.render.queueSize = 16;
            QVERIFY(!near(pixel(renderReference(scene, 33, 33), 16, 16), expected));
        }
    }

    void pointUnderAnOccluderSeesOnlyAmbient()
    {
        // Ground y = 0, a ball between the origin and a light straight above it. The centre
        // pixel looks exactly at the origin: in shadow it keeps the ambient term alone.
        // "phong" shading has no shadow test and shows the full local term there.
        Scene scene = skyScene();
        scene.camera.position = {0, 1, 6};
        scene.ambient = {0.4, 0.4, 0.4};
        const Material m = chalk(1.0);
        const int ground = addMaterial(scene, m);
        scene.planes.push_back({{-10, 0, 10}, {20, 0, 0}, {0, 0, -20}, ground});
        scene.spheres.push_back({{0, 1, 0}, 0.5, addMaterial(scene, chalk(1.0))});
        scene.lights = {pointLight({0, 3, 0}, {1, 1, 1})};
        const int w = 33, h = 25;

        const Image shadowed = renderReference(scene, w, h);
        QVERIFY2(
            near(pixel(shadowed, 16, 12), m.ambient * scene.ambient), qPrintable(describe(pixel(shadowed, 16, 12))));

        scene.render.shading = Shading::Phong;
        const Image phong = renderReference(scene, w, h);
        const glm::dvec3 d = cameraDirection(scene.camera, w, h, 16, 12);
        const glm::dvec3 lit = phongTerm(scene, m, m.diffuse, glm::dvec3(0.0), {0, 1, 0}, d, fullyVisible);
        QVERIFY2(near(pixel(phong, 16, 12), lit), qPrintable(describe(pixel(phong, 16, 12))));
        QCOMPARE(countNonFinite(shadowed) + countNonFinite(phong), 0LL);
    }

    void phongShadingDrawsOnlyTheFirstHit()
    {
        // "phong" shading: a mirror ball (phong_factor 0) has no local term and no transport:
        // black on the sky, which is unchanged around it.
        Scene scene = skyScene();
        addUnitSphere(scene, addMaterial(scene, transport(0.0)));
        scene.render.shading = Shading::Phong;
        const Image rendered = renderReference(scene, 33, 33);
        QCOMPARE(rendered.at(16, 16), glm::vec3(0.0f));
        QCOMPARE(rendered.at(0, 0), renderReference(skyScene(), 33, 33).at(0, 0));
    }

    void penumbraIsTheShareOfUnblockedLightSamples()
    {
        // A light of radius 0.5 straight above the origin, seen as a disc with basis
        // s = +X, t = -Z (Duff's basis for w = +Y); a half-plane at y = 2 over x > 0 blocks
        // the samples with cos(phi_k) > 0. V is the share of the others, and with no
        // blocker at all the soft light equals a point light exactly (V = 1).
        Scene scene = skyScene();
        scene.camera.position = {0, 1, 6};
        scene.ambient = {0.4, 0.4, 0.4};
        const Material m = chalk(1.0);
        scene.planes.push_back({{-10, 0, 10}, {20, 0, 0}, {0, 0, -20}, addMaterial(scene, m)});
        Light light = pointLight({0, 3, 0}, {1, 1, 1});
        const int w = 33, h = 25;
        scene.lights = {light};
        const Image pointLit = renderReference(scene, w, h);
        light.radius = 0.5;
        light.samples = 16;
        scene.lights = {light};
        const Image softLit = renderReference(scene, w, h);
        QVERIFY(softLit.pixels == pointLit.pixels);

        scene.planes.push_back({{0, 2, -10}, {10, 0, 0}, {0, 0, 20}, addMaterial(scene, chalk(1.0))});
        int unblocked = 0;
        for (int k = 0; k < light.samples; ++k)
            unblocked += std::cos(k * 2.399963229728653) > 0.0 ? 0 : 1;
        const double v = double(unblocked) / light.samples;
        const Image penumbra = renderReference(scene, w, h);
        const glm::dvec3 d = cameraDirection(scene.camera, w, h, 16, 12);
        const glm::dvec3 expected
            = phongTerm(scene, m, m.diffuse, glm::dvec3(0.0), {0, 1, 0}, d, [v](const Light &) { return v; });
        qInfo("V = %d/%d: centre %s, expected %s", unblocked, light.samples,
            qPrintable(describe(pixel(penumbra, 16, 12))), qPrintable(describe(expected)));
        QVERIFY(near(pixel(penumbra, 16, 12), expected));
    }

    void threadCountDoesNotChangeTheImage()
    {
        // Glass, mirror and chalk, a soft light and four samples per pixel: 1 and 2 workers
        // give the same bits and the same statistics.
        Scene scene = skyScene();
        scene.ambient = {0.2, 0.2, 0.2};
        scene.render.samplesPerPixel = 4;
        addUnitSphere(scene, addMaterial(scene, transport(1.5)));
        scene.spheres.push_back({{1.6, 0.3, -0.5}, 0.5, addMaterial(scene, transport(0.0))});
        scene.boxes.push_back({{-2.5, -0.5, -1}, {-1.5, 0.5, 0}, addMaterial(scene, chalk(0.6))});
        scene.planes.push_back({{-10, -1, 10}, {20, 0, 0}, {0, 0, -20}, addMaterial(scene, chalk(1.0))});
        Light light = pointLight({2, 4, 3}, {1, 1, 1});
        light.radius = 0.3;
        light.samples = 8;
        scene.lights = {light};
        ReferenceStats one, two;
        const Image a = renderReference(scene, 32, 24, 1, &one);
        const Image b = renderReference(scene, 32, 24, 2, &two);
        QVERIFY(a.pixels == b.pixels);
        QCOMPARE(one.raysTraced, two.raysTraced);
        QCOMPARE(one.raysDropped, two.raysDropped);
        QCOMPARE(one.maxEnergyError, two.maxEnergyError);
        QCOMPARE(countNonFinite(a), 0LL);
    }

    void glassSceneConservesEnergy()
    {
        // At every mirror and dielectric hit the spawned powers add up to p (1 - phong_factor).
        Scene scene = skyScene();
        addUnitSphere(scene, addMaterial(scene, transport(1.5)));
        scene.spheres.push_back({{0.8, 0.6, 1.2}, 0.3, addMaterial(scene, transport(1.0 / 1.33))});
        scene.boxes.push_back({{-2, -1, -1}, {-1, 0, 0}, addMaterial(scene, transport(2.4))});
        Material tinted = chalk(0.25);
        tinted.eta = 1.2;
        scene.planes.push_back({{-10, -1.5, 10}, {20, 0, 0}, {0, 0, -20}, addMaterial(scene, tinted)});
        scene.lights = {pointLight({2, 4, 3}, {1, 1, 1})};
        scene.render.maxDepth = 12;
        scene.render.queueSize = 64;
        ReferenceStats stats;
        const Image rendered = renderReference(scene, 48, 36, 0, &stats);
        qInfo("%lld rays traced, %lld dropped, worst relative energy error %.3g", stats.raysTraced, stats.raysDropped,
            stats.maxEnergyError);
        QVERIFY(stats.maxEnergyError < 1e-12);
        QVERIFY(stats.raysTraced > 4 * 48 * 36);
        QCOMPARE(countNonFinite(rendered), 0LL);
    }

    // The threadCountDoesNotChangeTheImage scene: glass, mirror, chalk and a soft light.
    static Scene mixedScene()
    {
        Scene scene = skyScene();
        scene.ambient = {0.2, 0.2, 0.2};
        addUnitSphere(scene, addMaterial(scene, transport(1.5)));
        scene.spheres.push_back({{1.6, 0.3, -0.5}, 0.5, addMaterial(scene, transport(0.0))});
        scene.boxes.push_back({{-2.5, -0.5, -1}, {-1.5, 0.5, 0}, addMaterial(scene, chalk(0.6))});
        scene.planes.push_back({{-10, -1, 10}, {20, 0, 0}, {0, 0, -20}, addMaterial(scene, chalk(1.0))});
        Light light = pointLight({2, 4, 3}, {1, 1, 1});
        light.radius = 0.3;
        light.samples = 8;
        scene.lights = {light};
        return scene;
    }

    void effectsOffEqualTheirSceneEquivalents()
    {
        // scene/Effects.h: reflection off is max_depth 0; refraction off is every eta 0.
        const Scene scene = mixedScene();
        const int w = 32, h = 24;
        Effects noReflection;
        noReflection.reflection = false;
        Scene shallow = scene;
        shallow.render.maxDepth = 0;
        QVERIFY(renderReferenceView(scene, FrameView::Shaded, w, h, 2, noReflection).pixels
            == renderReference(shallow, w, h, 2).pixels);
        Effects noRefraction;
        noRefraction.refraction = false;
        Scene mirrors = scene;
        for (Material &m : mirrors.materials)
            m.eta = 0.0;
        QVERIFY(renderReferenceView(scene, FrameView::Shaded, w, h, 2, noRefraction).pixels
            == renderReference(mirrors, w, h, 2).pixels);
        // Every effect on is the plain image.
        QVERIFY(
            renderReferenceView(scene, FrameView::Shaded, w, h, 2).pixels == renderReference(scene, w, h, 2).pixels);
    }

    void shadowsOffSeeEveryLightAndLocalOffAddsNothing()
    {
        // Under the occluder of pointUnderAnOccluderSeesOnlyAmbient: shadows off, the point
        // is lit as "phong" shading lights it (V = 1); local off, it is black.
        Scene scene = skyScene();
        scene.camera.position = {0, 1, 6};
        scene.ambient = {0.4, 0.4, 0.4};
        const int ground = addMaterial(scene, chalk(1.0));
        scene.planes.push_back({{-10, 0, 10}, {20, 0, 0}, {0, 0, -20}, ground});
        scene.spheres.push_back({{0, 1, 0}, 0.5, addMaterial(scene, chalk(1.0))});
        scene.lights = {pointLight({0, 3, 0}, {1, 1, 1})};
        const int w = 33, h = 25;
        Effects noShadows;
        noShadows.shadows = false;
        Scene phong = scene;
        phong.render.shading = Shading::Phong;
        QCOMPARE(renderReferenceView(scene, FrameView::Shaded, w, h, 1, noShadows).at(16, 12),
            renderReference(phong, w, h, 1).at(16, 12));
        Effects noLocal;
        noLocal.local = false;
        QCOMPARE(renderReferenceView(scene, FrameView::Shaded, w, h, 1, noLocal).at(16, 12), glm::vec3(0.0f));
        // No shadow rays either way.
        for (const Effects &effects : {noShadows, noLocal})
            QCOMPARE(renderReferenceView(scene, FrameView::Heatmap, w, h, 1, effects).at(16, 12).g, 0.0f);
    }

    void heatmapCountsEachPixelsRays()
    {
        // A mirror ball before the sky: a pixel on it traces its primary and its reflected
        // ray, one beside it the primary alone; a soft light of 8 samples over a chalk
        // plane: 8 shadow rays where the plane faces it. The counts sum to the tracer's.
        Scene scene = skyScene();
        addUnitSphere(scene, addMaterial(scene, transport(0.0)));
        const int w = 33, h = 33;
        const Image counts = renderReferenceView(scene, FrameView::Heatmap, w, h, 1);
        QCOMPARE(counts.at(16, 16), glm::vec3(2, 0, 2));
        QCOMPARE(counts.at(0, 0), glm::vec3(1, 0, 1));
        ReferenceStats stats;
        renderReference(scene, w, h, 1, &stats);
        double sum = 0;
        for (std::size_t i = 0; i < counts.pixels.size(); i += 3)
            sum += counts.pixels[i];
        QCOMPARE(static_cast<long long>(sum), stats.raysTraced);

        Scene lit = skyScene();
        lit.camera.position = {0, 1, 6};
        lit.planes.push_back({{-10, 0, 10}, {20, 0, 0}, {0, 0, -20}, addMaterial(lit, chalk(1.0))});
        Light light = pointLight({0, 3, 0}, {1, 1, 1});
        light.radius = 0.3;
        light.samples = 8;
        lit.lights = {light};
        QCOMPARE(renderReferenceView(lit, FrameView::Heatmap, 33, 25, 1).at(16, 12), glm::vec3(1, 8, 9));
    }

    void geometryViewsReportThePrimaryHit()
    {
        // The unit ball head-on: at the centre pixel normal +Z, distance |camera| - 1, the
        // object number 1 (the first sphere); the corner sees the sky: zeros.
        Scene scene = skyScene();
        addUnitSphere(scene, addMaterial(scene, chalk(1.0)));
        const int w = 33, h = 33;
        const double distance = glm::length(scene.camera.position) - 1.0;
        QVERIFY(near(pixel(renderReferenceView(scene, FrameView::Normals, w, h, 1), 16, 16), {0, 0, 1}));
        QVERIFY(near(pixel(renderReferenceView(scene, FrameView::Depth, w, h, 1), 16, 16), glm::dvec3(distance)));
        QCOMPARE(renderReferenceView(scene, FrameView::ObjectId, w, h, 1).at(16, 16), glm::vec3(1, 0, 0));
        for (const FrameView view : {FrameView::Normals, FrameView::Depth, FrameView::ObjectId})
            QCOMPARE(renderReferenceView(scene, view, w, h, 1).at(0, 0), glm::vec3(0.0f));
    }

    void awkwardScenesStayFinite()
    {
        // The camera inside a glass ball inside a glass box, a light on a surface, extreme
        // indices, a zero-power ray let through by min_power 0: no NaN or Inf anywhere.
        Scene scene = skyScene();
        scene.camera.position = {0, 0, 0.2};
        scene.ambient = {0.1, 0.1, 0.1};
        scene.render.minPower = 0.0;
        scene.render.samplesPerPixel = 2;
        addUnitSphere(scene, addMaterial(scene, transport(10.0)));
        scene.boxes.push_back({{-3, -3, -3}, {3, 3, 3}, addMaterial(scene, transport(0.1))});
        Material half = chalk(0.5);
        half.eta = 1.0;
        scene.spheres.push_back({{0, -0.5, 0}, 0.25, addMaterial(scene, half)});
        Light onSurface = pointLight({0, 1, 0}, {1, 1, 1});
        onSurface.radius = 0.2;
        onSurface.samples = 4;
        scene.lights = {onSurface, pointLight({0, -0.25, 0}, {1, 1, 1})};
        ReferenceStats stats;
        const Image rendered = renderReference(scene, 24, 18, 0, &stats);
        qInfo("%lld rays traced, %lld dropped", stats.raysTraced, stats.raysDropped);
        QCOMPARE(countNonFinite(rendered), 0LL);
        QVERIFY(stats.maxEnergyError < 1e-12);
    }
    void smoothTriangleShadesWithItsInterpolatedNormal()
    {
        // One triangle in z = 0 facing the camera, a light at the camera. Flat, N_s = N_g = +Z
        // and the centre pixel (looking at the origin) is diffuse + specular in full. Smooth,
        // with vertex normals (-0.6, 0, 0.8), (0.6, 0, 0.8), (0, 0.6, 0.8): the origin is at
        // barycentric (1/4, 1/4, 1/2), N_s = normalize(0, 0.3, 0.8), N_s.L = 0.8 / sqrt(0.73).
        // Every pixel is the local term with that pixel's N_s; the geometric views do not change.
        Scene scene = skyScene();
        scene.skybox.reset();
        Material m = chalk(1.0);
        m.ambient = glm::dvec3(0.0);
        const int material = addMaterial(scene, m);
        const glm::dvec3 v0(-3, -3, 0), v1(3, -3, 0), v2(0, 3, 0);
        test::addMesh(scene, {triangleOf(v0, v1, v2)}, material);
        scene.lights = {pointLight(scene.camera.position, {1, 1, 1})};
        const int w = 33, h = 33;
        const Image flat = renderReference(scene, w, h);
        QVERIFY2(near(pixel(flat, 16, 16), m.diffuse + m.specular), qPrintable(describe(pixel(flat, 16, 16))));

        Scene smooth = scene;
        const std::array<glm::dvec3, 3> normals {
            glm::dvec3(-0.6, 0, 0.8), glm::dvec3(0.6, 0, 0.8), glm::dvec3(0, 0.6, 0.8)};
        Triangle smoothTriangle = smooth.triangles[0];
        smoothTriangle.normals = normals;
        smooth.triangles.set(0, smoothTriangle);
        const Image rendered = renderReference(smooth, w, h);
        const double nDotL = 0.8 / std::sqrt(0.73);
        const glm::dvec3 centre = m.diffuse * nDotL + m.specular * std::pow(nDotL, m.shininess);
        QVERIFY2(near(pixel(rendered, 16, 16), centre), qPrintable(describe(pixel(rendered, 16, 16))));

        const Image expected = expectedImage(w, h, [&](int i, int j) {
            const glm::dvec3 d = cameraDirection(scene.camera, w, h, i, j);
            const glm::dvec3 p = scene.camera.position + (-scene.camera.position.z / d.z) * d;
            // Barycentrics of p: y = 6 b2 - 3, x = 3 (b1 - b0).
            const double b2 = (p.y + 3.0) / 6.0, b1 = ((1.0 - b2) + p.x / 3.0) / 2.0, b0 = 1.0 - b1 - b2;
            if (b0 < 0.0 || b1 < 0.0 || b2 < 0.0)
                return glm::dvec3(0.0);
            const glm::dvec3 n = glm::normalize(b0 * normals[0] + b1 * normals[1] + b2 * normals[2]);
            return phongTerm(scene, m, m.diffuse, p, n, d, fullyVisible);
        });
        QVERIFY(matches("smooth-triangle", rendered, expected, pixelTolerance));
        for (const FrameView view : {FrameView::Normals, FrameView::Depth, FrameView::ObjectId})
            QVERIFY(
                renderReferenceView(smooth, view, w, h, 1).pixels == renderReferenceView(scene, view, w, h, 1).pixels);
    }

    void smoothMirrorTriangleReflectsAboutItsShadingNormal()
    {
        // The smooth triangle of the test above as a mirror under the direction-coloured sky:
        // each pixel on it shows the sky along D reflected about that pixel's N_s (the offset,
        // along N_g, only moves the start of a ray that meets nothing else).
        Scene scene = skyScene();
        const glm::dvec3 v0(-3, -3, 0), v1(3, -3, 0), v2(0, 3, 0);
        Triangle triangle = triangleOf(v0, v1, v2);
        const std::array<glm::dvec3, 3> normals {
            glm::dvec3(-0.6, 0, 0.8), glm::dvec3(0.6, 0, 0.8), glm::dvec3(0, 0.6, 0.8)};
        triangle.normals = normals;
        test::addMesh(scene, {triangle}, addMaterial(scene, transport(0.0)));
        const int w = 40, h = 30;
        const Image rendered = renderReference(scene, w, h);
        const Image expected = expectedImage(w, h, [&](int i, int j) {
            const glm::dvec3 d = cameraDirection(scene.camera, w, h, i, j);
            const glm::dvec3 p = scene.camera.position + (-scene.camera.position.z / d.z) * d;
            const double b2 = (p.y + 3.0) / 6.0, b1 = ((1.0 - b2) + p.x / 3.0) / 2.0, b0 = 1.0 - b1 - b2;
            if (b0 < 0.0 || b1 < 0.0 || b2 < 0.0)
                return reference::skyboxLookup(*scene.skybox, d);
            const glm::dvec3 n = glm::normalize(b0 * normals[0] + b1 * normals[1] + b2 * normals[2]);
            return reference::skyboxLookup(*scene.skybox, d - 2.0 * glm::dot(d, n) * n);
        });
        QVERIFY(matches("smooth-mirror-triangle", rendered, expected, 1e-5));
    }

    void glassSeenBehindItsShadingNormalReflectsEverything()
    {
        // A glass triangle in z = 0 (N_g = +Z) whose vertex normals all lean over to
        // n = normalize(1, 0, 0.1), seen from (-5, 0, 1): the centre pixel's D = normalize(5, 0, -1)
        // arrives on N_g's front but behind n (D.n > 0). Fresnel's cos(theta_i) clamps to 0,
        // kr = 1: the pixel is the sky along D reflected about n, which points below the
        // surface and starts on its far side, with nothing there to meet.
        Scene scene = skyScene();
        scene.camera.position = {-5, 0, 1};
        Triangle triangle = triangleOf({-10, -10, 0}, {10, -10, 0}, {0, 10, 0});
        const glm::dvec3 n = glm::normalize(glm::dvec3(1, 0, 0.1));
        triangle.normals = {n, n, n};
        test::addMesh(scene, {triangle}, addMaterial(scene, transport(1.5)));
        const Image rendered = renderReference(scene, 33, 33);
        const glm::dvec3 d = glm::normalize(glm::dvec3(5, 0, -1));
        const glm::dvec3 reflected = d - 2.0 * glm::dot(d, n) * n;
        QVERIFY(glm::dot(d, n) > 0.0 && reflected.z < 0.0);
        const glm::dvec3 expected = reference::skyboxLookup(*scene.skybox, reflected);
        QVERIFY2(near(pixel(rendered, 16, 16), expected),
            qPrintable(describe(pixel(rendered, 16, 16)) + " against " + describe(expected)));
    }

    void rotatedBoxMatchesItsSlabsInItsOwnFrame()
    {
        // A cube [-1, 1]^3 turned 35 degrees about Y, then 20 about X, and moved. Each pixel's
        // ray, taken into the cube's own frame (R^T (o - T), R^T d), meets the slabs
        // |x|, |y|, |z| <= 1 at the depth the depth view shows, on the face whose normal the
        // normals view shows, or misses (object id 0). Pixels whose ray passes within 1e-7 of
        // an edge of the silhouette (entry and exit nearly equal) are left out.
        Scene scene = skyScene();
        Transform transform;
        transform.linear = rotationX(20) * rotationY(35);
        transform.translation = {0.2, -0.1, -0.5};
        scene.boxes.push_back({{-1, -1, -1}, {1, 1, 1}, addMaterial(scene, chalk(1.0)), transform});
        const int w = 64, h = 48;
        const Image depth = renderReferenceView(scene, FrameView::Depth, w, h, 1);
        const Image normals = renderReferenceView(scene, FrameView::Normals, w, h, 1);
        const Image ids = renderReferenceView(scene, FrameView::ObjectId, w, h, 1);
        const glm::dmat3 toOwn = glm::transpose(transform.linear);
        int hits = 0, misses = 0, skipped = 0, wrong = 0;
        for (int j = 0; j < h; ++j) {
            for (int i = 0; i < w; ++i) {
                const glm::dvec3 o = toOwn * (scene.camera.position - transform.translation);
                const glm::dvec3 d = toOwn * cameraDirection(scene.camera, w, h, i, j);
                double entry = -1e300, exit = 1e300;
                int entryAxis = 0;
                for (int axis = 0; axis < 3; ++axis) {
                    const double t0 = (-1.0 - o[axis]) / d[axis], t1 = (1.0 - o[axis]) / d[axis];
                    if (std::min(t0, t1) > entry) {
                        entry = std::min(t0, t1);
                        entryAxis = axis;
                    }
                    exit = std::min(exit, std::max(t0, t1));
                }
                if (std::abs(exit - entry) < 1e-7) {
                    ++skipped;
                    continue;
                }
                if (entry > exit) {
                    ++misses;
                    wrong += ids.at(i, j) == glm::vec3(0.0f) && depth.at(i, j) == glm::vec3(0.0f) ? 0 : 1;
                    continue;
                }
                ++hits;
                glm::dvec3 ownNormal(0.0);
                ownNormal[entryAxis] = d[entryAxis] < 0.0 ? 1.0 : -1.0;
                const glm::dvec3 normal = transform.linear * ownNormal;
                const bool right = ids.at(i, j) == glm::vec3(1, 0, 0)
                    && std::abs(pixel(depth, i, j).x - entry) < 1e-6 * entry
                    && near(pixel(normals, i, j), normal, 1e-6);
                wrong += right ? 0 : 1;
            }
        }
        qInfo("rotated box: %d pixels on it, %d off it, %d at the silhouette left out, %d wrong", hits, misses, skipped,
            wrong);
        QVERIFY(hits > 200 && misses > 200);
        QCOMPARE(wrong, 0);
    }

    void rigidlyMovedTexturedBoxLooksTheSame()
    {
        // A textured box on a ground plane under a light, and the same scene moved as one
        // rigid body (rotated 25 degrees about X and -40 about Y, then shifted by (100, -50, 30)):
        // the box by its transform, the plane, the light and the camera by the same map. What
        // the camera sees cannot change: the faces' (u, v), normals, shading and the box's
        // shadow all go along (the offsets are camera-relative, so the shift is no change).
        Scene scene = skyScene();
        scene.skybox.reset();
        scene.camera.position = {1.5, 2, 5};
        scene.ambient = {0.2, 0.2, 0.2};
        scene.textures.push_back(fourColourTexture());
        Material textured = chalk(1.0);
        textured.texture = 0;
        const int boxMaterial = addMaterial(scene, textured);
        const int groundMaterial = addMaterial(scene, chalk(1.0));
        scene.lights = {pointLight({2, 4, 3}, {1, 1, 1})};
        Scene moved = scene;
        scene.boxes.push_back({{-1, -0.5, -0.7}, {1, 0.5, 0.7}, boxMaterial, std::nullopt});
        scene.planes.push_back({{-4, -0.5, 4}, {8, 0, 0}, {0, 0, -8}, groundMaterial});

        Transform rigid;
        rigid.linear = rotationY(-40) * rotationX(25);
        rigid.translation = {100, -50, 30};
        const auto point = [&](const glm::dvec3 &p) { return rigid.linear * p + rigid.translation; };
        moved.boxes.push_back({{-1, -0.5, -0.7}, {1, 0.5, 0.7}, boxMaterial, rigid});
        const Plane &ground = scene.planes[0];
        moved.planes.push_back(
            {point(ground.point), rigid.linear * ground.width, rigid.linear * ground.height, groundMaterial});
        moved.lights[0].position = point(scene.lights[0].position);
        moved.camera.position = point(scene.camera.position);
        moved.camera.target = point(scene.camera.target);
        moved.camera.up = rigid.linear * scene.camera.up;

        const int w = 48, h = 36;
        QVERIFY(matches("rigidly-moved-box", renderReference(moved, w, h), renderReference(scene, w, h), 1e-5));
        const Image ids = renderReferenceView(scene, FrameView::ObjectId, w, h, 1);
        QVERIFY(renderReferenceView(moved, FrameView::ObjectId, w, h, 1).pixels == ids.pixels);
        // Both objects fill a good part of the picture (the comparison is not of empty images).
        int boxPixels = 0, groundPixels = 0;
        for (int j = 0; j < h; ++j) {
            for (int i = 0; i < w; ++i) {
                groundPixels += ids.at(i, j).r == 1.0f ? 1 : 0; // planes are numbered before boxes
                boxPixels += ids.at(i, j).r == 2.0f ? 1 : 0;
            }
        }
        qInfo("%d box pixels, %d ground pixels", boxPixels, groundPixels);
        QVERIFY(boxPixels > 100 && groundPixels > 100);
    }

    void mirroringTransformKeepsTheBoxFacesOutward()
    {
        // [0, 1]^3 scaled by (-2, 1, 1) and moved is the box [-1.5, 0.5] x [-0.5, 0.5]^2. Its
        // faces still point out: the normals view is the axis-aligned box's, and so is the
        // glass picture (which turns on the side each ray enters from).
        Scene mirrored = skyScene();
        Transform transform;
        transform.linear = glm::dmat3(glm::dvec3(-2, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1));
        transform.translation = {0.5, -0.5, -0.5};
        const int glass = addMaterial(mirrored, transport(1.5));
        Scene plain = mirrored;
        mirrored.boxes.push_back({{0, 0, 0}, {1, 1, 1}, glass, transform});
        plain.boxes.push_back({{-1.5, -0.5, -0.5}, {0.5, 0.5, 0.5}, glass, std::nullopt});
        const int w = 48, h = 36;
        QVERIFY(matches("mirrored-box-normals", renderReferenceView(mirrored, FrameView::Normals, w, h, 1),
            renderReferenceView(plain, FrameView::Normals, w, h, 1), 1e-12));
        QVERIFY(matches("mirrored-glass-box", renderReference(mirrored, w, h), renderReference(plain, w, h), 1e-6));
        QCOMPARE(renderReferenceView(mirrored, FrameView::Normals, w, h, 1).at(w / 3, h / 2), glm::vec3(0, 0, 1));
    }

    void glassOctahedronRefractsAlongTheHandTracedPaths()
    {
        // A closed glass octahedron (eta 1.5), the ball |x - c|_1 <= 1 with c = (0.3, 0.2, 0), as
        // 8 flat triangles; queue_size 1, so each hit keeps only its stronger ray. Each pixel's
        // path is traced here on the ball's face planes s.(x - c) = 1, s in {-1, 1}^3, with
        // Snell and Fresnel: the pixel is the product of the kept shares times the sky along
        // the direction the path leaves in. Paths that meet the surface within 1e-3 of an edge
        // (where the tracer's offset origins may pick the neighbouring face) are left out.
        Scene scene = skyScene();
        const glm::dvec3 c(0.3, 0.2, 0.0);
        test::addMesh(scene, test::placedTriangles(test::octahedron(), c, 1.0, test::Normals::Flat),
            addMaterial(scene, transport(1.5)));
        scene.render.queueSize = 1;
        const int w = 33, h = 33;
        const Image rendered = renderReference(scene, w, h);

        int compared = 0, skipped = 0, wrong = 0, bent = 0;
        for (int j = 0; j < h; ++j) {
            for (int i = 0; i < w; ++i) {
                const glm::dvec3 d0 = cameraDirection(scene.camera, w, h, i, j);
                glm::dvec3 p = scene.camera.position, d = d0;
                double power = 1.0;
                int refractions = 0;
                bool nearEdge = false, left = false;
                for (int depth = 0; depth <= scene.render.maxDepth && power >= scene.render.minPower; ++depth) {
                    // The nearest face plane ahead whose hit lies on that face (signs of x - c match s).
                    double nearest = 1e300, margin = 0.0;
                    glm::dvec3 faceNormal(0.0);
                    for (int k = 0; k < 8; ++k) {
                        const glm::dvec3 sv((k & 1) ? -1 : 1, (k & 2) ? -1 : 1, (k & 4) ? -1 : 1);
                        const double t = (1.0 - glm::dot(sv, p - c)) / glm::dot(sv, d);
                        const glm::dvec3 q = sv * (p + t * d - c);
                        const double inside = std::min({q.x, q.y, q.z});
                        if (t > 1e-9 && inside >= -1e-12 && t < nearest) {
                            nearest = t;
                            margin = inside;
                            faceNormal = sv / std::sqrt(3.0);
                        }
                    }
                    if (nearest == 1e300) {
                        left = true;
                        break;
                    }
                    nearEdge = nearEdge || margin < 1e-3;
                    p += nearest * d;
                    const bool entering = glm::dot(d, faceNormal) < 0.0;
                    const glm::dvec3 n = entering ? faceNormal : -faceNormal;
                    const Interface interface = dielectric(d, n, entering ? 1.5 : 1.0 / 1.5);
                    if (interface.refracted && 1.0 - interface.kr > interface.kr) {
                        power *= 1.0 - interface.kr;
                        d = *interface.refracted;
                        ++refractions;
                    } else {
                        power *= interface.kr;
                        d = d - 2.0 * glm::dot(d, n) * n;
                    }
                }
                if (nearEdge) {
                    ++skipped;
                    continue;
                }
                const glm::dvec3 expected = left ? power * reference::skyboxLookup(*scene.skybox, d) : glm::dvec3(0.0);
                ++compared;
                // Through two faces that are not parallel: the path leaves bent.
                bent += refractions >= 2 && glm::dot(d, d0) < std::cos(0.1) ? 1 : 0;
                if (!near(pixel(rendered, i, j), expected)) {
                    ++wrong;
                    qWarning("pixel (%d, %d): %s, hand-traced %s", i, j, qPrintable(describe(pixel(rendered, i, j))),
                        qPrintable(describe(expected)));
                }
            }
        }
        qInfo("glass octahedron: %d pixels compared (%d through two faces and bent by over 0.1 rad), %d near an edge "
              "left out, %d wrong",
            compared, bent, skipped, wrong);
        QVERIFY(bent > 50);
        QCOMPARE(wrong, 0);
    }

    void meshesAreNumberedAfterSpheresPlanesAndBoxes()
    {
        // Object ids: the sphere 0, the plane 1, the box 2, then one per mesh, 3 and 4, the
        // same over each of a mesh's triangles (the id view shows 1 + the number).
        Scene scene = skyScene();
        const int material = addMaterial(scene, chalk(1.0));
        scene.spheres.push_back({{-1.5, 0, 0}, 0.4, material});
        scene.planes.push_back({{1.1, -0.4, 0}, {0.8, 0, 0}, {0, 0.8, 0}, material});
        scene.boxes.push_back({{-0.4, 1.0, -0.4}, {0.4, 1.6, 0.4}, material, std::nullopt});
        test::addMesh(scene, {triangleOf({-0.5, -1.7, 0}, {0.5, -1.7, 0}, {0, -1.0, 0})}, material);
        test::addMesh(scene,
            {triangleOf({-0.4, -0.4, 0}, {0.4, -0.4, 0}, {0.4, 0.4, 0}),
                triangleOf({-0.4, -0.4, 0}, {0.4, 0.4, 0}, {-0.4, 0.4, 0})},
            material);
        const int w = 64, h = 64;
        const Image ids = renderReferenceView(scene, FrameView::ObjectId, w, h, 1);
        const auto idAt = [&](const glm::dvec3 &p) {
            const glm::ivec2 ij = pixelOf(scene.camera, w, h, p);
            return static_cast<int>(ids.at(ij.x, ij.y).r) - 1;
        };
        QCOMPARE(idAt({-1.5, 0, 0.4}), 0);
        QCOMPARE(idAt({1.5, 0, 0}), 1);
        QCOMPARE(idAt({0, 1.3, 0.4}), 2);
        QCOMPARE(idAt({0, -1.4, 0}), 3);
        QCOMPARE(idAt({0.2, -0.2, 0}), 4);
        QCOMPARE(idAt({-0.2, 0.2, 0}), 4);
        QCOMPARE(idAt({0, 1.9, 0}), -1);
    }
};

QTEST_GUILESS_MAIN(ReferenceTracerTest)
#include "test_reference_tracer.moc"
