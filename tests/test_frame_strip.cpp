// Tests for app/image/FrameStrip: frames side by side with gaps, pixel for pixel, and
// the refusals of frames that cannot make one strip.
#include "image/FrameStrip.h"

#include <QtTest>

using namespace rt;

namespace {

Image filled(int width, int height, const glm::vec3 &color)
{
    Image image(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            image.set(x, y, color);
    return image;
}

} // namespace

class FrameStripTest : public QObject {
    Q_OBJECT
private slots:
    void framesSitLeftToRightWithGapsBetween()
    {
        const glm::vec3 red(1, 0, 0), green(0, 1, 0), white(1, 1, 1);
        Image first = filled(3, 2, red);
        first.set(2, 1, glm::vec3(0.5f)); // its bottom right corner, to see where it lands
        const Image strip = frameStrip({first, filled(2, 2, green)}, 1, white);
        QCOMPARE(strip.width, 3 + 1 + 2);
        QCOMPARE(strip.height, 2);
        QCOMPARE(strip.at(0, 0), red);
        QCOMPARE(strip.at(2, 1), glm::vec3(0.5f));
        QCOMPARE(strip.at(3, 0), white);
        QCOMPARE(strip.at(3, 1), white);
        QCOMPARE(strip.at(4, 0), green);
        QCOMPARE(strip.at(5, 1), green);
    }

    void oneFrameIsItself()
    {
        const Image frame = filled(4, 3, glm::vec3(0.25f));
        QCOMPARE(frameStrip({frame}, 8, glm::vec3(1.0f)).pixels, frame.pixels);
    }

    void framesThatMakeNoStripAreRefused()
    {
        QVERIFY_EXCEPTION_THROWN(frameStrip({}, 1, glm::vec3(1.0f)), std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(
            frameStrip({filled(2, 2, glm::vec3(0.0f)), filled(2, 3, glm::vec3(0.0f))}, 1, glm::vec3(1.0f)),
            std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(frameStrip({Image()}, 1, glm::vec3(1.0f)), std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(
            frameStrip({filled(2, 2, glm::vec3(0.0f))}, -1, glm::vec3(1.0f)), std::invalid_argument);
    }
};

QTEST_GUILESS_MAIN(FrameStripTest)
#include "test_frame_strip.moc"
