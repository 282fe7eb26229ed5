// Tests for app/image/ImageCompare: the metrics every render comparison relies on.
#include "image/ImageCompare.h"
#include "support/TestSupport.h"

#include <QtTest>

#include <cmath>
#include <limits>

using namespace rt;

class ImageCompareTest : public QObject {
    Q_OBJECT
private slots:
    void identicalImagesHaveInfinitePsnr()
    {
        Image a(4, 3);
        a.set(1, 1, {0.5f, 0.25f, 1.0f});
        const ImageDifference d = compareImages(a, a, 0.0);
        QVERIFY(std::isinf(d.psnr));
        QCOMPARE(d.maxAbs, 0.0);
        QCOMPARE(d.fractionOver, 0.0);
    }

    void uniformOffsetGivesAnalyticPsnr()
    {
        // Every channel off by 0.01: RMSE 0.01, PSNR = -20 log10(0.01) = 40 dB.
        Image a(8, 8), b(8, 8);
        for (float &v : a.pixels)
            v = 0.5f;
        for (float &v : b.pixels)
            v = 0.51f;
        const ImageDifference d = compareImages(a, b, 0.005);
        QVERIFY2(std::abs(d.psnr - 40.0) < 1e-3, qPrintable(QString::fromStdString(d.summary())));
        QCOMPARE(d.fractionOver, 1.0);
    }

    void onePixelOverThresholdIsCounted()
    {
        Image a(10, 10), b(10, 10);
        b.set(3, 7, {0.0f, 0.2f, 0.0f});
        const ImageDifference d = compareImages(a, b, 0.1);
        QCOMPARE(d.fractionOver, 0.01);
        QCOMPARE(d.worstX, 3);
        QCOMPARE(d.worstY, 7);
    }

    void nanIsCountedAndNeverPasses()
    {
        Image a(2, 2), b(2, 2);
        a.pixels[4] = std::numeric_limits<float>::quiet_NaN();
        const ImageDifference d = compareImages(a, b, 1.0);
        QCOMPARE(d.nonFinite, 1LL);
        QVERIFY(d.fractionOver > 0.0);
    }
};

QTEST_GUILESS_MAIN(ImageCompareTest)
#include "test_image_compare.moc"
