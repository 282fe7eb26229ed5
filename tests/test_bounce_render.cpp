// Tests for bounce_demo's frames (BounceScene drawn by HeadlessRender): each picture is
// checked against geometry and optics worked out independently of the drawing code —
// where the camera puts the ball, its mirror image and its shadow, and the colours
// OpenGL's lighting equation gives the document's materials.
//
// The sky is a uniform green test skybox, so sky, ball and floor can be told apart by
// colour: the chrome ball is grey, the floor blue, the floor over the sky green-blue.
#include "HeadlessRender.h"
#include "Materials.h"
#include "SceneLayout.h"
#include "support/TestSupport.h"
#include "test_bounce_support.h"

#include "image/ImageFile.h"

#include <QDir>
#include <QtTest>

using namespace rt;
using namespace rt::bounce;
using namespace rt::bounce::test;

Q_DECLARE_METATYPE(rt::Backend)

namespace {

constexpr int width = 320;
constexpr int height = 240;
constexpr int chrome = 0;

// A light-ball-free region: not within a few pixels of the light or its reflection.
bool nearLight(double x, double y, float thtDegrees)
{
    const glm::dvec3 light(layout::lightPosition(thtDegrees));
    const double reach
        = imageRadius(layout::lightBallRadius, glm::length(light - glm::dvec3(layout::eye)), height) + 4.0;
    const glm::dvec2 p(x, y);
    return glm::length(p - imagePoint(light, width, height)) < reach
        || glm::length(p - imagePoint(light * glm::dvec3(1, -1, 1), width, height)) < reach;
}

} // namespace

class BounceRenderTest : public QObject {
    Q_OBJECT

    std::string m_skyFolder;

    Image render(double time, int material, float tht, Backend backend = Backend::Egl)
    {
        FrameRequest request;
        request.width = width;
        request.height = height;
        request.time = time;
        request.backend = backend;
        request.scene.material = material;
        request.scene.lightAngleDegrees = tht;
        request.scene.skyboxFolders = {m_skyFolder};
        return renderFrame(request);
    }

private slots:
    void initTestCase()
    {
        const QString folder = rt::test::outputDir() + QStringLiteral("/green-sky");
        QDir().mkpath(folder);
        m_skyFolder = folder.toStdString();
        writeSolidSkybox(m_skyFolder, testSkyColour);
    }

    void ballAppearsWhereThePhysicsAndTheCameraPutIt_data()
    {
        QTest::addColumn<double>("time");
        QTest::addColumn<rt::Backend>("backend");
        for (double t : {0.0, 0.3, 0.5, 0.9, 7.77})
            QTest::addRow("egl t=%g", t) << t << Backend::Egl;
        for (double t : {0.3, 7.77})
            QTest::addRow("osmesa t=%g", t) << t << Backend::OsMesa;
    }
    void ballAppearsWhereThePhysicsAndTheCameraPutIt()
    {
        QFETCH(double, time);
        QFETCH(rt::Backend, backend);
        const float tht = 270.0f; // in front: the ball's visible side is lit
        const Image image = render(time, chrome, tht, backend);
        const glm::dvec3 centre = ballCentreAt(time);
        const glm::dvec2 expected = imagePoint(centre, width, height);
        const double radiusPx = imageRadius(layout::ballRadius, glm::length(centre - glm::dvec3(layout::eye)), height);
        // Chrome under a white light is grey; nothing else near it is.
        const PixelSet ball = greyBallPixels(image, centre, glm::dvec3(layout::lightPosition(tht)));
        const double expectedArea = 3.14159265358979 * radiusPx * radiusPx;
        const double offset = glm::length(ball.centroid - expected);
        qInfo("ball at (%.2f, %.2f), expected (%.2f, %.2f): off by %.3f px; %lld pixels, disc %.0f", ball.centroid.x,
            ball.centroid.y, expected.x, expected.y, offset, ball.count, expectedArea);
        keepImage(image, QStringLiteral("ball-t%1-%2").arg(time).arg(QString::fromStdString(backendName(backend))));
        QVERIFY2(offset < 0.5, "the ball's centroid is more than half a pixel from its projected centre");
        QVERIFY(std::abs(ball.count - expectedArea) < 0.08 * expectedArea);
    }

