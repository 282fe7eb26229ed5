// Tests for app/window/AccuracyPanel: the live accuracy panel's setting steps stay in the
// scene format's ranges (scene/RenderSettingRanges.h), its PSNR is the analytic one of a
// known image pair, and its rays per second is rays over frame time.
#include "window/AccuracyPanel.h"

#include "scene/RenderSettingRanges.h"

#include <QtTest>

#include <cmath>

using namespace rt;

namespace {

Image filled(int width, int height, float value)
{
    Image image(width, height);
    std::fill(image.pixels.begin(), image.pixels.end(), value);
    return image;
}

// Steps q with step in direction n times.
QualitySettings stepped(QualitySettings q, QualitySettings (*step)(QualitySettings, int), int direction, int n)
{
    for (int i = 0; i < n; ++i)
        q = step(q, direction);
    return q;
}

} // namespace

class AccuracyPanelTest : public QObject {
    Q_OBJECT
private slots:
    void integerStepsStopAtTheSceneFormatsRanges()
    {
        const QualitySettings start;
        QCOMPARE(stepped(start, qualityStep::maxDepth, +1, 100).render.maxDepth, renderRange::maxDepth.max);
        QCOMPARE(stepped(start, qualityStep::maxDepth, -1, 100).render.maxDepth, renderRange::maxDepth.min);
        QCOMPARE(stepped(start, qualityStep::queueSize, +1, 100).render.queueSize, renderRange::queueSize.max);
        QCOMPARE(stepped(start, qualityStep::queueSize, -1, 100).render.queueSize, renderRange::queueSize.min);
        QCOMPARE(stepped(start, qualityStep::samplesPerPixel, +1, 100).render.samplesPerPixel,
            renderRange::samplesPerPixel.max);
        QCOMPARE(stepped(start, qualityStep::samplesPerPixel, -1, 100).render.samplesPerPixel,
            renderRange::samplesPerPixel.min);
        QCOMPARE(stepped(start, qualityStep::lightSamples, +1, 100).lightSamples, renderRange::lightSamples.max);
        QCOMPARE(stepped(start, qualityStep::lightSamples, -1, 100).lightSamples, renderRange::lightSamples.min);
        // One step doubles a count and one back halves it again.
        QCOMPARE(qualityStep::queueSize(start, +1).render.queueSize, 2 * start.render.queueSize);
        QCOMPARE(
            qualityStep::queueSize(qualityStep::queueSize(start, +1), -1).render.queueSize, start.render.queueSize);
        QCOMPARE(qualityStep::maxDepth(start, -1).render.maxDepth, start.render.maxDepth - 1);
    }

    void minPowerStepsByPowersOfTenAndBack()
    {
        QualitySettings q; // min_power 0.001
        QCOMPARE(qualityStep::minPower(q, +1).render.minPower, 0.01);
        QCOMPARE(qualityStep::minPower(qualityStep::minPower(q, +1), -1).render.minPower, 0.001);
        QCOMPARE(stepped(q, qualityStep::minPower, +1, 10).render.minPower, qualityStep::minPowerHighest);
        QCOMPARE(stepped(q, qualityStep::minPower, -1, 10).render.minPower, qualityStep::minPowerLowest);
        // The scene format allows 0 (never cut): the first step up starts from the lowest.
        q.render.minPower = 0.0;
        QCOMPARE(qualityStep::minPower(q, +1).render.minPower, 10 * qualityStep::minPowerLowest);
    }

    void resolutionDivisorHalvesAndDoublesWithinOneToEight()
    {
        const QualitySettings full;
        QCOMPARE(qualityStep::resolution(full, +1).resolutionDivisor, 1);
        QCOMPARE(qualityStep::resolution(full, -1).resolutionDivisor, 2);
        QCOMPARE(stepped(full, qualityStep::resolution, -1, 10).resolutionDivisor, qualityStep::maxResolutionDivisor);
        QCOMPARE(qualityStep::resolution(qualityStep::resolution(full, -1), +1).resolutionDivisor, 1);
    }

    void lightSamplesApplyToAreaLightsOnly()
    {
        Scene scene;
        scene.lights.resize(2);
        scene.lights[0].radius = 0.0; // a point light: one shadow ray whatever samples says
        scene.lights[1].radius = 0.5;
        scene.lights[1].samples = 4;
        QCOMPARE(qualityOf(scene).lightSamples, 4);
        QualitySettings q = qualityOf(scene);
        q.lightSamples = 16;
        const Scene changed = withQuality(scene, q);
        QCOMPARE(changed.lights[0].samples, 1);
        QCOMPARE(changed.lights[1].samples, 16);
        QVERIFY(qualityOf(changed) == q);
    }

    void psnrOfAKnownPairIsTheAnalyticValue()
    {
        // Every channel off by 0.1: MSE 0.01, PSNR = 10 log10(1 / 0.01) = 20 dB.
        AccuracyPanel panel;
        panel.start(QualitySettings(), Camera());
        panel.measureFrame(QualitySettings(), filled(8, 6, 0.6f));
        QVERIFY(!panel.psnr()); // no reference yet
        panel.setReference(filled(8, 6, 0.5f), Camera());
        panel.measureFrame(QualitySettings(), filled(8, 6, 0.6f));
        QVERIFY(panel.psnr());
        QVERIFY2(std::abs(*panel.psnr() - 20.0) < 1e-4, qPrintable(QString::number(*panel.psnr())));
        QVERIFY(panel.lines(QualitySettings(), 32, 32).back().contains(QStringLiteral("20.0 dB")));
    }

    void aFrameAtLowerResolutionIsComparedEnlarged()
    {
        // A 2x2 frame against the 4x4 reference of its pixels repeated: identical.
        // Pixel (x, y) of the frame, channel k, is 0.1 (2y + x + k).
        const auto value = [](int x, int y, int k) { return 0.1f * static_cast<float>(y * 2 + x + k); };
        Image frame(2, 2), reference(4, 4);
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 4; ++x)
                for (int k = 0; k < 3; ++k)
                    reference.pixels[reference.index(x, y) + static_cast<std::size_t>(k)] = value(x / 2, y / 2, k);
        for (int y = 0; y < 2; ++y)
            for (int x = 0; x < 2; ++x)
                for (int k = 0; k < 3; ++k)
                    frame.pixels[frame.index(x, y) + static_cast<std::size_t>(k)] = value(x, y, k);
        QCOMPARE(enlargeNearest(frame, 4, 4).pixels, reference.pixels);
        AccuracyPanel panel;
        panel.setReference(reference, Camera());
        panel.measureFrame(qualityStep::resolution(QualitySettings(), -1), frame);
        QVERIFY(panel.psnr() && std::isinf(*panel.psnr()));
    }

    void raysPerSecondAreRaysOverFrameTime()
    {
        AccuracyPanel panel;
        QCOMPARE(panel.raysPerSecond(), 0.0);
        panel.measureTime(10.0, 1000000);
        QCOMPARE(panel.raysPerSecond(), 1e8);
        QVERIFY(panel.lines(QualitySettings(), 0, 32).join(' ').contains(QStringLiteral("100.00 Mrays/s")));
    }

    void aMovedCameraNeedsANewReference()
    {
        AccuracyPanel panel;
        Camera camera;
        panel.setReference(filled(2, 2, 0.5f), camera);
        QVERIFY(panel.isReferenceFor(camera));
        camera.position.x += 1.0;
        QVERIFY(!panel.isReferenceFor(camera));
    }
};

QTEST_GUILESS_MAIN(AccuracyPanelTest)
#include "test_accuracy_panel.moc"
