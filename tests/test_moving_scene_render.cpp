// Tests for moving scenes as the tracers draw them (app/motion with app/gl and
// app/reference): the bouncing ball is traced where the physics puts it, its shadow
// follows it, the renderer's sub-range update of the moved spheres gives the image of
// a full upload, and the CPU reference at time T agrees with the GLSL tracer.
//
// The checks are independent of the tracer: the ball's height is the free-fall
// formula, its place in the image the contract's pinhole projection, and the shadow
// the analytic test "does the segment from the floor point to the light meet the ball".
#include "context/HeadlessContext.h"
#include "gl/RayRenderer.h"
#include "image/ImageCompare.h"
#include "motion/SceneAtTime.h"
#include "reference/ReferenceTracer.h"
#include "scene/SceneLoader.h"
#include "support/TestSupport.h"

#include <QtTest>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <memory>
#include <optional>

using namespace rt;

namespace {

constexpr int width = 160, height = 120;

// A red ball lit by its ambient term alone (pure red wherever it is seen), bouncing
// forever on a white floor under one point light off to the left, so that its shadow
// travels as it falls, in a black sky: ball, lit floor and
// shadow are told apart by colour alone.
const char *const markerScene = R"({
  "version": 1,
  "camera": { "position": [0, 1.5, 7], "target": [0, 1, 0], "up": [0, 1, 0], "fov_y": 40 },
  "ambient": [1, 1, 1],
  "lights": [ { "position": [-2.5, 5, 1.5] } ],
  "materials": {
    "marker": { "phong_factor": 1, "eta": 0, "ambient": [1, 0, 0] },
    "white": { "phong_factor": 1, "eta": 0, "diffuse": [1, 1, 1] }
  },
  "spheres": [ { "center": [0.4, 2, 0], "radius": 0.4, "material": "marker",
                 "bounce": { "restitution": 1, "gravity": 9.81 } } ],
  "planes": [ { "point": [-20, 0, 20], "width": [40, 0, 0], "height": [0, 0, -40], "material": "white" } ]
})";
constexpr double dropHeight = 2.0, radius = 0.4, gravity = 9.81;
const glm::dvec3 lightPosition(-2.5, 5.0, 1.5);
constexpr double floorHalfSize = 20.0;

// The times the ball is checked at: from the top, falling, just before and after the
// first bounce (at 0.571 s), rising, and in the second flight.
const double checkedTimes[] = {0.0, 0.25, 0.5, 0.56, 0.6, 0.8, 1.3};

// The ball's centre height at t by the free-fall formula, independent of BallPhysics:
// with restitution 1 every flight is the first one's mirror, period 2 sqrt(2 (h0 - r) / g).
double freeFallHeight(double t)
{
    const double halfPeriod = std::sqrt(2.0 * (dropHeight - radius) / gravity);
    const double phase = std::fmod(t, 2.0 * halfPeriod);
    const double sinceTop = phase <= halfPeriod ? phase : 2.0 * halfPeriod - phase;
    return dropHeight - 0.5 * gravity * sinceTop * sinceTop;
}

// The contract's pinhole camera (docs/scene-format.md, Camera), forward and back.
struct Pinhole {
    glm::dvec3 eye, forward, right, up;
    double tanHalf, aspect;

    explicit Pinhole(const Camera &c)
        : eye(c.position)
        , forward(glm::normalize(c.target - c.position))
        , right(glm::normalize(glm::cross(forward, c.up)))
        , up(glm::cross(right, forward))
        , tanHalf(std::tan(glm::radians(c.fovYDegrees) / 2.0))
        , aspect(static_cast<double>(width) / height)
    {
    }

    glm::dvec3 ray(int i, int j) const
    {
        const double x = (2.0 * (i + 0.5) / width - 1.0) * aspect * tanHalf;
        const double y = (1.0 - 2.0 * (j + 0.5) / height) * tanHalf;
        return glm::normalize(x * right + y * up + forward);
    }