    void reflectionIsMirroredUnderTheFloorLine()
    {
        // At t = 0.5 the mirror image (0, -h, 0) lies wholly over the floor.
        const double time = 0.5;
        const float tht = 270.0f;
        const Image image = render(time, chrome, tht);
        keepImage(image, QStringLiteral("reflection"));
        const glm::dvec3 centre = ballCentreAt(time);
        const glm::dvec3 mirrored = centre * glm::dvec3(1, -1, 1);
        const glm::dvec2 expected = imagePoint(mirrored, width, height);
        const double radiusPx
            = imageRadius(layout::ballRadius, glm::length(mirrored - glm::dvec3(layout::eye)), height);
        QVERIFY(onFloorImage(expected + glm::dvec2(0, radiusPx + 1), width, height));

        // Through the floor the grey reflection shows instead of the green sky: the floor
        // over the sky is greener than it is blue-red, the floor over the ball is not.
        auto reflected = [&](int x, int y, const glm::dvec3 &c) {
            const glm::dvec2 p(x + 0.5, y + 0.5);
            return onFloorImage(p, width, height) && !nearLight(p.x, p.y, tht) && chroma(c) >= 0.04
                && c.g - 0.5 * (c.r + c.b) < 0.08;
        };
        const PixelSet reflection = selectPixels(image, reflected);
        const double expectedArea = 3.14159265358979 * radiusPx * radiusPx;
        const double offset = glm::length(reflection.centroid - expected);
        qInfo("reflection at (%.2f, %.2f), expected (%.2f, %.2f): off by %.3f px; %lld pixels, disc %.0f",
            reflection.centroid.x, reflection.centroid.y, expected.x, expected.y, offset, reflection.count,
            expectedArea);
        QVERIFY(offset < 0.75);
        QVERIFY(std::abs(reflection.count - expectedArea) < 0.1 * expectedArea);

        // Mirrored: the ball's highlight faces the light above it, the reflection's the
        // mirrored light below.
        const glm::dvec2 ballAt = imagePoint(centre, width, height);
        auto brightestNear = [&](const glm::dvec2 &p, double r) {
            glm::dvec2 best(0.0);
            double most = -1.0;
            for (int y = int(p.y - r); y <= int(p.y + r); ++y) {
                for (int x = int(p.x - r); x <= int(p.x + r); ++x) {
                    if (glm::length(glm::dvec2(x + 0.5, y + 0.5) - p) < r && luminance(pixel(image, x, y)) > most) {
                        most = luminance(pixel(image, x, y));
                        best = glm::dvec2(x + 0.5, y + 0.5);
                    }
                }
            }
            return best;
        };
        const glm::dvec2 ballHighlight = brightestNear(ballAt, radiusPx * 0.95);
        const glm::dvec2 mirrorHighlight = brightestNear(expected, radiusPx * 0.95);
        qInfo("highlights: ball %.1f px above its centre, reflection %.1f px below its centre",
            ballAt.y - ballHighlight.y, mirrorHighlight.y - expected.y);
        QVERIFY(ballHighlight.y < ballAt.y - 2.0);
        QVERIFY(mirrorHighlight.y > expected.y + 2.0);
    }

