// Tests for app/window/ResolutionGovernor: the frame-time budget of a moving view.
#include "window/ResolutionGovernor.h"

#include <QtTest>

#include <cmath>
#include <functional>

using namespace rt;

namespace {

// Runs the governor against a tracer whose frame time is cost(scale) and returns the
// frame times of the last frames, after it had frames to settle.
QVector<double> run(ResolutionGovernor &governor, const std::function<double(double)> &cost, int frames)
{
    QVector<double> times;
    for (int i = 0; i < frames; ++i) {
        const double scale = governor.scale();
        const double ms = cost(scale);
        governor.addFrame(ms, scale);
        times << ms;
    }
    return times.mid(frames / 2);
}

} // namespace

class ResolutionGovernorTest : public QObject {
    Q_OBJECT
private slots:
    void fullResolutionBeforeAnyFrame()
    {
        const ResolutionGovernor governor;
        QCOMPARE(governor.scale(), 1.0);
        QCOMPARE(governor.budgetMs(), ResolutionGovernor::defaultBudgetMs);
    }

    void aCheapSceneStaysAtFullResolution()
    {
        ResolutionGovernor governor(50.0);
        run(
            governor, [](double s) { return 20.0 * s * s; }, 10);
        QCOMPARE(governor.scale(), 1.0);
    }

    void aSlowTracerIsScaledIntoTheBudget()
    {
        // 640x480 on llvmpipe: about 120 ms a full frame, so sqrt(50/120) = 0.645 fits.
        ResolutionGovernor governor(50.0);
        const QVector<double> times = run(
            governor, [](double s) { return 120.0 * s * s; }, 20);
        qInfo("scale %.4f, settled frames %.1f .. %.1f ms", governor.scale(), times.first(), times.last());
        QVERIFY(governor.scale() <= std::sqrt(50.0 / 120.0));
        QVERIFY(governor.scale() > std::sqrt(50.0 / 120.0) - ResolutionGovernor::scaleStep);
        for (double ms : times)
            QVERIFY2(ms <= 50.0, qPrintable(QString::number(ms)));
    }

    void fixedCostsAreAbsorbedByFeedback()
    {
        // A frame has overhead that does not scale (overlay, swap): the estimate per
        // full frame grows as the scale falls, and the frames still end within budget.
        ResolutionGovernor governor(50.0);
        const QVector<double> times = run(
            governor, [](double s) { return 8.0 + 150.0 * s * s; }, 40);
        qInfo("scale %.4f, settled frame %.1f ms", governor.scale(), times.last());
        for (double ms : times)
            QVERIFY2(ms <= 50.0, qPrintable(QString::number(ms)));
        QVERIFY(times.last() > 35.0); // and does not give away much more than it must
    }

    void anImpossibleBudgetStopsAtTheMinimumScale()
    {
        ResolutionGovernor governor(50.0, 0.25);
        run(
            governor, [](double s) { return 5000.0 * s * s; }, 20);
        QCOMPARE(governor.scale(), 0.25);
    }

    void followsAJumpInCostWithinAFewFrames()
    {
        ResolutionGovernor governor(50.0);
        run(
            governor, [](double s) { return 60.0 * s * s; }, 20);
        const double before = governor.scale();
        // Fullscreen: three times the pixels at every scale.
        const QVector<double> after = run(
            governor, [](double s) { return 180.0 * s * s; }, 10);
        qInfo("scale %.4f -> %.4f", before, governor.scale());
        QVERIFY(governor.scale() < before);
        QVERIFY(after.last() <= 50.0);
    }

    void scalesAreWholeSteps()
    {
        ResolutionGovernor governor(50.0);
        governor.addFrame(97.0, 1.0);
        const double steps = governor.scale() / ResolutionGovernor::scaleStep;
        QCOMPARE(steps, std::round(steps));
    }

    void resetForgetsTheCost()
    {
        ResolutionGovernor governor(50.0);
        governor.addFrame(400.0, 1.0);
        QVERIFY(governor.scale() < 1.0);
        governor.reset();
        QCOMPARE(governor.scale(), 1.0);
        QCOMPARE(governor.fullFrameMs(), 0.0);
    }

    void meaninglessTimesAreIgnored()
    {
        ResolutionGovernor governor(50.0);
        governor.addFrame(0.0, 1.0);
        governor.addFrame(std::nan(""), 1.0);
        governor.addFrame(10.0, 0.0);
        QCOMPARE(governor.fullFrameMs(), 0.0);
    }
};

QTEST_APPLESS_MAIN(ResolutionGovernorTest)
#include "test_resolution_governor.moc"
