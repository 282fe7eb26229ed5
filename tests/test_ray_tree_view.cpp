// Tests for app/raytree: a pixel's ray tree as drawn and as printed.
//   - The projection is the inverse of the reference's primary rays (reference/CameraRays):
//     a point on the ray through image point (i + ox, j + oy) projects back there.
//   - The drawn segments' endpoints, projected, fall on the expected pixels: the primary
//     ray's start (clipped at the near plane) and its hit on the picked pixel, a child's
//     start where its parent ended; drawn over an image, the picked pixel takes the primary
//     ray's colour and pixels far from every ray keep theirs.
//   - The table and the JSON list every ray and end with the pixel's value.
#include "raytree/RayLabels.h"
#include "raytree/RaySegments.h"
#include "raytree/RayTreePainter.h"
#include "raytree/RayTreeReport.h"
#include "raytree/ViewProjection.h"
#include "reference/CameraRays.h"
#include "reference/RayTreeRecorder.h"
#include "scene/BuiltinScene.h"
#include "support/TestSupport.h"

#include <QtTest>

#include <QJsonArray>

#include <glm/geometric.hpp>

#include <cmath>

using namespace rt;
using namespace rt::reference;

namespace {

// Projection and the primary rays are both double: their round trip is exact to ~1e-12
// of the image size; 1e-6 pixels is far below anything a drawing shows.
constexpr double pixelTolerance = 1e-6;
// A spawned ray starts eps(P) ~ 1e-4 (1 + |P|) off its parent's hit (reference/RayOffset.h):
// a few hundredths of a pixel at these sizes.
constexpr double offsetTolerance = 0.05;

constexpr int width = 160, height = 120;

glm::dvec2 pixelCentre(int x, int y)
{
    return {x + 0.5, y + 0.5};
}

// The built-in scene's glass ball: the first pixel, scanning from the image centre along
// its row, whose primary ray hits a dielectric.
QPoint glassPixel(const Scene &scene, const RayTreeTracer &trees)
{
    for (int x = width / 2; x < width; ++x)
        for (int x2 : {x, width - 1 - x}) {
            const RayTree tree = trees.trace(x2, height / 2);
            const RayRecord &primary = tree.rays.front();
            if (primary.material >= 0 && scene.materials[static_cast<std::size_t>(primary.material)].eta > 0.0)
                return {x2, height / 2};
        }
    return {-1, -1};
}

} // namespace

class RayTreeViewTest : public QObject {
    Q_OBJECT
    Scene m_scene = loadBuiltinScene();

private slots:
    void projectionInvertsThePrimaryRays()
    {
        const CameraRays rays(m_scene.camera, width, height);
        const ViewProjection projection(m_scene.camera, width, height);
        double worst = 0.0;
        for (int j = 0; j < height; j += 7)
            for (int i = 0; i < width; i += 9)
                for (const PixelOffset offset : {PixelOffset {}, PixelOffset {0.1, 0.9}, PixelOffset {0.99, 0.01}}) {
                    const Ray ray = rays.ray(i, j, offset);
                    for (const double t : {0.5, 3.0, 40.0}) {
                        const std::optional<glm::dvec2> p = projection.project(ray.at(t));
                        QVERIFY(p.has_value());
                        worst = std::max(worst, glm::length(*p - glm::dvec2(i + offset.x, j + offset.y)));
                    }
                }
        qInfo("largest round-trip error %.3g pixels", worst);
        QVERIFY(worst < pixelTolerance);
        // Behind the camera there is nothing to draw.
        const glm::dvec3 behind = m_scene.camera.position - (m_scene.camera.target - m_scene.camera.position);
        QVERIFY(!projection.project(behind).has_value());
    }

    void segmentEndpointsFallOnTheExpectedPixels()
    {
        const RayTreeTracer trees(m_scene, width, height);
        const QPoint picked = glassPixel(m_scene, trees);
        QVERIFY2(picked.x() >= 0, "the built-in scene shows its glass ball on the middle row");
        const RayTree tree = trees.trace(picked.x(), picked.y());
        const std::vector<RaySegment> segments = raySegments(tree, skyLengthFor(m_scene.camera));
        const ViewProjection projection(m_scene.camera, width, height);

        // The primary ray starts at the eye, which projects nowhere: clipped at the near
        // plane, it starts and ends on the picked pixel's centre.
        const RaySegment &primary = segments.front();
        QCOMPARE(primary.kind, RayKind::Primary);
        QVERIFY(!projection.project(primary.from).has_value());
        const auto line = projection.projectSegment(primary.from, primary.to);
        QVERIFY(line.has_value());
        const glm::dvec2 centre = pixelCentre(picked.x(), picked.y());
        qInfo("pixel %d,%d: primary ray drawn from (%.9f, %.9f) to (%.9f, %.9f)", picked.x(), picked.y(), line->first.x,
            line->first.y, line->second.x, line->second.y);
        QVERIFY(glm::length(line->first - centre) < pixelTolerance);
        QVERIFY(glm::length(line->second - centre) < pixelTolerance);

        // Every traced child starts where its parent ended: on the parent's projected end.
        int children = 0;
        for (const RaySegment &segment : segments) {
            const RayRecord &ray = tree.rays[static_cast<std::size_t>(segment.ray)];
            if (ray.parent < 0)
                continue;
            const RayRecord &parent = tree.rays[static_cast<std::size_t>(ray.parent)];
            const auto start = projection.project(segment.from);
            const auto parentEnd = projection.project(parent.end);
            QVERIFY(start && parentEnd);
            QVERIFY2(glm::length(*start - *parentEnd) < offsetTolerance,
                qPrintable(QStringLiteral("ray %1 starts %2 px from its parent's end")
                               .arg(ray.index)
                               .arg(glm::length(*start - *parentEnd))));
            ++children;
        }
        QVERIFY(children >= 2); // glass: a reflected and a refracted ray at least
        // A sky ray is drawn skyLength long along its direction.
        for (const RaySegment &segment : segments)
            if (segment.toSky)
                QVERIFY(std::abs(glm::length(segment.to - segment.from) - skyLengthFor(m_scene.camera)) < 1e-9);
    }

