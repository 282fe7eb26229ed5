// Tests for the RayWindow's picked pixel (key Y, then a click: app/window/RayTreePick,
// RayWindowRayTree.cpp) in a real window: Xvfb, the xcb platform, events from Qt Test.
//   - The click traces the pixel under it: the tree is the CPU reference's for that pixel
//     and camera, and the frame shows it (the primary ray's dot on the picked pixel).
//   - The tree stays where it is in the world when the view orbits: the frame after a drag
//     shows the primary ray where the new camera projects it, read from the pixels.
//   - The quality keys trace the same pixel again at the new settings; Y hides the tree.
//
// Fails, never skips, when X or GL is missing: a skip would pass in ctest and hide a
// broken machine.
#include "raytree/RayTreePainter.h"
#include "raytree/ViewProjection.h"
#include "reference/RayTreeRecorder.h"
#include "scene/SceneLoader.h"
#include "support/TestSupport.h"
#include "window/RayWindow.h"

#include <QtTest>

#include <glm/geometric.hpp>

#include <memory>

using namespace rt;
using namespace rt::reference;

namespace {

const QSize testSize(480, 360);
const QPoint picked(240, 180); // the glass ball's middle in glass_ball.json's view

// How long a frame may take on llvmpipe, first draws (LLVM compiling) included.
constexpr int frameTimeoutMs = 30000;
constexpr int convergeTimeoutMs = 90000;

// A window pixel counts as the primary ray's colour within this many 8-bit levels per
// channel (the line is antialiased, its centre fully covered).
constexpr int colourLevels = 24;

QString glassBall()
{
    return test::scenesDir() + QStringLiteral("/glass_ball.json");
}

bool isPrimaryColour(const QColor &c)
{
    const QColor yellow = rayColour(RayKind::Primary, false);
    return std::abs(c.red() - yellow.red()) <= colourLevels && std::abs(c.green() - yellow.green()) <= colourLevels
        && std::abs(c.blue() - yellow.blue()) <= colourLevels;
}

// Whether some pixel within one of p shows the primary ray's colour.
bool primaryColourNear(const QImage &frame, const QPoint &p)
{
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
            if (frame.rect().contains(p + QPoint(dx, dy)) && isPrimaryColour(frame.pixelColor(p + QPoint(dx, dy))))
                return true;
    return false;
}

} // namespace

class RayTreeWindowTest : public QObject {
    Q_OBJECT
    std::unique_ptr<RayWindow> m_window;

    void openWindow()
    {
        const Scene scene = loadSceneFile(glassBall().toStdString());
        m_window = std::make_unique<RayWindow>(scene, glassBall());
        m_window->setOverlayVisible(false);
        m_window->resize(testSize);
        m_window->setPosition(20, 20);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        QTRY_VERIFY_WITH_TIMEOUT(m_window->framesPainted() > 0, frameTimeoutMs);
        QVERIFY2(m_window->errorText().isEmpty(), qPrintable(m_window->errorText()));
    }

    // The frame once it has converged (and drawing has stopped), painted again with what
    // is shown now; saved to the test's output folder for a person to look at.
    void grabConverged(QImage &frame, const QString &name)
    {
        QTRY_VERIFY_WITH_TIMEOUT(m_window->isConverged(), convergeTimeoutMs);
        const int frames = m_window->framesPainted();
        m_window->update();
        QTRY_VERIFY_WITH_TIMEOUT(m_window->framesPainted() > frames, frameTimeoutMs);
        frame = m_window->grabFramebuffer();
        frame.save(test::outputDir() + QLatin1Char('/') + name + QStringLiteral(".png"));
    }

    void pick()
    {
        QTest::keyClick(m_window.get(), Qt::Key_Y);
        QVERIFY(m_window->rayTreePick().isArmed());
        QTest::mouseClick(m_window.get(), Qt::LeftButton, Qt::NoModifier, picked);
        QVERIFY2(!m_window->isTracking(), "the picking click does not start tracking");
        QVERIFY(m_window->rayTreePick().hasTree());
        QCOMPARE(m_window->rayTreePick().pixel(), picked);
    }

    // The tree the reference traces for the picked pixel through the pick's camera, at the
    // window's scene and settings.
    RayTree expectedTree() const
    {
        Scene scene = m_window->scene();
        scene.camera = m_window->rayTreePick().pickCamera();
        return RayTreeTracer(scene, testSize.width(), testSize.height()).trace(picked.x(), picked.y());
    }

private slots:
    void initTestCase()
    {
        QVERIFY2(QGuiApplication::platformName() == QLatin1String("xcb"),
            "run under Xvfb with QT_QPA_PLATFORM=xcb (ctest does)");
    }

    void cleanup() { m_window.reset(); }

