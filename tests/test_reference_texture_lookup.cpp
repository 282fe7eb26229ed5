// Tests for app/reference/TextureLookup: the conventions' (u, v) orientation, texel centres,
// bilinear weights and repeat wrap, and the sphere's longitude/latitude mapping.
#include "reference/TextureLookup.h"

#include <QtTest>

#include <glm/geometric.hpp>

#include <cmath>

using namespace rt;
using namespace rt::reference;

namespace {

// A 4 x 2 texture whose texel (column c, row r, row 0 on top) holds (c, r, 1).
Image labelledTexture()
{
    Image image(4, 2);
    for (int r = 0; r < image.height; ++r)
        for (int c = 0; c < image.width; ++c)
            image.set(c, r, glm::vec3(c, r, 1));
    return image;
}

bool near(const glm::dvec3 &a, const glm::dvec3 &b)
{
    return glm::length(a - b) < 1e-12;
}

} // namespace

class TextureLookupTest : public QObject {
    Q_OBJECT
private slots:
    void texelCentresReadOneTexel()
    {
        // Texel (c, r) has its centre at u = (c + 0.5)/W and, v counting from the bottom,
        // v = 1 - (r + 0.5)/H.
        const Image texture = labelledTexture();
        for (int r = 0; r < 2; ++r)
            for (int c = 0; c < 4; ++c) {
                const glm::dvec3 value = textureLookup(texture, {(c + 0.5) / 4.0, 1.0 - (r + 0.5) / 2.0});
                QVERIFY2(near(value, glm::dvec3(c, r, 1)), qPrintable(QStringLiteral("texel %1 %2").arg(c).arg(r)));
            }
    }

    void vNearOneIsTheTopRowAndUNearZeroTheLeftColumn()
    {
        const glm::dvec3 value = textureLookup(labelledTexture(), {0.125, 0.75});
        QVERIFY(near(value, glm::dvec3(0, 0, 1)));
    }

    void betweenCentresWeightsByDistance()
    {
        // A quarter of the way from column 1's centre to column 2's: 0.75 and 0.25.
        const glm::dvec3 value = textureLookup(labelledTexture(), {(1.5 + 0.25) / 4.0, 0.75});
        QVERIFY(near(value, glm::dvec3(1.25, 0, 1)));
    }

    void edgesWrapAround()
    {
        // u = 0 is halfway between the last column and the first, v = 0 between the bottom
        // row and the top one: repeat on both axes.
        const glm::dvec3 corner = textureLookup(labelledTexture(), {0.0, 0.0});
        QVERIFY(near(corner, glm::dvec3((3 + 0) / 2.0, (1 + 0) / 2.0, 1)));
    }

    void wholeTurnsOfUvChangeNothing()
    {
        const Image texture = labelledTexture();
        const glm::dvec3 value = textureLookup(texture, {0.3, 0.6});
        QVERIFY(near(textureLookup(texture, {1.3, 0.6}), value));
        QVERIFY(near(textureLookup(texture, {-0.7, 1.6}), value));
    }

    void sphereMapsLongitudeAndLatitude_data()
    {
        QTest::addColumn<double>("nx");
        QTest::addColumn<double>("ny");
        QTest::addColumn<double>("nz");
        QTest::addColumn<double>("u");
        QTest::addColumn<double>("v");
        // u = 0.5 + atan2(n.x, n.z)/2pi facing +Z, v = 0.5 + asin(n.y)/pi, north pole +Y.
        QTest::newRow("+Z") << 0.0 << 0.0 << 1.0 << 0.5 << 0.5;
        QTest::newRow("+X") << 1.0 << 0.0 << 0.0 << 0.75 << 0.5;
        QTest::newRow("-X") << -1.0 << 0.0 << 0.0 << 0.25 << 0.5;
        QTest::newRow("-Z") << 0.0 << 0.0 << -1.0 << 1.0 << 0.5;
        QTest::newRow("north pole") << 0.0 << 1.0 << 0.0 << 0.5 << 1.0;
        QTest::newRow("south pole") << 0.0 << -1.0 << 0.0 << 0.5 << 0.0;
        QTest::newRow("30 degrees north") << 0.0 << 0.5 << std::sqrt(0.75) << 0.5 << 0.5 + 1.0 / 6.0;
    }

    void sphereMapsLongitudeAndLatitude()
    {
        QFETCH(double, nx);
        QFETCH(double, ny);
        QFETCH(double, nz);
        QFETCH(double, u);
        QFETCH(double, v);
        const TextureCoords uv = sphereTextureCoords({nx, ny, nz});
        QVERIFY2(std::abs(uv.u - u) < 1e-15 && std::abs(uv.v - v) < 1e-15,
            qPrintable(QStringLiteral("got (%1, %2)").arg(uv.u, 0, 'g', 17).arg(uv.v, 0, 'g', 17)));
    }

    void roundedPoleNormalStaysFinite()
    {
        // |n.y| a rounding above 1 must not reach asin as a NaN.
        const TextureCoords uv = sphereTextureCoords({0.0, 1.0 + 2e-16, 0.0});
        QCOMPARE(uv.v, 1.0);
    }
};

QTEST_GUILESS_MAIN(TextureLookupTest)
#include "test_reference_texture_lookup.moc"
