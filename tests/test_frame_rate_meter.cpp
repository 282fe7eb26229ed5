// Tests for app/ui/FrameRateMeter: the frame rate the windows show, on given frame times.
#include "ui/FrameRateMeter.h"

#include <QtTest>

using namespace rt;

class FrameRateMeterTest : public QObject {
    Q_OBJECT
private slots:
    void noRateBeforeTwoFrames()
    {
        FrameRateMeter meter;
        QCOMPARE(meter.framesPerSecond(), 0.0);
        meter.addFrame(5.0);
        QCOMPARE(meter.framesPerSecond(), 0.0);
    }

    void steadyFramesGiveTheirRate()
    {
        FrameRateMeter meter;
        for (int i = 0; i <= 120; ++i)
            meter.addFrame(10.0 + i / 60.0);
        QVERIFY(std::abs(meter.framesPerSecond() - 60.0) < 1e-9);
    }

    void onlyTheLastSecondCounts()
    {
        // Two seconds at 10 frames/s, then one at 40: the rate is the new one.
        FrameRateMeter meter;
        double t = 0.0;
        for (int i = 0; i < 20; ++i, t += 0.1)
            meter.addFrame(t);
        for (int i = 0; i < 40; ++i, t += 0.025)
            meter.addFrame(t);
        qInfo("rate %.3f frames/s", meter.framesPerSecond());
        QVERIFY(std::abs(meter.framesPerSecond() - 40.0) < 1e-6);
    }

    void slowFramesAreMeasuredOverTheLastInterval()
    {
        FrameRateMeter meter;
        meter.addFrame(0.0);
        meter.addFrame(2.5);
        meter.addFrame(5.0);
        QVERIFY(std::abs(meter.framesPerSecond() - 0.4) < 1e-12);
    }
};

QTEST_GUILESS_MAIN(FrameRateMeterTest)
#include "test_frame_rate_meter.moc"