    // The pixel coordinates (column, row, continuous: pixel centres at whole numbers).
    glm::dvec2 project(const glm::dvec3 &p) const
    {
        const glm::dvec3 d = p - eye;
        const double x = glm::dot(d, right) / glm::dot(d, forward), y = glm::dot(d, up) / glm::dot(d, forward);
        return {(x / (aspect * tanHalf) + 1.0) * width / 2.0 - 0.5, (1.0 - y / tanHalf) * height / 2.0 - 0.5};
    }
};

// Where a ray from origin along unit direction first meets the ball, if it does.
std::optional<double> hitBall(const glm::dvec3 &origin, const glm::dvec3 &direction, const glm::dvec3 &center)
{
    const glm::dvec3 oc = origin - center;
    const double b = glm::dot(oc, direction), c = glm::dot(oc, oc) - radius * radius;
    const double discriminant = b * b - c;
    if (discriminant < 0.0)
        return std::nullopt;
    const double t = -b - std::sqrt(discriminant);
    return t > 0.0 ? std::optional<double>(t) : std::nullopt;
}

bool isBallPixel(const glm::vec3 &c)
{
    return c.r > 0.5f && c.g < 0.25f && c.b < 0.25f;
}

// The lit white floor is n.l grey, above 0.15 even at the far corners in view (a sum
// above 0.45); in the shadow it is black (the floor has no ambient term).
bool isDark(const glm::vec3 &c)
{
    return c.r + c.g + c.b < 0.3f;
}

struct Centroid {
    glm::dvec2 sum {0.0};
    int count = 0;
    void add(int i, int j)
    {
        sum += glm::dvec2(i, j);
        ++count;
    }
    glm::dvec2 value() const { return sum / static_cast<double>(count); }
};

class GlTracer {
public:
    GlTracer()
        : m_context(createHeadlessContext(Backend::Egl, GlProfile::Core))
        , m_renderer(std::make_unique<RayRenderer>(m_context->resolver()))
    {
    }
    ~GlTracer() { m_renderer.reset(); }
    GlTracer(const GlTracer &) = delete;
    GlTracer &operator=(const GlTracer &) = delete;

    RayRenderer &renderer() { return *m_renderer; }

private:
    std::unique_ptr<HeadlessContext> m_context;
    std::unique_ptr<RayRenderer> m_renderer;
};

} // namespace

class MovingSceneRenderTest : public QObject {
    Q_OBJECT
    std::unique_ptr<GlTracer> m_gl;
    Scene m_marker;

private slots:
    void initTestCase()
    {
        m_gl = std::make_unique<GlTracer>();
        m_marker = parseScene(QByteArray(markerScene), "marker.json", ".");
    }

    void cleanupTestCase() { m_gl.reset(); }

    void ballCentreInTheImageIsThePhysicsProjectedWithinAPixel()
    {
        // The centroid of the ball's pixels is the centre of its image, an ellipse whose
        // centre lies off the projected sphere centre by about tan(theta) (r / d)^2 of
        // the image plane: under 0.1 pixel here. One pixel is the stated tolerance.
        const Pinhole camera(m_marker.camera);
        RayRenderer &renderer = m_gl->renderer();
        renderer.setScene(m_marker);
        const std::vector<int> moving = motion::movingSpheres(m_marker);
        QCOMPARE(moving, std::vector<int>({0}));
        for (const double t : checkedTimes) {
            renderer.updateSpheres(moving, motion::spheresAtTime(m_marker, t));
            const Image image = renderer.renderImage(width, height);
            Centroid ball;
            for (int j = 0; j < height; ++j)
                for (int i = 0; i < width; ++i)
                    if (isBallPixel(image.at(i, j)))
                        ball.add(i, j);
            const glm::dvec2 expected = camera.project({0.4, freeFallHeight(t), 0.0});
            QVERIFY2(ball.count > 100, qPrintable(QStringLiteral("t = %1: the ball is in view").arg(t)));
            const double off = glm::length(ball.value() - expected);
            qInfo("t = %.2f s: height %.4f, ball centre (%.2f, %.2f) px, projected (%.2f, %.2f) px, off %.3f px", t,
                freeFallHeight(t), ball.value().x, ball.value().y, expected.x, expected.y, off);
            if (off > 1.0)
                test::saveFailedComparison(QStringLiteral("ball-at-%1").arg(t), image, image);
            QVERIFY2(off <= 1.0, qPrintable(QStringLiteral("t = %1: %2 px off").arg(t).arg(off)));
        }
    }

