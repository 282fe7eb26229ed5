// Tests for app/scene's ObjFile: faces split into fans with the file's indices (positive,
// negative, ahead of their vertices), normals and texture coordinates kept only where every
// corner of a face gives them, what the format lets a file say without meaning anything
// ignored, and every refusal naming the line at fault (counted over \n, \r\n and \r).
#include "scene/ObjFile.h"
#include "scene/Scene.h"
#include "support/TestSupport.h"

#include <QtTest>

#include <optional>
#include <string>

using namespace rt;

namespace {

struct Corners {
    int a, b, c;
};

bool positionsAre(const ObjTriangle &t, Corners expected)
{
    return t.corners[0].position == expected.a && t.corners[1].position == expected.b
        && t.corners[2].position == expected.c;
}

// The ObjError parseObj throws for text, or nothing when it accepts it.
std::optional<ObjError> refusal(const std::string &text, int triangleRoom = limits::maxTriangles)
{
    try {
        parseObj(text, triangleRoom);
    } catch (const ObjError &e) {
        return e;
    }
    return std::nullopt;
}

const char *const unitSquare = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

} // namespace

class ObjFileTest : public QObject {
    Q_OBJECT
private slots:
    void quadSplitsIntoAFanFromItsFirstCorner()
    {
        const ObjMesh mesh = parseObj(std::string(unitSquare) + "f 1 2 3 4\nf 1 2 3 4 1 2\n", limits::maxTriangles);
        QCOMPARE(mesh.positions.size(), std::size_t(4));
        QCOMPARE(mesh.positions[2], glm::dvec3(1, 1, 0));
        QCOMPARE(mesh.triangles.size(), std::size_t(6));
        QVERIFY(positionsAre(mesh.triangles[0], {0, 1, 2}));
        QVERIFY(positionsAre(mesh.triangles[1], {0, 2, 3}));
        QVERIFY(positionsAre(mesh.triangles[5], {0, 0, 1}));
        QCOMPARE(mesh.triangles[0].line, 5);
        QCOMPARE(mesh.triangles[2].line, 6);
        QCOMPARE(mesh.triangles[0].corners[0].normal, -1);
        QCOMPARE(mesh.triangles[0].corners[0].uv, -1);
    }

    void negativeIndicesCountBackFromTheLastElementReadSoFar()
    {
        const ObjMesh mesh = parseObj(
            std::string(unitSquare) + "vt 0.5 0.25\nf -4/-1 -3/-1 -1/-1\nv 2 2 2\nf -1 -2 -3\n", limits::maxTriangles);
        QVERIFY(positionsAre(mesh.triangles[0], {0, 1, 3}));
        QCOMPARE(mesh.triangles[0].corners[2].uv, 0);
        QCOMPARE(mesh.uvs[0], glm::dvec2(0.5, 0.25));
        QVERIFY(positionsAre(mesh.triangles[1], {4, 3, 2}));
    }

    void facesMayNameVerticesThatComeLater()
    {
        const ObjMesh mesh = parseObj("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n", limits::maxTriangles);
        QCOMPARE(mesh.triangles.size(), std::size_t(1));
        QVERIFY(positionsAre(mesh.triangles[0], {0, 1, 2}));
    }

    void normalsAndUvsAreKeptOnlyWhereEveryCornerGivesThem()
    {
        const ObjMesh mesh = parseObj(std::string(unitSquare)
                + "vn 0 0 2\nvn 0 0.5 1\nvt 0 0\nvt 1 0\nvt 1 1\n"
                  "f 1/1/1 2/2/2 3/3/2 4/3/1\n" // smooth and mapped
                  "f 1//1 2//2 3\n" // one corner without a normal: flat
                  "f 1/1 2/2 3/3\n", // mapped, flat
            limits::maxTriangles);
        QCOMPARE(mesh.triangles.size(), std::size_t(4));
        const ObjTriangle &fan = mesh.triangles[1]; // corners 1, 3, 4
        QCOMPARE(fan.corners[1].normal, 1);
        QCOMPARE(fan.corners[2].normal, 0);
        QCOMPARE(fan.corners[2].uv, 2);
        QCOMPARE(mesh.normals[0], glm::dvec3(0, 0, 2)); // as the file gives it: the loader normalises
        for (const ObjCorner &c : mesh.triangles[2].corners) {
            QCOMPARE(c.normal, -1);
            QCOMPARE(c.uv, -1);
        }
        QCOMPARE(mesh.triangles[3].corners[2].uv, 2);
        QCOMPARE(mesh.triangles[3].corners[2].normal, -1);
    }

    void statementsThatDrawNothingAreIgnored()
    {
        // Materials (no .mtl file is opened: this one does not exist), groups, objects,
        // smoothing groups, points, lines, curves' parameter vertices, comments, CRLF line
        // ends, a trailing comment after the numbers, a face of two corners.
        const ObjMesh mesh = parseObj("# a comment\r\nmtllib no_such_file.mtl\r\no thing\r\ng a b\r\ns 1\r\n"
                                      "usemtl red\r\nv 0 0 0 # origin\r\nv 1 0 0 1\r\nv 0 1 0 0.5 0.5 0.5\r\n"
                                      "vp 0.5\r\np 1\r\nl 1 2\r\nf 1 2\r\n  f\t1 2 3\r\n",
            limits::maxTriangles);
        QCOMPARE(mesh.positions.size(), std::size_t(3));
        QCOMPARE(mesh.positions[2], glm::dvec3(0, 1, 0));
        QCOMPARE(mesh.triangles.size(), std::size_t(1));
        QCOMPARE(mesh.triangles[0].line, 14);
    }

