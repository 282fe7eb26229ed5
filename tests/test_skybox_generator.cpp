// Tests for skyboxes/generator: every texel looks where OpenGL's cube-map table says,
// the orientation pattern shows each face's colour and reads unmirrored from inside,
// and a run reproduces the committed images exactly.
#include "generator/Catalogue.h"
#include "generator/CubeFace.h"
#include "image/ImageCompare.h"
#include "image/ImageFile.h"
#include "skybox/CubeMap.h"
#include "skybox/SkyboxLoader.h"
#include "support/TestSupport.h"

#include <QDir>
#include <QtTest>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <array>
#include <cmath>
#include <functional>

using namespace rt;

namespace {

constexpr int testSize = 64;
constexpr int committedSize = 512;

struct FaceCoordinates {
    int face;
    double s;
    double t;
};

// The forward lookup, written here independently of the generator: OpenGL 4.6 §8.13,
// table 8.19 (major axis picks the face, ties to X, then Y, then Z as
// docs/tracing-conventions.md says), t = 0 the image's top row.
FaceCoordinates cubeMapLookup(const glm::dvec3 &d)
{
    const double ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
    int face;
    double sc, tc, ma;
    if (ax >= ay && ax >= az) {
        face = d.x >= 0.0 ? 0 : 1;
        sc = d.x >= 0.0 ? -d.z : d.z;
        tc = -d.y;
        ma = ax;
    } else if (ay >= az) {
        face = d.y >= 0.0 ? 2 : 3;
        sc = d.x;
        tc = d.y >= 0.0 ? d.z : -d.z;
        ma = ay;
    } else {
        face = d.z >= 0.0 ? 4 : 5;
        sc = d.z >= 0.0 ? d.x : -d.x;
        tc = -d.y;
        ma = az;
    }
    return {face, (sc / ma + 1.0) / 2.0, (tc / ma + 1.0) / 2.0};
}

// How a viewer at the cube's centre, with the scene format's right-handed camera
// (right = forward x up), faces each face: side faces with +Y up; +Y looking up from
// facing -Z (+Z at the top of the view), -Y looking down (-Z at the top).
struct FaceView {
    glm::dvec3 forward;
    glm::dvec3 up;
};
const std::array<FaceView, 6> faceViews = {{
    {{1, 0, 0}, {0, 1, 0}},
    {{-1, 0, 0}, {0, 1, 0}},
    {{0, 1, 0}, {0, 0, 1}},
    {{0, -1, 0}, {0, 0, -1}},
    {{0, 0, 1}, {0, 1, 0}},
    {{0, 0, -1}, {0, 1, 0}},
}};

bool isSideFace(int face)
{
    return face != 2 && face != 3;
}

// (right, up) coordinates on the view plane at distance 1, as the viewer sees them.
glm::dvec2 viewCoordinates(int face, const glm::dvec3 &d)
{
    const FaceView &view = faceViews[static_cast<std::size_t>(face)];
    const glm::dvec3 right = glm::cross(view.forward, view.up);
    const double depth = glm::dot(d, view.forward);
    return {glm::dot(d, right) / depth, glm::dot(d, view.up) / depth};
}

// The orientation pattern's labels and arrows are pure white; nothing else is.
bool isLabelInk(const glm::vec3 &c)
{
    return c.r > 0.9f && c.g > 0.9f && c.b > 0.9f;
}

glm::dvec3 meanColour(const Image &image)
{
    glm::dvec3 sum(0.0);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x)
            sum += glm::dvec3(image.at(x, y));
    }
    return sum / double(image.width * image.height);
}

QString describe(const glm::dvec3 &c)
{
    return QStringLiteral("(%1, %2, %3)").arg(c.r).arg(c.g).arg(c.b);
}

const skygen::SkyboxSet &skyboxSet(const std::string &name)
{
    for (const auto &set : skygen::skyboxSets()) {
        if (set.name == name)
            return set;
    }
    throw std::invalid_argument("no skybox set " + name);
}

