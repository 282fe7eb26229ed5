// Tests for app/reference/SkyboxLookup: OpenGL's cube-map face selection and (s, t)
// orientation (OpenGL 4.6 §8.13, table 8.19; t = 0 an image's top row), bilinear filtering
// clamped within a face.
#include "reference/SkyboxLookup.h"

#include <QtTest>

#include <glm/geometric.hpp>

#include <cmath>

using namespace rt;
using namespace rt::reference;

Q_DECLARE_METATYPE(glm::dvec3)

// Failure messages print the colours QCOMPARE compared.
namespace QTest {
template<> char *toString(const glm::dvec3 &v)
{
    return qstrdup(qPrintable(QStringLiteral("(%1, %2, %3)").arg(v.x).arg(v.y).arg(v.z)));
}
} // namespace QTest

namespace {

enum Face { PositiveX, NegativeX, PositiveY, NegativeY, PositiveZ, NegativeZ };

// A cube map of size x size texels whose texel (column c, row r, row 0 on top) of face f
// holds (f, c, r): a lookup that lands on one texel says exactly which one it read.
CubeMap labelledCubeMap(int size)
{
    CubeMap cube;
    for (int f = 0; f < 6; ++f) {
        Image face(size, size);
        for (int r = 0; r < size; ++r)
            for (int c = 0; c < size; ++c)
                face.set(c, r, glm::vec3(f, c, r));
        cube.faces[static_cast<std::size_t>(f)] = face;
    }
    return cube;
}

} // namespace

class SkyboxLookupTest : public QObject {
    Q_OBJECT
private slots:
    void axisDirectionsReadTheCentreTexelOfTheirFace_data()
    {
        QTest::addColumn<glm::dvec3>("direction");
        QTest::addColumn<int>("face");
        QTest::newRow("+X") << glm::dvec3(1, 0, 0) << int(PositiveX);
        QTest::newRow("-X") << glm::dvec3(-1, 0, 0) << int(NegativeX);
        QTest::newRow("+Y") << glm::dvec3(0, 1, 0) << int(PositiveY);
        QTest::newRow("-Y") << glm::dvec3(0, -1, 0) << int(NegativeY);
        QTest::newRow("+Z") << glm::dvec3(0, 0, 1) << int(PositiveZ);
        QTest::newRow("-Z") << glm::dvec3(0, 0, -1) << int(NegativeZ);
    }

    void axisDirectionsReadTheCentreTexelOfTheirFace()
    {
        // s = t = 1/2 on a 5 x 5 face is the centre of texel (2, 2), weight 1.
        QFETCH(glm::dvec3, direction);
        QFETCH(int, face);
        const glm::dvec3 c = skyboxLookup(labelledCubeMap(5), direction);
        QCOMPARE(c, glm::dvec3(face, 2, 2));
    }

    void cornersFollowTable819_data()
    {
        // Table 8.19: (sc, tc) per face; a direction just inside the corner s, t -> 0 of
        // each face (its image's top-left texel), found from the table's signs.
        //   +X: sc = -rz, tc = -ry      -X: sc = +rz, tc = -ry
        //   +Y: sc = +rx, tc = +rz      -Y: sc = +rx, tc = -rz
        //   +Z: sc = +rx, tc = -ry      -Z: sc = -rx, tc = -ry
        QTest::addColumn<glm::dvec3>("direction");
        QTest::addColumn<glm::dvec3>("majorAxis");
        QTest::addColumn<int>("face");
        const glm::dvec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
        QTest::newRow("+X top-left") << glm::dvec3(1, 0.9, 0.9) << x << int(PositiveX);
        QTest::newRow("-X top-left") << glm::dvec3(-1, 0.9, -0.9) << x << int(NegativeX);
        QTest::newRow("+Y top-left") << glm::dvec3(-0.9, 1, -0.9) << y << int(PositiveY);
        QTest::newRow("-Y top-left") << glm::dvec3(-0.9, -1, 0.9) << y << int(NegativeY);
        QTest::newRow("+Z top-left") << glm::dvec3(-0.9, 0.9, 1) << z << int(PositiveZ);
        QTest::newRow("-Z top-left") << glm::dvec3(0.9, 0.9, -1) << z << int(NegativeZ);
    }

