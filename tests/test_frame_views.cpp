// The teaching views (scene/FrameView.h, docs/views.md): glsl.frag's raw view data against
// the CPU reference's, which counts its rays and reports its hits on its own.
//   heatmap: per pixel the queue rays and the shadow rays; a pixel counts as differing
//     when either count differs at all. At most 0.5% of pixels may (edges where float
//     and double could disagree on a hit, or on the side of a light; none did on these
//     scenes when this was written), the frame's totals within 0.5%;
//   normals: every component within 1e-3, but for at most 1% of pixels (silhouettes);
//   depth: within 1e-3 (scene units), but for at most 1% of pixels;
//   object id: the same object, but for at most 1% of pixels.
// And the pictures made of the data (views/ViewColours).
#include "context/HeadlessContext.h"
#include "gl/RayRenderer.h"
#include "image/ImageCompare.h"
#include "reference/ReferenceTracer.h"
#include "scene/SceneLoader.h"
#include "support/TestSupport.h"
#include "views/ViewColours.h"

#include <QtTest>

#include <cmath>
#include <memory>
#include <set>

using namespace rt;

namespace {

constexpr int width = 96, height = 72;
constexpr double maxCountMismatch = 0.005, maxTotalsError = 0.005;
constexpr double geometryTolerance = 1e-3, maxGeometryMismatch = 0.01;

Scene sampleScene(const char *name)
{
    return loadSceneFile((test::scenesDir() + QLatin1Char('/') + QLatin1String(name)).toStdString());
}

double relativeError(long long actual, long long expected)
{
    return expected == 0 ? (actual == 0 ? 0.0 : 1.0)
                         : std::abs(static_cast<double>(actual - expected)) / static_cast<double>(expected);
}

} // namespace

class FrameViewsTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;
    std::unique_ptr<RayRenderer> m_renderer;

    Image renderView(const Scene &scene, FrameView view)
    {
        m_renderer->setScene(scene);
        m_renderer->setView(view);
        Image image = m_renderer->renderImage(width, height);
        m_renderer->setView(FrameView::Shaded);
        return image;
    }

    void checkAgainstReference(
        const QString &name, const Image &glsl, const Image &reference, double threshold, double fractionAtMost)
    {
        const QString why = test::imagesDisagree(name, glsl, reference, threshold, fractionAtMost);
        QVERIFY2(why.isEmpty(), qPrintable(why));
    }