const skygen::TextureSet &textureSet(const std::string &name)
{
    for (const auto &texture : skygen::textureSets()) {
        if (texture.name == name)
            return texture;
    }
    throw std::invalid_argument("no texture " + name);
}

// Compares a freshly rendered image with the committed file after the same 8-bit
// write, so only a real change in the generator shows; saves both on a mismatch.
void verifyReproduces(const Image &rendered, const std::string &committedPath, const QString &name)
{
    const QString extension = QFileInfo(QString::fromStdString(committedPath)).suffix();
    const std::string regeneratedPath = (test::outputDir() + "/" + name + "." + extension).toStdString();
    writeImage(regeneratedPath, rendered);
    const Image regenerated = readImage(regeneratedPath, 4096);
    const Image committed = readImage(committedPath, 4096);
    QCOMPARE(regenerated.width, committed.width);
    QCOMPARE(regenerated.height, committed.height);
    const ImageDifference d = compareImages(regenerated, committed, 0.0);
    qInfo("%s vs %s: %s", qPrintable(name), committedPath.c_str(), d.summary().c_str());
    if (d.maxAbs != 0.0)
        QFAIL(qPrintable(QStringLiteral("%1 differs from %2 (%3); images in %4")
                             .arg(name, QString::fromStdString(committedPath), QString::fromStdString(d.summary()),
                                 test::saveFailedComparison(name, regenerated, committed))));
}

} // namespace

class SkyboxGeneratorTest : public QObject {
    Q_OBJECT

    QString m_root; // a complete regeneration at testSize

    CubeMap regenerated(const std::string &name) const
    {
        return loadCubeMap((m_root + "/skyboxes/").toStdString() + name, 4096);
    }

private slots:
    void initTestCase()
    {
        m_root = test::outputDir() + QStringLiteral("/generated");
        QDir(m_root).removeRecursively();
        for (const auto &set : skygen::skyboxSets())
            skygen::writeSkyboxSet(set, m_root.toStdString(), testSize);
        for (const auto &texture : skygen::textureSets())
            skygen::writeTexture(texture, m_root.toStdString(), testSize);
    }

    void everyTexelDirectionRoundTripsThroughTable819()
    {
        double worst = 0.0;
        for (int face = 0; face < 6; ++face) {
            for (int y = 0; y < testSize; ++y) {
                for (int x = 0; x < testSize; ++x) {
                    const glm::dvec3 d = skygen::texelDirection(face, x, y, testSize);
                    QVERIFY(std::abs(glm::length(d) - 1.0) < 1e-12);
                    const FaceCoordinates back = cubeMapLookup(d);
                    if (back.face != face)
                        QFAIL(qPrintable(
                            QStringLiteral("face %1 texel (%2, %3) looks along %4, which the table sends to face %5")
                                .arg(face)
                                .arg(x)
                                .arg(y)
                                .arg(describe(d))
                                .arg(back.face)));
                    worst = std::max(
                        {worst, std::abs(back.s - (x + 0.5) / testSize), std::abs(back.t - (y + 0.5) / testSize)});
                }
            }
        }
        qInfo("largest (s, t) round-trip error over 6 x %d^2 texels: %g", testSize, worst);
        QVERIFY(worst < 1e-12);
    }

    void topRowsPointWhereTheSceneFormatSays()
    {
        // "the top row of px, nx, pz and nz is toward +Y; the top row of py is toward -Z
        // and of ny toward +Z": the middle texels of the top and bottom rows lean that way
        // and the other way, by about 45 degrees.
        const std::array<glm::dvec3, 6> towardTop
            = {{{0, 1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}, {0, 1, 0}, {0, 1, 0}}};
        for (int face = 0; face < 6; ++face) {
            const glm::dvec3 &toward = towardTop[static_cast<std::size_t>(face)];
            const glm::dvec3 top = skygen::texelDirection(face, testSize / 2, 0, testSize);
            const glm::dvec3 bottom = skygen::texelDirection(face, testSize / 2, testSize - 1, testSize);
            QVERIFY2(glm::dot(top, toward) > 0.6 && glm::dot(bottom, toward) < -0.6,
                qPrintable(QStringLiteral("face %1: top row looks along %2, bottom row along %3")
                               .arg(face)
                               .arg(describe(top), describe(bottom))));
        }
    }