    void shadowOnTheFloorMovesWithTheBall()
    {
        // Every pixel whose ray meets the floor before the ball is in the ball's shadow
        // exactly when the segment from that floor point to the light meets the ball.
        // The traced image must agree but for pixels whose centre lies within a hair of
        // the shadow's edge, and its shadow's centroid must be the analytic one's.
        const Pinhole camera(m_marker.camera);
        RayRenderer &renderer = m_gl->renderer();
        renderer.setScene(m_marker);
        std::vector<glm::dvec2> shadowCentres;
        for (const double t : checkedTimes) {
            const glm::dvec3 center(0.4, freeFallHeight(t), 0.0);
            renderer.updateSpheres(motion::movingSpheres(m_marker), motion::spheresAtTime(m_marker, t));
            const Image image = renderer.renderImage(width, height);
            Centroid traced, expected;
            int disagreements = 0;
            for (int j = 0; j < height; ++j)
                for (int i = 0; i < width; ++i) {
                    const glm::dvec3 direction = camera.ray(i, j);
                    if (direction.y >= 0.0)
                        continue; // the sky
                    const double toFloor = -camera.eye.y / direction.y;
                    const auto toBall = hitBall(camera.eye, direction, center);
                    if (toBall && *toBall < toFloor)
                        continue; // the ball in front of the floor
                    const glm::dvec3 floorPoint = camera.eye + toFloor * direction;
                    if (std::abs(floorPoint.x) > floorHalfSize || std::abs(floorPoint.z) > floorHalfSize)
                        continue; // past the floor's far edge: the sky
                    const glm::dvec3 toLight = lightPosition - floorPoint;
                    const auto blocker = hitBall(floorPoint, glm::normalize(toLight), center);
                    const bool shadowed = blocker && *blocker < glm::length(toLight);
                    const bool dark = isDark(image.at(i, j));
                    if (shadowed)
                        expected.add(i, j);
                    if (dark)
                        traced.add(i, j);
                    disagreements += shadowed != dark ? 1 : 0;
                }
            QVERIFY2(expected.count > 20, qPrintable(QStringLiteral("t = %1: the shadow is in view").arg(t)));
            const double off = glm::length(traced.value() - expected.value());
            qInfo("t = %.2f s: shadow %d px traced, %d expected, %d disagree; centroid (%.2f, %.2f), off %.3f px", t,
                traced.count, expected.count, disagreements, traced.value().x, traced.value().y, off);
            if (disagreements > 3 || off > 0.25)
                test::saveFailedComparison(QStringLiteral("shadow-at-%1").arg(t), image, image);
            QVERIFY2(disagreements <= 3, qPrintable(QStringLiteral("t = %1: %2 pixels").arg(t).arg(disagreements)));
            QVERIFY2(off <= 0.25, qPrintable(QStringLiteral("t = %1: centroid %2 px off").arg(t).arg(off)));
            shadowCentres.push_back(traced.value());
        }
        // It moves: the shadow of the ball at the top and at the floor are apart.
        QVERIFY(glm::length(shadowCentres.front() - shadowCentres[3]) > 3.0);
    }