    void drawnTreeColoursThePickedPixel()
    {
        const RayTreeTracer trees(m_scene, width, height);
        const QPoint picked = glassPixel(m_scene, trees);
        const RayTree tree = trees.trace(picked.x(), picked.y());
        const std::vector<RaySegment> segments = raySegments(tree, skyLengthFor(m_scene.camera));
        // A mid-grey picture: every colour drawn over it shows.
        Image image(width, height);
        std::fill(image.pixels.begin(), image.pixels.end(), 0.5f);
        const Image before = image;
        drawRayTreeOver(image, segments, m_scene.camera);

        // The primary ray, seen end on, is a round dot on the picked pixel, drawn last
        // (strongest on top) at full opacity: the pixel is its colour.
        const QColor yellow = rayColour(RayKind::Primary, false);
        const glm::vec3 dot = image.at(picked.x(), picked.y());
        qInfo("picked pixel %d,%d drawn (%.3f, %.3f, %.3f)", picked.x(), picked.y(), dot.r, dot.g, dot.b);
        QVERIFY(glm::length(dot - glm::vec3(yellow.redF(), yellow.greenF(), yellow.blueF())) < 1.5f / 255.0f);

        // Pixels farther than the drawing's widest mark (an arrow head) from every drawn
        // segment keep their value.
        const ViewProjection projection(m_scene.camera, width, height);
        const double reach = 8.0 * RayTreePainter::lineWidth;
        int unchanged = 0, far = 0;
        for (int y = 0; y < height; y += 3)
            for (int x = 0; x < width; x += 3) {
                const glm::dvec2 p = pixelCentre(x, y);
                bool near = false;
                for (const RaySegment &segment : segments) {
                    const auto line = projection.projectSegment(segment.from, segment.to);
                    if (!line)
                        continue;
                    const glm::dvec2 ab = line->second - line->first;
                    const double t = glm::dot(ab, ab) > 0.0
                        ? std::clamp(glm::dot(p - line->first, ab) / glm::dot(ab, ab), 0.0, 1.0)
                        : 0.0;
                    near = near || glm::length(p - (line->first + t * ab)) < reach;
                }
                if (near)
                    continue;
                ++far;
                unchanged += image.at(x, y) == before.at(x, y) ? 1 : 0;
            }
        qInfo("%d of %d pixels far from every ray unchanged", unchanged, far);
        QVERIFY(far > 100);
        QCOMPARE(unchanged, far);
    }

    void tableAndJsonListEveryRayAndThePixelValue()
    {
        const RayTreeTracer trees(m_scene, width, height);
        const QPoint picked = glassPixel(m_scene, trees);
        const RayTree tree = trees.trace(picked.x(), picked.y());

        const QJsonObject json = rayTreeJson(tree, m_scene);
        const QJsonArray rays = json.value(QStringLiteral("rays")).toArray();
        QCOMPARE(rays.size(), static_cast<int>(tree.rays.size()));
        QCOMPARE(json.value(QStringLiteral("pixel")).toArray(), QJsonArray({picked.x(), picked.y()}));
        const QJsonObject primary = rays.first().toObject();
        QCOMPARE(primary.value(QStringLiteral("kind")).toString(), QStringLiteral("primary"));
        QCOMPARE(primary.value(QStringLiteral("parent")).toInt(), -1);
        QCOMPARE(primary.value(QStringLiteral("hit")).toString(),
            QString::fromStdString(objectLabel(m_scene, tree.rays.front().object)));
        QVERIFY(primary.value(QStringLiteral("split")).toObject().value(QStringLiteral("kr")).toDouble() > 0.0);
        // The sum, added up from the JSON's own contributions in its order, is the value.
        glm::dvec3 sum(0.0);
        for (const QJsonValue &value : rays) {
            const QJsonArray c = value.toObject().value(QStringLiteral("contribution")).toArray();
            if (!c.isEmpty())
                sum += glm::dvec3(c[0].toDouble(), c[1].toDouble(), c[2].toDouble());
        }
        const QJsonArray pixel = json.value(QStringLiteral("value")).toArray();
        QCOMPARE(sum, glm::dvec3(pixel[0].toDouble(), pixel[1].toDouble(), pixel[2].toDouble()));
        QCOMPARE(sum, tree.value);

        const QStringList table = QString::fromStdString(rayTreeTable(tree, m_scene)).split(QLatin1Char('\n'));
        // A heading, the column names, one row per ray, the counts, the sum and the value.
        QCOMPARE(table.size(), static_cast<int>(tree.rays.size()) + 6);
        QVERIFY(table[2].contains(QStringLiteral("primary")));
        QVERIFY(table[table.size() - 3].startsWith(QStringLiteral("sum of contributions")));
    }
};

QTEST_MAIN(RayTreeViewTest)
#include "test_ray_tree_view.moc"