    void reflectionIsClippedToTheFloor_data()
    {
        QTest::addColumn<double>("time");
        QTest::addColumn<float>("tht");
        QTest::newRow("top, light right") << 0.0 << 0.0f;
        QTest::newRow("t=0.4, light front") << 0.4 << 270.0f;
        QTest::newRow("t=0.5, light behind") << 0.5 << 90.0f;
    }
    void reflectionIsClippedToTheFloor()
    {
        // Off the floor's image every pixel is sky, the ball or the light: the stencil
        // keeps the mirrored scene from showing past the floor's edge.
        QFETCH(double, time);
        QFETCH(float, tht);
        const Image image = render(time, chrome, tht);
        keepImage(image, QStringLiteral("clip-t%1-%2").arg(time).arg(double(tht)));
        const glm::dvec3 centre = ballCentreAt(time);
        const glm::dvec2 ballAt = imagePoint(centre, width, height);
        const double radiusPx = imageRadius(layout::ballRadius, glm::length(centre - glm::dvec3(layout::eye)), height);
        const PixelSet stray = selectPixels(image, [&](int x, int y, const glm::dvec3 &c) {
            const glm::dvec2 p(x + 0.5, y + 0.5);
            // One pixel of slack along the floor's edge, where rasterisation rounds.
            const bool nearFloor = onFloorImage(p, width, height)
                || onFloorImage(p + glm::dvec2(0, -1.5), width, height)
                || onFloorImage(p + glm::dvec2(1.5, 0), width, height)
                || onFloorImage(p + glm::dvec2(-1.5, 0), width, height);
            const bool ball = glm::length(p - ballAt) < radiusPx + 1.5;
            const glm::dvec2 lightAt = imagePoint(glm::dvec3(layout::lightPosition(tht)), width, height);
            const bool light = glm::length(p - lightAt) < 6.0;
            return !nearFloor && !ball && !light && !isTestSky(c);
        });
        qInfo("%lld pixels off the floor are neither sky, ball nor light", stray.count);
        QCOMPARE(stray.count, 0LL);
    }

    void lightsReflectionShowsOnTheFloorAndNotPastIt()
    {
        // Behind the ball (tht = 90) the light's mirror image is seen through the floor;
        // to the right (tht = 0) the line of sight to it passes beyond the floor's near
        // edge, where the sky must show.
        const double time = 0.5;
        const Image behind = render(time, chrome, 90.0f);
        const Image right = render(time, chrome, 0.0f);
        keepImage(behind, QStringLiteral("light-reflection-behind"));
        keepImage(right, QStringLiteral("light-reflection-right"));
        const glm::dvec3 mirroredBehind = glm::dvec3(layout::lightPosition(90.0f)) * glm::dvec3(1, -1, 1);
        const glm::dvec3 mirroredRight = glm::dvec3(layout::lightPosition(0.0f)) * glm::dvec3(1, -1, 1);
        const glm::dvec2 seenBehind = imagePoint(mirroredBehind, width, height);
        const glm::dvec2 seenRight = imagePoint(mirroredRight, width, height);
        QVERIFY(onFloorImage(seenBehind, width, height));
        QVERIFY(inImage(right, seenRight) && !onFloorImage(seenRight, width, height));

        // Half white through the floor: far brighter than the floor beside it.
        const double glow = luminance(pixelAt(behind, seenBehind));
        const double beside = luminance(pixelAt(behind, seenBehind + glm::dvec2(12, 0)));
        qInfo("mirrored light behind: %.3f vs floor %.3f; mirrored light right: (%.3f %.3f %.3f)", glow, beside,
            pixelAt(right, seenRight).r, pixelAt(right, seenRight).g, pixelAt(right, seenRight).b);
        QVERIFY(glow > beside + 0.2);
        QVERIFY(isTestSky(pixelAt(right, seenRight)));
    }