    void clickedPixelShowsItsTreeAndItStaysInTheWorld()
    {
        openWindow();
        pick();
        const RayTree &tree = m_window->rayTreePick().tree();
        const RayTree expected = expectedTree();
        QCOMPARE(tree.rays.size(), expected.rays.size());
        QCOMPARE(tree.value, expected.value);
        QCOMPARE(tree.contributionSum(), tree.value);
        QVERIFY(m_window->rayTreePick().panelLines().first().contains(QStringLiteral("240,180")));

        // Seen from where it was picked, the primary ray is a dot on the picked pixel.
        QImage before;
        grabConverged(before, QStringLiteral("picked"));
        if (QTest::currentTestFailed())
            return;
        QVERIFY2(isPrimaryColour(before.pixelColor(picked)),
            qPrintable(before.pixelColor(picked).name() + QStringLiteral(" at the picked pixel")));

        // Orbit by a drag; the tree stays in the world, so the frame shows the primary
        // ray, no longer end on, where the new camera projects it.
        const std::vector<RaySegment> segments = m_window->rayTreePick().segments();
        // Dragged right to left and down: the view turns and looks down on the ball, and
        // the old eye, where the primary ray starts, moves to the left, away from the panel.
        const QPoint start(200, 100);
        const QPoint step(-12, 10);
        QTest::mousePress(m_window.get(), Qt::LeftButton, Qt::NoModifier, start);
        for (int k = 1; k <= 6; ++k)
            QTest::mouseMove(m_window.get(), start + step * k);
        QTest::mouseRelease(m_window.get(), Qt::LeftButton, Qt::NoModifier, start + step * 6);
        const Camera orbited = m_window->orbitCamera().camera();
        QVERIFY(glm::length(orbited.position - m_window->rayTreePick().pickCamera().position) > 0.1);
        // Also the documentation's picture: docs/images/window_ray_tree.png comes from here.
        QImage after;
        grabConverged(after, QStringLiteral("window_ray_tree"));
        if (QTest::currentTestFailed())
            return;
        QCOMPARE(m_window->rayTreePick().segments().size(), segments.size());
        QCOMPARE(m_window->rayTreePick().segments().front().to, segments.front().to);

        // Points along the primary ray, away from its ends (where other rays start), that
        // the new view shows outside the panel (the right half) and the message (the
        // bottom): each must be drawn in the primary ray's colour.
        const QRect shownArea(QPoint(2, 2), QPoint(testSize.width() / 2 - 4, testSize.height() - 40));
        const ViewProjection projection(orbited, testSize.width(), testSize.height());
        const RaySegment &primary = segments.front();
        const std::optional<glm::dvec2> hit = projection.project(primary.to);
        QVERIFY(hit.has_value());
        int checked = 0, drawn = 0;
        for (int k = 1; k < 20; ++k) {
            const glm::dvec3 point = primary.to + (primary.from - primary.to) * (k / 20.0);
            const std::optional<glm::dvec2> p = projection.project(point);
            if (!p || glm::length(*p - *hit) < 8.0)
                continue;
            const QPoint pixel(static_cast<int>(std::floor(p->x)), static_cast<int>(std::floor(p->y)));
            if (!shownArea.contains(pixel))
                continue;
            ++checked;
            drawn += primaryColourNear(after, pixel) ? 1 : 0;
        }
        qInfo("orbited view: %d of %d points along the primary ray drawn in its colour", drawn, checked);
        QVERIFY(checked >= 3);
        QCOMPARE(drawn, checked);
    }

    void qualityKeysTraceThePixelAgain()
    {
        openWindow();
        pick();
        const int depth = m_window->scene().render.maxDepth;
        QVERIFY(depth >= 2);
        // max depth down to 1: the same pixel's tree, with no ray deeper than 1 traced.
        for (int k = depth; k > 1; --k)
            QTest::keyClick(m_window.get(), Qt::Key_Minus);
        QCOMPARE(m_window->scene().render.maxDepth, 1);
        const RayTree &tree = m_window->rayTreePick().tree();
        const RayTree expected = expectedTree();
        QCOMPARE(tree.rays.size(), expected.rays.size());
        QCOMPARE(tree.value, expected.value);
        int tooDeep = 0;
        for (const RayRecord &ray : tree.rays) {
            if (ray.traced())
                QVERIFY(ray.depth <= 1);
            tooDeep += ray.dropped == RayDrop::TooDeep ? 1 : 0;
        }
        QVERIFY2(tooDeep > 0, "the glass ball's depth-2 rays are dropped as too deep");
        // Y hides it.
        QTest::keyClick(m_window.get(), Qt::Key_Y);
        QVERIFY(!m_window->rayTreePick().hasTree());
        QVERIFY(!m_window->rayTreePick().isArmed());
    }
};

QTEST_MAIN(RayTreeWindowTest)
#include "test_ray_tree_window.moc"