private slots:
    void initTestCase()
    {
        m_context = createHeadlessContext(Backend::Egl, GlProfile::Core);
        m_renderer = std::make_unique<RayRenderer>(m_context->resolver());
    }

    void cleanupTestCase()
    {
        m_renderer.reset();
        m_context.reset();
    }

    void heatmapCountsMatchReference_data()
    {
        QTest::addColumn<QString>("scene");
        // Glass, a mirror, a box and a textured floor; a disc light of many samples.
        QTest::newRow("default") << QStringLiteral("default.json");
        QTest::newRow("soft_shadows") << QStringLiteral("soft_shadows.json");
    }

    void heatmapCountsMatchReference()
    {
        QFETCH(QString, scene);
        const Scene loaded = sampleScene(qPrintable(scene));
        const Image glsl = renderView(loaded, FrameView::Heatmap);
        const Image reference = renderReferenceView(loaded, FrameView::Heatmap, width, height, 2);
        checkAgainstReference(scene + QStringLiteral("-heatmap"), glsl, reference, 0.5, maxCountMismatch);
        const HeatmapTotals ours = heatmapTotals(glsl), theirs = heatmapTotals(reference);
        qInfo("queue rays %lld (reference %lld), shadow rays %lld (reference %lld), most per pixel %d (%d)",
            ours.queueRays, theirs.queueRays, ours.shadowRays, theirs.shadowRays, ours.maxRaysPerPixel,
            theirs.maxRaysPerPixel);
        QVERIFY(theirs.queueRays >= static_cast<long long>(width) * height); // a primary ray per pixel at least
        QVERIFY(relativeError(ours.queueRays, theirs.queueRays) <= maxTotalsError);
        QVERIFY(relativeError(ours.shadowRays, theirs.shadowRays) <= maxTotalsError);
    }

    void heatmapCountsEverySampleOfAPixel()
    {
        // Four samples per pixel over a sky-only view: exactly four primary rays each.
        Scene scene = sampleScene("glass_ball.json");
        scene.spheres.clear();
        scene.render.samplesPerPixel = 4;
        const HeatmapTotals totals = heatmapTotals(renderView(scene, FrameView::Heatmap));
        QCOMPARE(totals.queueRays, 4LL * width * height);
        QCOMPARE(totals.shadowRays, 0LL);
        QCOMPARE(totals.maxRaysPerPixel, 4);
    }

    void geometryViewsMatchReferenceHits_data()
    {
        QTest::addColumn<int>("view");
        QTest::newRow("normals") << static_cast<int>(FrameView::Normals);
        QTest::newRow("depth") << static_cast<int>(FrameView::Depth);
        QTest::newRow("id") << static_cast<int>(FrameView::ObjectId);
    }

    void geometryViewsMatchReferenceHits()
    {
        QFETCH(int, view);
        const auto which = static_cast<FrameView>(view);
        const Scene scene = sampleScene("default.json"); // spheres, a plane and a box
        const Image glsl = renderView(scene, which);
        const Image reference = renderReferenceView(scene, which, width, height, 2);
        const double threshold = which == FrameView::ObjectId ? 0.5 : geometryTolerance;
        checkAgainstReference(
            QString::fromStdString(frameViewName(which)), glsl, reference, threshold, maxGeometryMismatch);
        if (which == FrameView::ObjectId) {
            // Numbers from 0 (the sky) to the box, the scene's last object, and no other.
            std::set<int> seen;
            for (std::size_t i = 0; i < glsl.pixels.size(); i += 3)
                seen.insert(static_cast<int>(std::lround(glsl.pixels[i])));
            const int objects = static_cast<int>(scene.spheres.size() + scene.planes.size() + scene.boxes.size());
            QCOMPARE(*seen.begin(), 0);
            QCOMPARE(*seen.rbegin(), objects);
            QVERIFY(seen.size() >= 5);
        }
    }

    void shadedViewIsUnchangedAfterAnotherView()
    {
        const Scene scene = sampleScene("default.json");
        m_renderer->setScene(scene);
        const Image before = m_renderer->renderImage(width, height);
        renderView(scene, FrameView::Heatmap);
        const Image after = m_renderer->renderImage(width, height);
        QCOMPARE(compareImages(after, before, 0.0).maxAbs, 0.0);
    }

    void heatRampRunsFromBlackToBrightAndGetsLighter()
    {
        QCOMPARE(heatRamp(0.0), glm::vec3(0.0f));
        const auto lightness = [](const glm::vec3 &c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; };
        float previous = -1.0f;
        for (int k = 0; k <= 100; ++k) {
            const float now = lightness(heatRamp(k / 100.0));
            QVERIFY2(now > previous, qPrintable(QStringLiteral("ramp darker at %1").arg(k / 100.0)));
            previous = now;
        }
        QVERIFY(previous > 0.9f);
    }

    void heatmapPictureScalesToTheFramesLargestCount()
    {
        Image data(2, 1);
        data.set(0, 0, {3, 1, 4}); // 3 queue rays, 1 shadow ray
        data.set(1, 0, {8, 0, 8});
        const HeatmapTotals totals = heatmapTotals(data);
        QCOMPARE(totals.queueRays, 11LL);
        QCOMPARE(totals.shadowRays, 1LL);
        QCOMPARE(totals.maxRaysPerPixel, 8);
        const Image picture = colourView(FrameView::Heatmap, data);
        QCOMPARE(heatRampPosition(8, 8), 1.0);
        QCOMPARE(heatRampPosition(0, 8), 0.0);
        QVERIFY(std::abs(heatRampPosition(4, 8) - std::log(5.0) / std::log(9.0)) < 1e-12);
        QCOMPARE(picture.at(0, 0), heatRamp(heatRampPosition(4, 8)));
        QCOMPARE(picture.at(1, 0), heatRamp(1.0));
    }
};

QTEST_GUILESS_MAIN(FrameViewsTest)
#include "test_frame_views.moc"