    void shadowLiesOnTheFloorWhereTheLightCastsIt_data()
    {
        QTest::addColumn<float>("tht");
        QTest::newRow("light right") << 0.0f;
        QTest::newRow("light left") << 180.0f;
        QTest::newRow("light front") << 270.0f;
    }
    void shadowLiesOnTheFloorWhereTheLightCastsIt()
    {
        QFETCH(float, tht);
        const double time = 0.4;
        const Image image = render(time, chrome, tht);
        keepImage(image, QStringLiteral("shadow-%1").arg(double(tht)));
        const glm::dvec3 light(layout::lightPosition(tht));
        const glm::dvec3 centre = ballCentreAt(time);

        // In the vertical plane through the light and the ball: the two rays from the
        // light tangent to the ball's circle meet the floor at the shadow's ends.
        const glm::dvec2 away = glm::normalize(glm::dvec2(centre.x - light.x, centre.z - light.z));
        const glm::dvec2 c2(glm::dot(glm::dvec2(centre.x - light.x, centre.z - light.z), away), centre.y - light.y);
        const double half = std::asin(layout::ballRadius / glm::length(c2));
        const double toCentre = std::atan2(c2.y, c2.x);
        auto floorReach = [&](double angle) { return -light.y / std::tan(angle); }; // horizontal run to y = 0
        // The steeper ray (further below the horizontal) lands nearer the light.
        const double nearEnd = floorReach(toCentre - half), farEnd = floorReach(toCentre + half);
        auto floorPoint = [&](double run, double side) {
            const glm::dvec2 across(-away.y, away.x);
            const glm::dvec2 xz = glm::dvec2(light.x, light.z) + run * away + side * across;
            return glm::dvec3(xz.x, 0.0, xz.y);
        };
        // Darkness: a point's luminance over that of floor points beside it, across the
        // light's direction, outside the shadow (its half-width is at most r L.y / (L.y - h)).
        const double sideStep = 1.5 * layout::ballRadius * light.y / (light.y - centre.y) + 0.3;
        auto darkness = [&](double run) {
            const double here = luminance(pixelAt(image, imagePoint(floorPoint(run, 0.0), width, height)));
            const double left = luminance(pixelAt(image, imagePoint(floorPoint(run, -sideStep), width, height)));
            const double right = luminance(pixelAt(image, imagePoint(floorPoint(run, sideStep), width, height)));
            return here / (0.5 * (left + right));
        };
        // Floor points the ball hides from the camera say nothing about the shadow.
        auto visible = [&](double run) {
            const glm::dvec3 p = floorPoint(run, 0.0), eye(layout::eye);
            const auto hit = hitSphere(eye, glm::normalize(p - eye), centre, layout::ballRadius + 0.05);
            return !hit || *hit > glm::length(p - eye);
        };
        const double inside[] = {nearEnd + 0.1, 0.5 * (nearEnd + farEnd), farEnd - 0.1};
        const double outside[] = {nearEnd - 0.2, farEnd + 0.2};
        int checked = 0;
        for (double run : inside) {
            if (!visible(run))
                continue;
            qInfo("inside the shadow, %.2f from the light: %.3f of its surroundings", run, darkness(run));
            QVERIFY(darkness(run) > 0.35 && darkness(run) < 0.65);
            ++checked;
        }
        for (double run : outside) {
            if (!visible(run))
                continue;
            qInfo("outside the shadow, %.2f from the light: %.3f of its surroundings", run, darkness(run));
            QVERIFY(darkness(run) > 0.85);
            ++checked;
        }
        QVERIFY(checked >= 3);
    }

    void shadowMovesWithTheLight()
    {
        // Where the shadow is for one light angle, the floor is lit for the other.
        const double time = 0.4;
        const glm::dvec3 centre = ballCentreAt(time);
        auto shadowCentre = [&](float tht) {
            const glm::dvec3 light(layout::lightPosition(tht));
            return light + (centre - light) * (light.y / (light.y - centre.y));
        };
        const Image right = render(time, chrome, 0.0f);
        const Image left = render(time, chrome, 180.0f);
        const glm::dvec2 underRight = imagePoint(shadowCentre(0.0f), width, height);
        const glm::dvec2 underLeft = imagePoint(shadowCentre(180.0f), width, height);
        const double rightAtOwn = luminance(pixelAt(right, underRight));
        const double rightAtOther = luminance(pixelAt(right, underLeft));
        const double leftAtOwn = luminance(pixelAt(left, underLeft));
        const double leftAtOther = luminance(pixelAt(left, underRight));
        qInfo("light right: shadow point %.3f, mirror point %.3f; light left: shadow point %.3f, mirror point %.3f",
            rightAtOwn, rightAtOther, leftAtOwn, leftAtOther);
        QVERIFY(underRight.x < underLeft.x - 20.0);
        QVERIFY(rightAtOwn < 0.65 * rightAtOther);
        QVERIFY(leftAtOwn < 0.65 * leftAtOther);
    }