    void lineEndsAtANulByteAsTinyobjloaderReadsIt()
    {
        // What follows a NUL byte is not part of the line for tinyobjloader, nor for the checks.
        const std::string text("v 0 0 0\0 x y\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", 37);
        QCOMPARE(parseObj(text, limits::maxTriangles).positions.size(), std::size_t(3));
    }

    void linesAreCountedOverEveryKindOfLineEnd()
    {
        // \n, \r\n, a lone \r and a blank line before the bad one: line 6.
        const auto e = refusal("v 0 0 0\r\nv 1 0 0\rv 0 1 0\n# note\n\nv x 0 0\n");
        QVERIFY(e);
        QCOMPARE(e->line(), 6);
    }

    void badLinesAreRefusedWithTheirLineAndProblem_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<int>("line");
        QTest::addColumn<QString>("problem");
        const QString square = QString::fromLatin1(unitSquare);
        QTest::newRow("word for a number") << "v 0 0 0\nv x y z\n" << 2 << "\"x\" is not a number (in a vertex (v))";
        QTest::newRow("number with a tail") << "v 1.5x 0 0\n" << 1 << "\"1.5x\" is not a number";
        QTest::newRow("exponent without digits") << "v 1e 0 0\n" << 1 << "\"1e\" is not a number";
        QTest::newRow("exponent past an int") << "v 1e99999999999 0 0\n" << 1 << "is not a number";
        QTest::newRow("overflow") << "v 0 0 0\nv 1e999 0 0\n" << 2 << "number \"1e999\" is not finite as a double";
        QTest::newRow("nan") << "v nan 0 0\n" << 1 << "\"nan\" is not a number";
        QTest::newRow("two coordinates") << "v 1 2\n" << 1 << "a vertex (v) takes 3 numbers";
        QTest::newRow("five coordinates") << "v 1 2 3 4 5\n" << 1 << "got 5 numbers";
        QTest::newRow("normal of two") << "vn 1 0\n" << 1 << "a vertex normal (vn) takes 3 numbers (x y z), got 2";
        QTest::newRow("zero normal") << square + "vn 0 0 0\n" << 5 << "vertex normal 0 0 0 has no direction";
        QTest::newRow("infinite normal") << "vn 1e400 0 1\n" << 1 << "not finite";
        QTest::newRow("uv of four") << "vt 0 0 0 0\n" << 1 << "a texture coordinate (vt) takes 1 to 3 numbers";
        QTest::newRow("bad uv") << "vt 0 ,5\n" << 1 << "\",5\" is not a number";
        QTest::newRow("index past the end") << square + "f 1 2 40\n"
                                            << 5 << "vertex index 40 out of range (the file has 4 vertices)";
        QTest::newRow("index zero") << square + "f 0 1 2\n" << 5 << "vertex index 0 (OBJ indices count from 1";
        QTest::newRow("relative index before the start") << square
                + "f -5 1 2\n" << 5 << "vertex index -5 out of range (the file has 4 vertices before this line)";
        QTest::newRow("normal index past the end") << square + "vn 0 0 1\nf 1//1 2//1 3//2\n"
                                                   << 6 << "vertex normal index 2 out of range (the file has 1";
        QTest::newRow("uv index zero") << square + "vt 0 0\nf 1/0 2/1 3/1\n" << 6 << "texture coordinate index 0";
        QTest::newRow("corner not an index") << square + "f 1/x 2 3\n" << 5 << "\"1/x\" is not a face corner";
        QTest::newRow("corner of four parts") << square + "f 1/1/1/1 2 3\n" << 5 << "is not a face corner";
        QTest::newRow("no faces") << square << 0 << "has no faces";
        QTest::newRow("only a two-corner face") << square + "f 1 2\n" << 0 << "has no faces";
    }

    void badLinesAreRefusedWithTheirLineAndProblem()
    {
        QFETCH(QString, text);
        QFETCH(int, line);
        QFETCH(QString, problem);
        const auto e = refusal(text.toStdString());
        QVERIFY2(e, "accepted");
        qInfo("%d: %s", e->line(), e->what());
        QCOMPARE(e->line(), line);
        QVERIFY2(QString::fromUtf8(e->what()).contains(problem), e->what());
    }

    void tooManyTrianglesAreRefusedAtTheFaceThatGoesPastTheRoom()
    {
        const std::string text = std::string(unitSquare) + "f 1 2 3\nf 1 2 3 4\nf 1 2 3\n";
        QCOMPARE(parseObj(text, 4).triangles.size(), std::size_t(4));
        const auto e = refusal(text, 2);
        QVERIFY(e);
        QCOMPARE(e->line(), 6); // the quad's second triangle is the third
        QVERIFY2(QString::fromUtf8(e->what()).contains(QStringLiteral("more than 1048576 triangles")), e->what());
    }

    void fileIsReadWithinItsByteLimit()
    {
        const std::string path = (test::testDataDir() + QStringLiteral("/scene_loader/quad.obj")).toStdString();
        const ObjMesh mesh = readObjFile(path, 1 << 20, limits::maxTriangles);
        QCOMPARE(mesh.triangles.size(), std::size_t(2));
        try {
            readObjFile(path, 10, limits::maxTriangles);
            QFAIL("a file over the byte limit was read");
        } catch (const ObjError &e) {
            QCOMPARE(e.line(), 0);
        }
        try {
            readObjFile(path + ".missing", 1 << 20, limits::maxTriangles);
            QFAIL("a missing file was read");
        } catch (const ObjError &e) {
            QCOMPARE(QString::fromUtf8(e.what()), QStringLiteral("cannot open"));
        }
    }
};

QTEST_GUILESS_MAIN(ObjFileTest)
#include "test_obj_file.moc"