    void cornersFollowTable819()
    {
        // s = t = 0.05 on a 3 x 3 face is inside the outer half of texel (0, 0), where the
        // edge clamp gives that texel alone; flipping the two minor components reaches the
        // opposite corner, the bottom-right texel (2, 2).
        QFETCH(glm::dvec3, direction);
        QFETCH(glm::dvec3, majorAxis);
        QFETCH(int, face);
        const CubeMap cube = labelledCubeMap(3);
        QCOMPARE(skyboxLookup(cube, direction), glm::dvec3(face, 0, 0));
        const glm::dvec3 opposite = 2.0 * majorAxis * direction - direction;
        QCOMPARE(skyboxLookup(cube, opposite), glm::dvec3(face, 2, 2));
    }

    void topRowsFaceTheContractsWay()
    {
        // The contract: the top row of px, nx, pz and nz is toward +Y; of py toward -Z and of
        // ny toward +Z. (1, 0.99, 0) is on px, t = 0.005: its top row, middle column.
        const CubeMap cube = labelledCubeMap(3);
        QCOMPARE(skyboxLookup(cube, {1, 0.99, 0}), glm::dvec3(PositiveX, 1, 0));
        QCOMPARE(skyboxLookup(cube, {-1, 0.99, 0}), glm::dvec3(NegativeX, 1, 0));
        QCOMPARE(skyboxLookup(cube, {0, 0.99, 1}), glm::dvec3(PositiveZ, 1, 0));
        QCOMPARE(skyboxLookup(cube, {0, 0.99, -1}), glm::dvec3(NegativeZ, 1, 0));
        QCOMPARE(skyboxLookup(cube, {0, 1, -0.99}), glm::dvec3(PositiveY, 1, 0));
        QCOMPARE(skyboxLookup(cube, {0, -1, 0.99}), glm::dvec3(NegativeY, 1, 0));
    }

    void tiesGoToXThenY()
    {
        // |x| = |y| picks X, |y| = |z| picks Y (the order of table 8.19). (1, 1, 0) on px has
        // s = 1/2, t = 0: top row, middle column; (0, 1, 1) on py has s = 1/2, t = 1.
        const CubeMap cube = labelledCubeMap(3);
        QCOMPARE(cubeMapCoords({1, 1, 0}).face, int(PositiveX));
        QCOMPARE(cubeMapCoords({1, 1, 1}).face, int(PositiveX));
        QCOMPARE(cubeMapCoords({0, 1, 1}).face, int(PositiveY));
        QCOMPARE(cubeMapCoords({0, -1, -1}).face, int(NegativeY));
        QCOMPARE(skyboxLookup(cube, {1, 1, 0}), glm::dvec3(PositiveX, 1, 0));
        QCOMPARE(skyboxLookup(cube, {0, 1, 1}), glm::dvec3(PositiveY, 1, 2));
    }

    void faceCoordinatesAreScaleFree()
    {
        // Only the direction matters, not its length.
        const glm::dvec3 d(0.3, -0.5, 0.8);
        const CubeMapCoords a = cubeMapCoords(d), b = cubeMapCoords(7.0 * d);
        QCOMPARE(a.face, b.face);
        QCOMPARE(a.s, b.s);
        QCOMPARE(a.t, b.t);
    }

    void betweenTexelCentresIsBilinear()
    {
        // On a 2 x 2 face the centre s = t = 1/2 is equally far from all four texels: the mean.
        // s = 1/2, t = 3/8 (a quarter texel above the middle): rows 0 and 1 weighted 3/4, 1/4.
        const CubeMap cube = labelledCubeMap(2);
        QCOMPARE(skyboxLookup(cube, {0, 0, 1}), glm::dvec3(PositiveZ, 0.5, 0.5));
        const glm::dvec3 c = skyboxLookup(cube, {0, 0.25, 1});
        QCOMPARE(c, glm::dvec3(PositiveZ, 0.5, 0.25));
    }

    void noSkyboxIsBlack() { QCOMPARE(skyboxLookup(std::optional<CubeMap>(), {0, 1, 0}), glm::dvec3(0.0)); }
};

QTEST_GUILESS_MAIN(SkyboxLookupTest)
#include "test_reference_skybox_lookup.moc"