    void regeneratedSetsAreCompleteCubeMapsOfTheRequestedSize()
    {
        for (const auto &set : skygen::skyboxSets()) {
            const CubeMap cube = regenerated(set.name);
            QCOMPARE(cube.size(), testSize);
            for (const Image &face : cube.faces)
                QCOMPARE(face.height, testSize);
        }
        const Image planet = readImage(skygen::textureFilePath(textureSet("planet"), m_root.toStdString()), 4096);
        QCOMPARE(planet.width, testSize);
        QCOMPARE(planet.height, testSize / 2);
    }

    void orientationFacesShowTheirBaseColours()
    {
        // +X red, -X cyan, +Y pale green, -Y dark magenta, +Z blue, -Z yellow: the face's
        // mean colour (label and grid included) must say so.
        using Check = std::function<bool(const glm::dvec3 &)>;
        const std::array<std::pair<const char *, Check>, 6> expected = {{
            {"red", [](const glm::dvec3 &c) { return c.r > 1.5 * c.g && c.r > 1.5 * c.b; }},
            {"cyan", [](const glm::dvec3 &c) { return c.g > 1.5 * c.r && c.b > 1.5 * c.r; }},
            {"pale green", [](const glm::dvec3 &c) { return c.g > 1.2 * c.r && c.g > 1.2 * c.b && c.r > 0.4; }},
            {"dark magenta", [](const glm::dvec3 &c) { return c.r > 1.5 * c.g && c.b > 1.5 * c.g && c.r < 0.6; }},
            {"blue", [](const glm::dvec3 &c) { return c.b > 1.5 * c.r && c.b > 1.5 * c.g; }},
            {"yellow", [](const glm::dvec3 &c) { return c.r > 1.5 * c.b && c.g > 1.5 * c.b; }},
        }};
        const CubeMap cube = regenerated("orientation");
        for (std::size_t face = 0; face < 6; ++face) {
            const glm::dvec3 mean = meanColour(cube.faces[face]);
            qInfo("%s mean %s, expected %s", cubeMapFaceNames[face], qPrintable(describe(mean)), expected[face].first);
            QVERIFY2(expected[face].second(mean),
                qPrintable(
                    QStringLiteral("%1 is %2, not %3")
                        .arg(cubeMapFaceNames[face], describe(mean), QString::fromLatin1(expected[face].first))));
        }
    }

    void orientationLabelsReadUnmirroredFromInside()
    {
        // Each label is a sign then a letter ("+X", "-Y", ...) and the letter has more ink
        // than the sign, so read unmirrored the ink leans to the viewer's right, mirrored
        // as far to the left. The least lean is "+Y"'s, 0.16 glyph blocks (0.016 on the
        // view plane), so the faces are rendered at 256 texels for this check.
        const int size = 256;
        const skygen::SkyboxSet &orientation = skyboxSet("orientation");
        for (int face = 0; face < 6; ++face) {
            const Image image = skygen::renderCubeFace(orientation.model, face, size);
            double sum = 0.0;
            int count = 0;
            for (int y = 0; y < size; ++y) {
                for (int x = 0; x < size; ++x) {
                    const glm::dvec2 g = viewCoordinates(face, skygen::texelDirection(face, x, y, size));
                    // The label: the side faces' arrows (above g.y = 0.1) are left out.
                    if (isLabelInk(image.at(x, y)) && (!isSideFace(face) || g.y < 0.1)) {
                        sum += g.x;
                        ++count;
                    }
                }
            }
            const char *name = cubeMapFaceNames[static_cast<std::size_t>(face)];
            QVERIFY2(count > 1000, name);
            const double lean = sum / count;
            qInfo("%s: %d label texels, centroid %.4f to the viewer's right", name, count, lean);
            QVERIFY2(lean > 0.01, name);
        }
    }