    void updatingTheMovedSpheresEqualsUploadingTheSceneAtThatTime()
    {
        // The sub-range upload of the moved spheres must leave the GPU's scene as a full
        // upload of the scene at that time: the same image, bit for bit.
        const Scene scene = loadSceneFile((test::scenesDir() + QStringLiteral("/bouncing_ball.json")).toStdString());
        RayRenderer &renderer = m_gl->renderer();
        renderer.setScene(motion::sceneAtTime(scene, 0.0));
        renderer.updateSpheres(motion::movingSpheres(scene), motion::spheresAtTime(scene, 0.45));
        const Image updated = renderer.renderImage(96, 72);
        renderer.setScene(motion::sceneAtTime(scene, 0.45));
        const Image uploaded = renderer.renderImage(96, 72);
        renderer.setScene(motion::sceneAtTime(scene, 0.0));
        const Image atZero = renderer.renderImage(96, 72);
        const ImageDifference same = compareImages(updated, uploaded, 0.0);
        qInfo("updated vs uploaded at 0.45 s: %s", same.summary().c_str());
        if (same.maxAbs != 0.0)
            test::saveFailedComparison(QStringLiteral("updated-vs-uploaded"), updated, uploaded);
        QCOMPARE(same.maxAbs, 0.0);
        // And the ball did move: the frame at 0 s is another picture.
        QVERIFY(compareImages(updated, atZero, 0.1).fractionOver > 0.001);
    }

    void movingSphereInTheBoundingHierarchyRendersAsTheSceneSetAtThatTime()
    {
        // Past 48 spheres every sphere goes through the bounding hierarchy, whose leaves
        // bound the ball where it was when the scene was set: updateSpheres must refit
        // the tree, or the fallen ball is missed where it now is. The marker scene with
        // a back row of 63 still spheres (64 in all); a refitted tree and a freshly built
        // one find the same nearest hits, so the images agree to float rounding.
        Scene scene = m_marker;
        for (int k = 0; k < 63; ++k)
            scene.spheres.push_back({glm::dvec3(-3.1 + 0.1 * k, 0.05 + 0.04 * (k % 5), -4.0), 0.05, 1});
        RayRenderer &renderer = m_gl->renderer();
        renderer.setScene(motion::sceneAtTime(scene, 0.0));
        QVERIFY(renderer.features().sphereHierarchy);
        const Image atZero = renderer.renderImage(96, 72);
        constexpr double t = 0.5; // the ball low over the floor, far from its leaf at 0 s
        renderer.updateSpheres(motion::movingSpheres(scene), motion::spheresAtTime(scene, t));
        const Image updated = renderer.renderImage(96, 72);
        renderer.setScene(motion::sceneAtTime(scene, t));
        const Image uploaded = renderer.renderImage(96, 72);
        const ImageDifference same = compareImages(updated, uploaded, 1e-4);
        qInfo("hierarchy: updated vs set at %.2f s: %s", t, same.summary().c_str());
        if (same.fractionOver != 0.0)
            test::saveFailedComparison(QStringLiteral("hierarchy-updated-vs-set"), updated, uploaded);
        QCOMPARE(same.fractionOver, 0.0);
        QVERIFY(compareImages(updated, atZero, 0.1).fractionOver > 0.001);
    }

    void cpuReferenceAtTimeTAgreesWithTheGlslTracer()
    {
        // The sample scene at a time the ball is low over the floor, its shadow, floor
        // reflection and mirror image close to it; thresholds of test_sample_scenes.
        const Scene scene = loadSceneFile((test::scenesDir() + QStringLiteral("/bouncing_ball.json")).toStdString());
        const Scene placed = motion::sceneAtTime(scene, 0.5);
        constexpr int w = 96, h = 72;
        RayRenderer &renderer = m_gl->renderer();
        renderer.setScene(placed);
        const Image glsl = renderer.renderImage(w, h);
        const Image reference = renderReference(placed, w, h, 2);
        const ImageDifference d = compareImages(glsl, reference, 0.1);
        qInfo("GLSL vs CPU reference at 0.5 s: %s", d.summary().c_str());
        const bool ok = d.nonFinite == 0 && d.psnr >= 38.0 && d.fractionOver <= 0.003;
        if (!ok)
            test::saveFailedComparison(QStringLiteral("glsl-vs-reference-at-0.5"), glsl, reference);
        QVERIFY2(ok, d.summary().c_str());
    }
};

QTEST_GUILESS_MAIN(MovingSceneRenderTest)
#include "test_moving_scene_render.moc"
