// Tests for app/meshgen: the generated meshes are what their headers promise, checked
// against geometry and analytic values rather than against themselves —
// - closed: every edge of the positions is shared by exactly two triangles, which run
//   along it in opposite directions (a consistently wound, watertight surface);
// - outward: the signed volume (divergence theorem, Σ p0 · (p1 × p2) / 6) is > 0;
// - the icosphere's volume and area converge to the unit sphere's, the torus knot's volume
//   to π r² times its curve's length (integrated here by Simpson's rule), the rounded
//   cube's to 8 Γ(1 + 1/n)³ / Γ(1 + 3/n);
// - vertex normals are unit and within a stated angle of the faces they touch;
// - triangle and position counts are the headers' formulas;
// - the OBJ text reads back (a parser here, 1-based indices) to the same mesh, and is the
//   same bytes on a second run; the sample scenes' OBJ files (scenes/meshes/) are exactly
//   what their commands in scenes/meshes/README.md write, and the scene loader reads them
//   back as the same solid (the volume of the world triangles is the scaled generator's).
#include "meshgen/Icosphere.h"
#include "meshgen/ObjWriter.h"
#include "meshgen/RoundedCube.h"
#include "meshgen/TorusKnot.h"
#include "scene/SceneLoader.h"
#include "support/TestSupport.h"

#include <QFile>
#include <QtTest>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <map>
#include <sstream>
#include <tuple>

using namespace rt;

namespace {

glm::dvec3 at(const GeneratedMesh &mesh, const MeshCorner &corner)
{
    return mesh.positions[static_cast<std::size_t>(corner.position)];
}

// Empty when closed, else the first edge that is not shared by exactly two triangles in
// opposite directions.
QString closednessProblem(const GeneratedMesh &mesh)
{
    // Directed edge (from, to) -> how many triangles run along it.
    std::map<std::pair<int, int>, int> directed;
    for (const auto &face : mesh.faces)
        for (int k = 0; k < 3; ++k)
            ++directed[{
                face[static_cast<std::size_t>(k)].position, face[static_cast<std::size_t>((k + 1) % 3)].position}];
    for (const auto &[edge, count] : directed) {
        const auto opposite = directed.find({edge.second, edge.first});
        const int back = opposite == directed.end() ? 0 : opposite->second;
        if (count != 1 || back != 1)
            return QStringLiteral("edge %1 -> %2 is run along %3 times and back %4 times")
                .arg(edge.first)
                .arg(edge.second)
                .arg(count)
                .arg(back);
    }
    return {};
}

double signedVolume(const GeneratedMesh &mesh)
{
    double sum = 0.0;
    for (const auto &f : mesh.faces)
        sum += glm::dot(at(mesh, f[0]), glm::cross(at(mesh, f[1]), at(mesh, f[2])));
    return sum / 6.0;
}

double area(const GeneratedMesh &mesh)
{
    double sum = 0.0;
    for (const auto &f : mesh.faces)
        sum += 0.5 * glm::length(glm::cross(at(mesh, f[1]) - at(mesh, f[0]), at(mesh, f[2]) - at(mesh, f[0])));
    return sum;
}

struct NormalAgreement {
    double worstLengthError = 0.0; // max | |n| - 1 |
    double worstDegrees = 0.0; // max angle between a corner's normal and its face's
};
NormalAgreement normalAgreement(const GeneratedMesh &mesh)
{
    NormalAgreement agreement;
    for (const auto &f : mesh.faces) {
        const glm::dvec3 face
            = glm::normalize(glm::cross(at(mesh, f[1]) - at(mesh, f[0]), at(mesh, f[2]) - at(mesh, f[0])));
        for (const MeshCorner &c : f) {
            const glm::dvec3 n = mesh.normals[static_cast<std::size_t>(c.normal)];
            agreement.worstLengthError = std::max(agreement.worstLengthError, std::abs(glm::length(n) - 1.0));
            const double cosine = std::clamp(glm::dot(glm::normalize(n), face), -1.0, 1.0);
            agreement.worstDegrees = std::max(agreement.worstDegrees, glm::degrees(std::acos(cosine)));
        }
    }
    return agreement;
}

void verifyClosedAndOutward(const GeneratedMesh &mesh)
{
    const QString problem = closednessProblem(mesh);
    QVERIFY2(problem.isEmpty(), qPrintable(QString::fromStdString(mesh.description) + ": " + problem));
    QVERIFY2(signedVolume(mesh) > 0.0, mesh.description.c_str());
}

void verifyNormals(const GeneratedMesh &mesh, double maxDegrees)
{
    const NormalAgreement a = normalAgreement(mesh);
    qInfo("%s: normals unit within %.2g, at most %.2f degrees from their faces' (limit %.1f)", mesh.description.c_str(),
        a.worstLengthError, a.worstDegrees, maxDegrees);
    QVERIFY(a.worstLengthError < 1e-12);
    QVERIFY(a.worstDegrees < maxDegrees);
}

// The torus knot curve's length, by Simpson's rule on |C'(t)| with 2^16 intervals (the
// integrand is smooth and periodic: far more accurate than the tolerances below).
double torusKnotLength(int p, int q)
{
    const int intervals = 1 << 16;
    const double h = glm::two_pi<double>() / intervals;
    double sum = 0.0;
    for (int i = 0; i <= intervals; ++i) {
        const double weight = (i == 0 || i == intervals) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
        sum += weight * glm::length(torusKnotTangent(p, q, i * h));
    }
    return sum * h / 3.0;
}

// A minimal OBJ reader for what objText writes: v, vt, vn, and f with v/vt/vn or v//vn.
GeneratedMesh parseObj(const std::string &text)
{
    GeneratedMesh mesh;
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) {
        std::istringstream words(line);
        std::string keyword;
        words >> keyword;
        if (keyword == "v" || keyword == "vn") {
            glm::dvec3 v;
            words >> v.x >> v.y >> v.z;
            (keyword == "v" ? mesh.positions : mesh.normals).push_back(v);
        } else if (keyword == "vt") {
            glm::dvec2 uv;
            words >> uv.x >> uv.y;
            mesh.uvs.push_back(uv);
        } else if (keyword == "f") {
            std::array<MeshCorner, 3> face;
            for (MeshCorner &c : face) {
                std::string corner;
                words >> corner;
                const std::size_t slash = corner.find('/'), second = corner.find('/', slash + 1);
                c.position = std::stoi(corner.substr(0, slash)) - 1;
                c.uv = second == slash + 1 ? -1 : std::stoi(corner.substr(slash + 1, second - slash - 1)) - 1;
                c.normal = std::stoi(corner.substr(second + 1)) - 1;
            }
            mesh.faces.push_back(face);
        }
    }
    return mesh;
}

} // namespace