    void sideFaceArrowsPointTowardPlusY()
    {
        // The arrow's head is its widest part; seen from inside, the rows above the
        // widest (toward +Y, the top rows of a side face) must be fewer than those below.
        const CubeMap cube = regenerated("orientation");
        for (int face : {0, 1, 4, 5}) {
            int top = testSize, bottom = -1, widestRow = -1, widest = 0;
            for (int y = 0; y < testSize; ++y) {
                int width = 0;
                for (int x = 0; x < testSize; ++x) {
                    const glm::dvec2 g = viewCoordinates(face, skygen::texelDirection(face, x, y, testSize));
                    if (g.y > 0.1 && isLabelInk(cube.faces[static_cast<std::size_t>(face)].at(x, y)))
                        ++width;
                }
                if (width > 0) {
                    top = std::min(top, y);
                    bottom = std::max(bottom, y);
                }
                if (width > widest) {
                    widest = width;
                    widestRow = y;
                }
            }
            qInfo("%s arrow: rows %d..%d, widest %d texels at row %d", cubeMapFaceNames[static_cast<std::size_t>(face)],
                top, bottom, widest, widestRow);
            QVERIFY2(bottom > top, cubeMapFaceNames[static_cast<std::size_t>(face)]);
            QVERIFY2(widestRow - top < bottom - widestRow, cubeMapFaceNames[static_cast<std::size_t>(face)]);
        }
    }

    void committedImagesAreReproducedExactly_data()
    {
        QTest::addColumn<QString>("set");
        QTest::addColumn<int>("face"); // -1 for a texture
        // The face each default camera looks at (-Z), and +X for the pattern.
        QTest::newRow("lake nz") << "lake" << 5;
        QTest::newRow("sunset nz") << "sunset" << 5;
        QTest::newRow("orientation px") << "orientation" << 0;
        QTest::newRow("checker") << "checker" << -1;
        QTest::newRow("planet") << "planet" << -1;
    }

    void committedImagesAreReproducedExactly()
    {
        QFETCH(QString, set);
        QFETCH(int, face);
        const std::string source = test::sourceDir().toStdString();
        if (face >= 0) {
            const skygen::SkyboxSet &sky = skyboxSet(set.toStdString());
            verifyReproduces(skygen::renderCubeFace(sky.model, face, committedSize),
                skygen::faceFilePath(sky, source, face),
                set + QLatin1Char('-') + QString::fromLatin1(cubeMapFaceNames[static_cast<std::size_t>(face)]));
        } else {
            const skygen::TextureSet &texture = textureSet(set.toStdString());
            verifyReproduces(skygen::renderTexture(texture.model, committedSize, committedSize / texture.aspect),
                skygen::textureFilePath(texture, source), set);
        }
    }

    void checkerHasEightSquaresOfTenAndNinetyPercentGrey()
    {
        const Image checker = readImage(test::sourceDir().toStdString() + "/scenes/textures/checker.png", 4096);
        QCOMPARE(checker.width, committedSize);
        QCOMPARE(checker.height, committedSize);
        const int square = committedSize / 8;
        for (int j = 0; j < 8; ++j) {
            for (int i = 0; i < 8; ++i) {
                // v runs bottom to top, so square row j from the top is v-row 7 - j; (0, 0) is dark.
                const float expected = (i + (7 - j)) % 2 == 0 ? 0.1f : 0.9f;
                const glm::vec3 c = checker.at(i * square + square / 2, j * square + square / 2);
                QVERIFY(std::abs(c.r - expected) < 1.0f / 255.0f && c.r == c.g && c.g == c.b);
            }
        }
    }
};

QTEST_GUILESS_MAIN(SkyboxGeneratorTest)
#include "test_skybox_generator.moc"