    void materialsShowTheTablesColours_data()
    {
        QTest::addColumn<int>("k");
        for (int k = 0; k < materialCount; ++k)
            QTest::newRow(materialNames[k]) << k;
    }
    void materialsShowTheTablesColours()
    {
        // The ball at its top, lit from the front right; each pixel of the ball compared
        // with OpenGL's lighting equation at the sphere point its ray hits.
        QFETCH(int, k);
        const double time = 0.0;
        const float tht = 300.0f;
        const Image image = render(time, k, tht);
        keepImage(image, QStringLiteral("material-%1").arg(k + 1));
        const glm::dvec3 centre = ballCentreAt(time);
        const glm::dvec3 light(layout::lightPosition(tht));
        const BodyComparison body = compareBody(image, k, centre, light);
        qInfo("%s body: %d pixels, mean (%.3f %.3f %.3f), mean |error| (%.4f %.4f %.4f)", materialNames[k], body.count,
            body.meanColour.r, body.meanColour.g, body.meanColour.b, body.meanError.r, body.meanError.g,
            body.meanError.b);
        QVERIFY(body.count > 200);
        QVERIFY(body.meanError.r < 0.015 && body.meanError.g < 0.015 && body.meanError.b < 0.015);

        // Highlight: the brightest pixel near where N bisects the light and the eye has
        // there the colour the equation gives with N.H = 1.
        const glm::dvec3 spot = highlightPoint(centre, layout::ballRadius, light);
        const glm::dvec2 spotAt = imagePoint(spot, width, height);
        const glm::dvec3 expectedPeak = fixedFunctionColour(k, spot, glm::normalize(spot - centre), light);
        glm::dvec3 peak(0.0);
        glm::dvec2 peakAt(0.0);
        for (int y = int(spotAt.y) - 4; y <= int(spotAt.y) + 4; ++y) {
            for (int x = int(spotAt.x) - 4; x <= int(spotAt.x) + 4; ++x) {
                if (luminance(pixel(image, x, y)) > luminance(peak)) {
                    peak = pixel(image, x, y);
                    peakAt = glm::dvec2(x + 0.5, y + 0.5);
                }
            }
        }
        qInfo("%s highlight: (%.3f %.3f %.3f) at %.1f px from the predicted spot, expected (%.3f %.3f %.3f)",
            materialNames[k], peak.r, peak.g, peak.b, glm::length(peakAt - spotAt), expectedPeak.r, expectedPeak.g,
            expectedPeak.b);
        QVERIFY(glm::length(peakAt - spotAt) < 2.5);
        const glm::dvec3 peakError = glm::abs(peak - expectedPeak);
        QVERIFY(peakError.r < 0.06 && peakError.g < 0.06 && peakError.b < 0.06);
    }

    void lightIsAWhiteBallWhateverTheMaterial()
    {
        for (int k = 0; k < materialCount; ++k) {
            const Image image = render(0.3, k, 300.0f);
            const glm::dvec3 c = pixelAt(image, imagePoint(glm::dvec3(layout::lightPosition(300.0f)), width, height));
            QCOMPARE(c, glm::dvec3(1.0));
        }
    }
};

QTEST_GUILESS_MAIN(BounceRenderTest)
#include "test_bounce_render.moc"