class MeshgenTest : public QObject {
    Q_OBJECT

private slots:
    void icosphereCountsFollowTheFormulas()
    {
        for (int level = 0; level <= 5; ++level) {
            const GeneratedMesh mesh = icosphere(level);
            const std::size_t power = std::size_t(1) << (2 * level); // 4^level
            QCOMPARE(mesh.faces.size(), 20 * power);
            QCOMPARE(mesh.positions.size(), 10 * power + 2);
            QCOMPARE(mesh.normals.size(), mesh.positions.size());
            QVERIFY(mesh.uvs.empty());
        }
        QVERIFY_EXCEPTION_THROWN(icosphere(-1), std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(icosphere(maxIcosphereLevel + 1), std::invalid_argument);
    }

    void icosphereIsClosedAndOutward()
    {
        for (int level = 0; level <= 4; ++level)
            verifyClosedAndOutward(icosphere(level));
    }

    void icosphereVolumeAndAreaConvergeToTheSpheres()
    {
        const double sphereVolume = 4.0 / 3.0 * glm::pi<double>(), sphereArea = 4.0 * glm::pi<double>();
        double previousVolumeError = 1.0, previousAreaError = 1.0;
        for (int level = 1; level <= 6; ++level) {
            const GeneratedMesh mesh = icosphere(level);
            const double volumeError = 1.0 - signedVolume(mesh) / sphereVolume;
            const double areaError = 1.0 - area(mesh) / sphereArea;
            qInfo("level %d: volume %.3e and area %.3e below the unit sphere's", level, volumeError, areaError);
            // Inscribed in the sphere, so always below it; the error is O(h^2) and the edges
            // halve each level, so it shrinks about fourfold (at least threefold).
            QVERIFY(volumeError > 0.0 && areaError > 0.0);
            QVERIFY(volumeError < previousVolumeError / 3.0);
            QVERIFY(areaError < previousAreaError / 3.0);
            previousVolumeError = volumeError;
            previousAreaError = areaError;
        }
        QVERIFY(previousVolumeError < 1e-3 && previousAreaError < 1e-3);
    }

    void icosphereNormalsAreUnitAndNearTheFaces()
    {
        // The worst angle is the one from a corner to its face's middle, about 0.6 times
        // the angle an edge spans, which halves every level: 10.8 degrees at level 2.
        verifyNormals(icosphere(2), 12.0);
        verifyNormals(icosphere(4), 3.0);
    }

    void torusKnotCountsFollowTheFormulas()
    {
        const GeneratedMesh mesh = torusKnot({2, 3, 0.3, 40, 7});
        QCOMPARE(mesh.faces.size(), std::size_t(2 * 40 * 7));
        QCOMPARE(mesh.positions.size(), std::size_t(40 * 7));
        QCOMPARE(mesh.uvs.size(), std::size_t(41 * 8));
        QVERIFY_EXCEPTION_THROWN(torusKnot({2, 4, 0.3, 40, 7}), std::invalid_argument); // not a knot
        QVERIFY_EXCEPTION_THROWN(torusKnot({2, 3, 0.0, 40, 7}), std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(torusKnot({2, 3, 0.3, 2, 7}), std::invalid_argument);
    }

    void torusKnotIsClosedAndOutward()
    {
        for (const TorusKnotShape &shape : {TorusKnotShape {2, 3, 0.35, 64, 8}, TorusKnotShape {3, 2, 0.3, 96, 5},
                 TorusKnotShape {3, 5, 0.2, 200, 12}})
            verifyClosedAndOutward(torusKnot(shape));
    }

    void torusKnotVolumeIsPiRSquaredTimesTheCurvesLength()
    {
        const int p = 2, q = 3;
        const double r = 0.35;
        const double tube = glm::pi<double>() * r * r * torusKnotLength(p, q);
        // The polygonal tube is thinner than the round one (a regular N-gon of radius r has
        // area N/2 r² sin(2π/N)); 1 % at 24 sides, 0.1 % at 96, with the segments' chords.
        for (const auto &[shape, tolerance] : {std::pair {TorusKnotShape {p, q, r, 256, 24}, 0.015},
                 std::pair {TorusKnotShape {p, q, r, 1024, 96}, 0.001}}) {
            const double volume = signedVolume(torusKnot(shape));
            qInfo("%d x %d: volume %.6f, pi r^2 L = %.6f: %.3e apart", shape.segments, shape.sides, volume, tube,
                std::abs(volume / tube - 1.0));
            QVERIFY(std::abs(volume / tube - 1.0) < tolerance);
        }
    }

    void torusKnotNormalsAreUnitAndNearTheFaces()
    {
        // Mostly the steps around the tube (15 degrees at 24 sides); half at twice the sides.
        verifyNormals(torusKnot({2, 3, 0.35, 256, 24}), 13.0);
        verifyNormals(torusKnot({2, 3, 0.35, 512, 48}), 6.5);
    }

    void roundedCubeCountsFollowTheFormulas()
    {
        const GeneratedMesh mesh = roundedCube({4.0, 5});
        QCOMPARE(mesh.faces.size(), std::size_t(12 * 25));
        QCOMPARE(mesh.positions.size(), std::size_t(6 * 25 + 2));
        QCOMPARE(mesh.uvs.size(), std::size_t(6 * 36));
        QVERIFY_EXCEPTION_THROWN(roundedCube({1.5, 5}), std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(roundedCube({4.0, 0}), std::invalid_argument);
    }

    void roundedCubeIsClosedAndOutward()
    {
        for (const RoundedCubeShape &shape : {RoundedCubeShape {2.0, 1}, RoundedCubeShape {6.0, 7}})
            verifyClosedAndOutward(roundedCube(shape));
    }

    void roundedCubeVolumeIsTheSuperellipsoids()
    {
        for (const double n : {2.0, 4.0, 6.0}) {
            const double exact = 8.0 * std::pow(std::tgamma(1.0 + 1.0 / n), 3) / std::tgamma(1.0 + 3.0 / n);
            const double volume = signedVolume(roundedCube({n, 48}));
            qInfo("n = %g: volume %.6f, 8 G(1 + 1/n)^3 / G(1 + 3/n) = %.6f: %.3e apart", n, volume, exact,
                std::abs(volume / exact - 1.0));
            QVERIFY(std::abs(volume / exact - 1.0) < 0.005);
        }
    }

    void roundedCubeNormalsAreUnitAndNearTheFaces()
    {
        // The rounded edges bend fastest: 16 degrees at 16 divisions, half at 32.
        verifyNormals(roundedCube({6.0, 16}), 18.0);
        verifyNormals(roundedCube({6.0, 32}), 9.0);
    }

    void objTextReadsBackToTheSameMesh()
    {
        for (const GeneratedMesh &mesh : {icosphere(1), torusKnot({2, 3, 0.35, 16, 5}), roundedCube({4.0, 3})}) {
            const std::string text = objText(mesh);
            const GeneratedMesh back = parseObj(text);
            QCOMPARE(back.positions.size(), mesh.positions.size());
            QCOMPARE(back.normals.size(), mesh.normals.size());
            QCOMPARE(back.uvs.size(), mesh.uvs.size());
            QCOMPARE(back.faces.size(), mesh.faces.size());
            for (std::size_t i = 0; i < mesh.positions.size(); ++i)
                QVERIFY(glm::length(back.positions[i] - mesh.positions[i]) < 1e-6 * 4.0);
            for (std::size_t i = 0; i < mesh.normals.size(); ++i)
                QVERIFY(glm::length(back.normals[i] - mesh.normals[i]) < 1e-6);
            for (std::size_t i = 0; i < mesh.faces.size(); ++i) {
                for (std::size_t k = 0; k < 3; ++k) {
                    QCOMPARE(back.faces[i][k].position, mesh.faces[i][k].position);
                    QCOMPARE(back.faces[i][k].normal, mesh.faces[i][k].normal);
                    QCOMPARE(back.faces[i][k].uv, mesh.faces[i][k].uv);
                }
            }
            QCOMPARE(objText(mesh), text); // the same bytes again
        }
    }

    void objTextStartsWithItsHeaderAndWritesNoNegativeZero()
    {
        const std::string text = objText(icosphere(0));
        QVERIFY(text.rfind("# icosphere, level 0: the unit sphere, 20 triangles, closed, smooth normals\n", 0) == 0);
        // The first vertex, (-1, φ, 0) normalised, in seven digits; 0 written as 0.
        QVERIFY(text.find("\nv -0.5257311 0.8506508 0\n") != std::string::npos);
        QVERIFY(text.find("-0 ") == std::string::npos && text.find("-0\n") == std::string::npos);
        QVERIFY(text.find("\nf 1//1 12//12 6//6\n") != std::string::npos);
    }

    void committedSampleMeshesAreWhatTheGeneratorWrites()
    {
        // The meshes of scenes/meshes/README.md's commands.
        const std::vector<std::pair<const char *, GeneratedMesh>> samples = {
            {"torus_knot.obj", torusKnot({2, 3, 0.35, 256, 24})},
            {"icosphere_4.obj", icosphere(4)},
            {"rounded_cube.obj", roundedCube({6.0, 16})},
        };
        for (const auto &[name, mesh] : samples) {
            QFile file(test::scenesDir() + QStringLiteral("/meshes/") + QString::fromUtf8(name));
            QVERIFY2(file.open(QIODevice::ReadOnly), name);
            const QByteArray committed = file.readAll();
            QVERIFY2(committed.size() < 1500000, name); // small enough to commit
            QVERIFY2(committed.toStdString() == objText(mesh), name);
        }
    }

    void sampleScenesLoadTheirMeshesAsTheSameOutwardSolids()
    {
        // scenes/glass_torus_knot.json scales its knot by 0.42, mirror_rounded_cube.json its
        // cube by 0.8 and its icosphere by 0.65: the world volume is scale³ times the
        // generator's, positive (outward) after the loader's transform and its OBJ reading.
        const std::vector<std::tuple<const char *, double, GeneratedMesh>> samples = {
            {"glass_torus_knot.json", 0.42, torusKnot({2, 3, 0.35, 256, 24})},
            {"mirror_rounded_cube.json", 0.8, roundedCube({6.0, 16})},
            {"mirror_rounded_cube.json", 0.65, icosphere(4)},
        };
        int meshOfScene = 0;
        std::string previous;
        for (const auto &[file, scale, mesh] : samples) {
            meshOfScene = previous == file ? meshOfScene + 1 : 0;
            previous = file;
            const Scene scene = loadSceneFile((test::scenesDir() + QStringLiteral("/") + file).toStdString());
            const Mesh &loaded = scene.meshes.at(static_cast<std::size_t>(meshOfScene));
            QCOMPARE(static_cast<std::size_t>(loaded.triangleCount), mesh.faces.size());
            double volume = 0.0;
            for (int i = loaded.firstTriangle; i < loaded.firstTriangle + loaded.triangleCount; ++i) {
                const auto &v = scene.triangles[static_cast<std::size_t>(i)].vertices;
                // About a point inside the solid's bounds, so the sum is not a small
                // difference of large terms far from the origin.
                const glm::dvec3 o = loaded.transform.translation;
                volume += glm::dot(v[0] - o, glm::cross(v[1] - o, v[2] - o)) / 6.0;
            }
            const double expected = scale * scale * scale * signedVolume(mesh);
            qInfo("%s mesh %d: volume %.6f, expected %.6f", file, meshOfScene, volume, expected);
            // Seven digits in the file: far below 1e-5 of the volume.
            QVERIFY(std::abs(volume / expected - 1.0) < 1e-5);
        }
    }
};

QTEST_APPLESS_MAIN(MeshgenTest)
#include "test_meshgen.moc"
