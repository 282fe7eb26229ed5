// Tests for app/scene's SceneLoader: every refusal of the table tests/data/bad_scenes/cases.json
// (shared with the CLI test) names its path and problem; a valid scene fills every field and
// every default of the contract; "extra" is ignored; transforms are the contract's matrices;
// meshes become world triangles (mirrors kept outward, zero-area faces dropped) within their
// limits; the sample scenes load.
#include "scene/SceneLoader.h"
#include "support/TestSupport.h"

#include <QDateTime>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <glm/geometric.hpp>

#include <cmath>

using namespace rt;

namespace {

QString badScenesDir()
{
    return test::testDataDir() + QStringLiteral("/bad_scenes");
}
QString fixturesDir()
{
    return test::testDataDir() + QStringLiteral("/scene_loader");
}

QString text(const glm::dvec3 &v)
{
    return QStringLiteral("[%1, %2, %3]").arg(v.x).arg(v.y).arg(v.z);
}

// The SceneError parseScene throws for json, or nothing when it accepts it.
std::optional<SceneError> refusal(const QByteArray &json, const QString &baseDir = fixturesDir())
{
    try {
        parseScene(json, "inline.json", baseDir.toStdString());
    } catch (const SceneError &e) {
        return e;
    }
    return std::nullopt;
}

// The smallest scene the contract accepts, with a hole for more top-level keys.
QByteArray minimalScene(const QByteArray &more = {})
{
    return R"({ "version": 1,
        "camera": { "position": [0, 1, 5], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 45 },
        "materials": { "red": { "phong_factor": 1, "eta": 0 } })"
        + (more.isEmpty() ? QByteArray() : ", " + more) + " }";
}

void writeFile(const QString &path, const QByteArray &content)
{
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(content) != content.size())
        qFatal("cannot write %s", qPrintable(path));
}

QJsonArray badSceneCases()
{
    QFile file(badScenesDir() + QStringLiteral("/cases.json"));
    if (!file.open(QIODevice::ReadOnly))
        qFatal("cannot open %s", qPrintable(file.fileName()));
    return QJsonDocument::fromJson(file.readAll()).array();
}

} // namespace

#define QCOMPARE_VEC(actual, expected)                                                                                 \
    QVERIFY2((actual) == (expected), qPrintable(text(actual) + QStringLiteral(" != ") + text(expected)))

class SceneLoaderTest : public QObject {
    Q_OBJECT
private slots:
    void badSceneIsRefusedWithItsPathAndProblem_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("jsonPath");
        QTest::addColumn<QString>("problem");
        QTest::addColumn<int>("line");
        QTest::addColumn<int>("column");
        for (const QJsonValue &c : badSceneCases()) {
            const QJsonObject o = c.toObject();
            const QString file = o.value("file").toString();
            QTest::newRow(qPrintable(file))
                << file << o.value("json_path").toString() << o.value("problem_contains").toString()
                << o.value("line").toInt() << o.value("column").toInt();
        }
    }

    void badSceneIsRefusedWithItsPathAndProblem()
    {
        QFETCH(QString, file);
        QFETCH(QString, jsonPath);
        QFETCH(QString, problem);
        QFETCH(int, line);
        QFETCH(int, column);
        const std::string path = (badScenesDir() + QLatin1Char('/') + file).toStdString();
        try {
            loadSceneFile(path);
            QFAIL("the scene was accepted");
        } catch (const SceneError &e) {
            const QString what = QString::fromStdString(e.what());
            qInfo().noquote() << what;
            QCOMPARE(QString::fromStdString(e.file()), QString::fromStdString(path));
            QCOMPARE(QString::fromStdString(e.jsonPath()), jsonPath);
            QVERIFY2(QString::fromStdString(e.problem()).contains(problem), qPrintable(what));
            QCOMPARE(e.line(), line);
            QCOMPARE(e.column(), column);
            QVERIFY2(!what.contains(QLatin1Char('\n')), "the message must be one line");
            QVERIFY(what.startsWith(QString::fromStdString(path) + QLatin1Char(':')));
            if (!jsonPath.isEmpty())
                QVERIFY(what.contains(QStringLiteral(": ") + jsonPath + QStringLiteral(": ")));
            if (line > 0)
                QVERIFY(what.contains(QStringLiteral(":%1:%2: ").arg(line).arg(column)));
        }
    }

    void everyBadSceneFileIsInTheTable()
    {
        QStringList listed;
        for (const QJsonValue &c : badSceneCases())
            listed << c.toObject().value("file").toString();
        const QStringList files = QDir(badScenesDir()).entryList({QStringLiteral("*.json")}, QDir::Files);
        for (const QString &file : files) {
            if (file != QLatin1String("cases.json"))
                QVERIFY2(listed.contains(file), qPrintable(file + QStringLiteral(" is missing from cases.json")));
        }
        QVERIFY(listed.size() >= 25);
    }

    void syntaxErrorGivesLineAndColumnOfTheBadCharacter()
    {
        // The comment starts at line 3, column 14: the two-byte 'ï' before it counts as one column.
        const QByteArray json = "{\n"
                                "  \"version\": 1,\n"
                                "  \"naïve\": 1 /* x */\n"
                                "}\n";
        const auto e = refusal(json);
        QVERIFY(e);
        QCOMPARE(e->line(), 3);
        QCOMPARE(e->column(), 14);
        QVERIFY(e->jsonPath().empty());
        QCOMPARE(QString::fromUtf8(e->what()),
            QStringLiteral("inline.json:3:14: JSON syntax error: comments are not allowed in JSON"));

        // A missing comma at the end of line 2 is found at the next key, line 3, column 3.
        const auto missingComma = refusal("{\n  \"version\": 1\n  \"camera\": {}\n}");
        QVERIFY(missingComma);
        QCOMPARE(missingComma->line(), 3);
        QCOMPARE(missingComma->column(), 3);
        QVERIFY(QString::fromStdString(missingComma->problem()).contains(QStringLiteral("missing ','")));
    }

    void validSceneFillsEveryField()
    {
        const QByteArray json = R"({
            "version": 1,
            "camera": { "position": [0, 2, 8], "target": [0, 0.8, 0], "up": [0, 1, 0.5], "fov_y": 50 },
            "skybox": "skyboxes/tiny",
            "ambient": [0.1, 0.2, 0.3],
            "lights": [ { "position": [4, 6, 4], "color": [0.9, 0.8, 0.7], "radius": 0.6, "samples": 16 } ],
            "materials": {
                "glass": { "phong_factor": 0.25, "eta": 1.5, "ambient": [0.01, 0.02, 0.03],
                           "diffuse": [0.4, 0.5, 0.6], "specular": [0.7, 0.8, 0.9], "shininess": 32,
                           "texture": "quad.png" }
            },
            "spheres": [ { "center": [1, 2, 3], "radius": 0.75, "material": "glass" } ],
            "planes": [ { "point": [-5, 0, 5], "width": [10, 0, 0], "height": [0, 0, -10], "material": "glass" } ],
            "boxes": [ { "min": [1.5, 0, -1], "max": [2.5, 1, 0], "material": "glass" } ],
            "render": { "max_depth": 5, "queue_size": 32, "min_power": 0.01, "samples_per_pixel": 4,
                        "shading": "phong" }
        })";
        const Scene s = parseScene(json, "full.json", fixturesDir().toStdString());
        QCOMPARE(QString::fromStdString(s.fileName), QStringLiteral("full.json"));
        QCOMPARE_VEC(s.camera.position, glm::dvec3(0, 2, 8));
        QCOMPARE_VEC(s.camera.target, glm::dvec3(0, 0.8, 0));
        QCOMPARE_VEC(s.camera.up, glm::dvec3(0, 1, 0.5));
        QCOMPARE(s.camera.fovYDegrees, 50.0);

        QVERIFY(s.skybox);
        QCOMPARE(s.skybox->size(), 4);
        QVERIFY(QString::fromStdString(s.skybox->folder).endsWith(QStringLiteral("skyboxes/tiny")));
        // px is (0.8, 0.2, 0.2) and nz (0.2, 0.8, 0.8): the faces are in GL order.
        QVERIFY(std::abs(s.skybox->faces[0].at(0, 0).r - 0.8f) < 1e-6f);
        QVERIFY(std::abs(s.skybox->faces[5].at(3, 3).g - 0.8f) < 1e-6f);
        QVERIFY(std::abs(s.skybox->faces[5].at(3, 3).r - 0.2f) < 1e-6f);

        QCOMPARE_VEC(s.ambient, glm::dvec3(0.1, 0.2, 0.3));
        QCOMPARE(s.lights.size(), std::size_t(1));
        QCOMPARE_VEC(s.lights[0].position, glm::dvec3(4, 6, 4));
        QCOMPARE_VEC(s.lights[0].color, glm::dvec3(0.9, 0.8, 0.7));
        QCOMPARE(s.lights[0].radius, 0.6);
        QCOMPARE(s.lights[0].samples, 16);

        QCOMPARE(s.materials.size(), std::size_t(1));
        const Material &m = s.materials[0];
        QCOMPARE(QString::fromStdString(m.name), QStringLiteral("glass"));
        QCOMPARE(m.phongFactor, 0.25);
        QCOMPARE(m.eta, 1.5);
        QCOMPARE_VEC(m.ambient, glm::dvec3(0.01, 0.02, 0.03));
        QCOMPARE_VEC(m.diffuse, glm::dvec3(0.4, 0.5, 0.6));
        QCOMPARE_VEC(m.specular, glm::dvec3(0.7, 0.8, 0.9));
        QCOMPARE(m.shininess, 32.0);
        QCOMPARE(m.texture, 0);
        QCOMPARE(s.textures.size(), std::size_t(1));
        // quad.png: red, green over blue, white; read top row first.
        QCOMPARE(s.textures[0].width, 2);
        QCOMPARE(s.textures[0].height, 2);
        QCOMPARE(s.textures[0].at(0, 0), glm::vec3(1, 0, 0));
        QCOMPARE(s.textures[0].at(1, 0), glm::vec3(0, 1, 0));
        QCOMPARE(s.textures[0].at(0, 1), glm::vec3(0, 0, 1));

        QCOMPARE(s.spheres.size(), std::size_t(1));
        QCOMPARE_VEC(s.spheres[0].center, glm::dvec3(1, 2, 3));
        QCOMPARE(s.spheres[0].radius, 0.75);
        QCOMPARE(s.spheres[0].material, 0);
        QCOMPARE(s.planes.size(), std::size_t(1));
        QCOMPARE_VEC(s.planes[0].point, glm::dvec3(-5, 0, 5));
        QCOMPARE_VEC(s.planes[0].width, glm::dvec3(10, 0, 0));
        QCOMPARE_VEC(s.planes[0].height, glm::dvec3(0, 0, -10));
        QCOMPARE(s.planes[0].material, 0);
        QCOMPARE(s.boxes.size(), std::size_t(1));
        QCOMPARE_VEC(s.boxes[0].min, glm::dvec3(1.5, 0, -1));
        QCOMPARE_VEC(s.boxes[0].max, glm::dvec3(2.5, 1, 0));
        QCOMPARE(s.boxes[0].material, 0);

        QCOMPARE(s.render.maxDepth, 5);
        QCOMPARE(s.render.queueSize, 32);
        QCOMPARE(s.render.minPower, 0.01);
        QCOMPARE(s.render.samplesPerPixel, 4);
        QVERIFY(s.render.shading == Shading::Phong);
    }

    void omittedKeysTakeTheContractDefaults()
    {
        const Scene s = parseScene(
            minimalScene(R"("lights": [ { "position": [1, 2, 3] } ])"), "min.json", fixturesDir().toStdString());
        QVERIFY(!s.skybox);
        QCOMPARE_VEC(s.ambient, glm::dvec3(0.0));
        QCOMPARE(s.lights.size(), std::size_t(1));
        QCOMPARE_VEC(s.lights[0].color, glm::dvec3(1.0));
        QCOMPARE(s.lights[0].radius, 0.0);
        QCOMPARE(s.lights[0].samples, 1);
        QCOMPARE(s.materials.size(), std::size_t(1));
        QCOMPARE_VEC(s.materials[0].ambient, glm::dvec3(0.0));
        QCOMPARE_VEC(s.materials[0].diffuse, glm::dvec3(0.0));
        QCOMPARE_VEC(s.materials[0].specular, glm::dvec3(0.0));
        QCOMPARE(s.materials[0].shininess, 1.0);
        QCOMPARE(s.materials[0].texture, -1);
        QVERIFY(s.textures.empty());
        QVERIFY(s.spheres.empty());
        QVERIFY(s.planes.empty());
        QVERIFY(s.boxes.empty());
        QCOMPARE(s.render.maxDepth, 8);
        QCOMPARE(s.render.queueSize, 16);
        QCOMPARE(s.render.minPower, 0.001);
        QCOMPARE(s.render.samplesPerPixel, 1);
        QVERIFY(s.render.shading == Shading::RayTrace);

        // An empty render object takes every default too, and a null skybox means none.
        const Scene t = parseScene(
            minimalScene(R"("render": {}, "skybox": null, "lights": [])"), "min.json", fixturesDir().toStdString());
        QCOMPARE(t.render.maxDepth, 8);
        QVERIFY(t.render.shading == Shading::RayTrace);
        QVERIFY(!t.skybox);
        QVERIFY(t.lights.empty());
    }

    void extraObjectsAreIgnoredEverywhere()
    {
        // Unknown keys, duplicates and any types are fine inside "extra", at every level,
        // and "extra" among the materials is the tools' object, not a material.
        const QByteArray json = R"({
            "version": 1,
            "extra": { "title": "t", "anything": [1, "two", null, {"deep": {"x": 1, "x": 2}}] },
            "camera": { "position": [0, 1, 5], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 45,
                        "extra": { "lens": "pinhole" } },
            "lights": [ { "position": [1, 2, 3], "extra": { "name": "key light" } } ],
            "materials": {
                "extra": { "palette": "warm", "phong_factor": "not a number" },
                "red": { "phong_factor": 1, "eta": 0, "extra": { "shader": "none" } }
            },
            "spheres": [ { "center": [0, 0, 0], "radius": 1, "material": "red", "extra": { "id": 7 } } ],
            "planes": [ { "point": [0, 0, 0], "width": [1, 0, 0], "height": [0, 1, 0], "material": "red",
                          "extra": {} } ],
            "boxes": [ { "min": [0, 0, 0], "max": [1, 1, 1], "material": "red", "extra": { "radious": -1 } } ],
            "render": { "extra": { "shading": "pathtrace" } }
        })";
        const Scene s = parseScene(json, "extra.json", fixturesDir().toStdString());
        QCOMPARE(s.materials.size(), std::size_t(1));
        QCOMPARE(QString::fromStdString(s.materials[0].name), QStringLiteral("red"));
        QCOMPARE(s.spheres.size(), std::size_t(1));
        QVERIFY(s.render.shading == Shading::RayTrace);
        // The top-level title is kept for the window's gallery; a title of another type
        // is no title.
        QCOMPARE(QString::fromStdString(s.title), QStringLiteral("t"));
        QVERIFY(s.description.empty());
        const Scene numbered = parseScene(
            minimalScene(R"("extra": { "title": 7, "description": "d" })"), "extra.json", fixturesDir().toStdString());
        QVERIFY(numbered.title.empty());
        QCOMPARE(QString::fromStdString(numbered.description), QStringLiteral("d"));
    }

    void materialsAreIndexedInNameOrder()
    {
        // The file's order is not kept (QJsonObject sorts keys); the order by name is stable.
        const Scene s = parseScene(R"({ "version": 1,
            "camera": { "position": [0, 1, 5], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 45 },
            "materials": { "zinc": { "phong_factor": 1, "eta": 0 }, "amber": { "phong_factor": 0, "eta": 1.5 } },
            "spheres": [ { "center": [0, 0, 0], "radius": 1, "material": "zinc" },
                         { "center": [2, 0, 0], "radius": 1, "material": "amber" } ] })",
            "order.json", fixturesDir().toStdString());
        QCOMPARE(QString::fromStdString(s.materials[0].name), QStringLiteral("amber"));
        QCOMPARE(QString::fromStdString(s.materials[1].name), QStringLiteral("zinc"));
        QCOMPARE(s.spheres[0].material, 1);
        QCOMPARE(s.spheres[1].material, 0);
    }

    void integralNumberWrittenWithAFractionIsAnInteger()
    {
        const Scene s = parseScene(minimalScene(R"("render": { "max_depth": 4.0, "queue_size": 8e0 })"), "int.json",
            fixturesDir().toStdString());
        QCOMPARE(s.render.maxDepth, 4);
        QCOMPARE(s.render.queueSize, 8);
    }

    void sharedTextureFileIsLoadedOnce()
    {
        const Scene s = parseScene(R"({ "version": 1,
            "camera": { "position": [0, 1, 5], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 45 },
            "materials": { "a": { "phong_factor": 1, "eta": 0, "texture": "quad.png" },
                           "b": { "phong_factor": 1, "eta": 0, "texture": "./quad.png" },
                           "c": { "phong_factor": 1, "eta": 0 },
                           "d": { "phong_factor": 1, "eta": 0, "texture": "skyboxes/tiny/px.png" } } })",
            "shared.json", fixturesDir().toStdString());
        QCOMPARE(s.textures.size(), std::size_t(2));
        QCOMPARE(s.materials[0].texture, 0);
        QCOMPARE(s.materials[1].texture, 0);
        QCOMPARE(s.materials[2].texture, -1);
        QCOMPARE(s.materials[3].texture, 1);
        QCOMPARE(s.textures[1].width, 4);
    }

    void moreDistinctTexturesThanTheLimitAreRefused()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QByteArray materials;
        for (int i = 0; i <= limits::maxTextures; ++i) {
            const QString name = QStringLiteral("t%1").arg(i, 2, 10, QLatin1Char('0'));
            QVERIFY(QFile::copy(fixturesDir() + QStringLiteral("/quad.png"), dir.filePath(name + ".png")));
            materials += (i ? ", " : "")
                + QStringLiteral(R"("%1": { "phong_factor": 1, "eta": 0, "texture": "%1.png" })").arg(name).toUtf8();
        }
        const QByteArray json = R"({ "version": 1,
            "camera": { "position": [0, 1, 5], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 45 },
            "materials": { )"
            + materials + " } }";
        const auto e = refusal(json, dir.path());
        QVERIFY(e);
        QCOMPARE(
            QString::fromStdString(e->jsonPath()), QStringLiteral("materials.t%1.texture").arg(limits::maxTextures));
        QVERIFY2(QString::fromStdString(e->problem()).contains(QStringLiteral("more than 16 distinct texture files")),
            e->what());
    }

    // The object limits are the bounding hierarchy's (docs/scene-format.md): a scene at
    // the sphere limit loads; one more sphere, plane or box is refused with the count and
    // the limit.
    void objectLimitsAreAcceptedAndOneMoreRefused()
    {
        const auto spheres = [](int count) {
            QByteArray list;
            list.reserve(count * 48);
            for (int i = 0; i < count; ++i) {
                list += i ? ", " : "";
                list += QStringLiteral(R"({"center": [%1, 0, %2], "radius": 0.1, "material": "red"})")
                            .arg(i % 512)
                            .arg(i / 512)
                            .toUtf8();
            }
            return minimalScene(R"("spheres": [)" + list + "]");
        };
        QElapsedTimer timer;
        timer.start();
        const QByteArray atLimit = spheres(limits::maxSpheres);
        QVERIFY2(atLimit.size() <= limits::maxSceneFileBytes, "the file limit holds the sphere limit");
        QCOMPARE(parseScene(atLimit, "inline.json", fixturesDir().toStdString()).spheres.size(),
            std::size_t(limits::maxSpheres));
        qInfo("%d spheres (%lld bytes) parsed in %lld ms", limits::maxSpheres, static_cast<long long>(atLimit.size()),
            static_cast<long long>(timer.elapsed()));
        // One more of each kind: refused on the count, before any element is read.
        const std::pair<const char *, int> kinds[]
            = {{"spheres", limits::maxSpheres}, {"planes", limits::maxPlanes}, {"boxes", limits::maxBoxes}};
        for (const auto &[kind, limit] : kinds) {
            QByteArray list = "{}";
            for (int i = 0; i < limit; ++i)
                list += ", {}";
            const auto e = refusal(minimalScene("\"" + QByteArray(kind) + "\": [" + list + "]"));
            QVERIFY(e);
            QCOMPARE(QString::fromStdString(e->jsonPath()), QString::fromLatin1(kind));
            QVERIFY2(
                QString::fromStdString(e->problem())
                    .contains(
                        QStringLiteral("has %1 %2, more than the limit of %3").arg(limit + 1).arg(kind).arg(limit)),
                e->what());
        }
    }

    // world = T Rz Ry Rx S own, each rotation counter-clockwise looking down its axis: the
    // columns below are the images of the own axes, worked out by hand one step at a time
    // (x: S (2,0,0), Rx the same, Ry(90) takes x to -z, Rz keeps z: (0,0,-2); and so on).
    void transformAppliesScaleThenRotationsXYZThenTranslation()
    {
        const Scene s = parseScene(minimalScene(R"("boxes": [
                { "min": [0, 0, 0], "max": [1, 1, 1], "material": "red",
                  "transform": { "scale": [2, 3, 4], "rotate": [90, 90, 90], "translate": [10, 20, 30] } },
                { "min": [0, 0, 0], "max": [1, 1, 1], "material": "red", "transform": { "rotate": [0, 0, 30] } },
                { "min": [0, 0, 0], "max": [1, 1, 1], "material": "red", "transform": { "scale": 0.5 } },
                { "min": [0, 0, 0], "max": [1, 1, 1], "material": "red", "transform": {} },
                { "min": [0, 0, 0], "max": [1, 1, 1], "material": "red" } ])"),
            "transforms.json", fixturesDir().toStdString());
        QCOMPARE(s.boxes.size(), std::size_t(5));
        QVERIFY(s.boxes[0].transform);
        const Transform &t = *s.boxes[0].transform;
        // Multiples of 90 degrees are exact.
        QCOMPARE_VEC(t.linear[0], glm::dvec3(0, 0, -2));
        QCOMPARE_VEC(t.linear[1], glm::dvec3(0, 3, 0));
        QCOMPARE_VEC(t.linear[2], glm::dvec3(4, 0, 0));
        QCOMPARE_VEC(t.translation, glm::dvec3(10, 20, 30));
        QCOMPARE_VEC(transformPoint(t, glm::dvec3(1, 1, 1)), glm::dvec3(14, 23, 28));
        // min and max stay in the box's own coordinates.
        QCOMPARE_VEC(s.boxes[0].max, glm::dvec3(1, 1, 1));

        const glm::dmat3 &z30 = s.boxes[1].transform->linear;
        const double c = std::sqrt(3.0) / 2.0;
        const glm::dvec3 expected[3] = {{c, 0.5, 0}, {-0.5, c, 0}, {0, 0, 1}};
        for (int column = 0; column < 3; ++column)
            QVERIFY2(glm::length(z30[column] - expected[column]) < 1e-15, qPrintable(text(z30[column])));
        QCOMPARE_VEC(s.boxes[2].transform->linear[1], glm::dvec3(0, 0.5, 0));
        // Present but empty: the identity; absent: no transform at all.
        QVERIFY(s.boxes[3].transform);
        QVERIFY(s.boxes[3].transform->linear == glm::dmat3(1.0));
        QVERIFY(!s.boxes[4].transform);
    }

    void transformMatrixIsReadRowAfterRow()
    {
        const Scene s = parseScene(minimalScene(R"("boxes": [ { "min": [0, 0, 0], "max": [1, 1, 1], "material": "red",
                "transform": { "matrix": [0, -1, 0, 5,  1, 0, 0, 6,  0, 0, 2, 7,  0, 0, 0, 1] } } ])"),
            "matrix.json", fixturesDir().toStdString());
        const Transform &t = *s.boxes[0].transform;
        QCOMPARE_VEC(t.linear[0], glm::dvec3(0, 1, 0)); // the first column: M's first entries of rows 1-3
        QCOMPARE_VEC(t.linear[1], glm::dvec3(-1, 0, 0));
        QCOMPARE_VEC(t.linear[2], glm::dvec3(0, 0, 2));
        QCOMPARE_VEC(t.translation, glm::dvec3(5, 6, 7));
        QCOMPARE_VEC(transformPoint(t, glm::dvec3(1, 2, 3)), glm::dvec3(3, 7, 13));
    }

    void nearlySingularTransformIsRefusedAndAMirrorAccepted()
    {
        // A shear whose columns are 1e-11 rad apart passes the 1e-12 rule; 1e-13 does not.
        const auto box = [](const QByteArray &transform) {
            return minimalScene(R"("boxes": [ { "min": [0, 0, 0], "max": [1, 1, 1], "material": "red", "transform": )"
                + transform + " } ]");
        };
        QVERIFY(!refusal(box(R"({ "matrix": [1, 1, 0, 0,  0, 1e-11, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1] })")));
        const auto e = refusal(box(R"({ "matrix": [1, 1, 0, 0,  0, 1e-13, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1] })"));
        QVERIFY(e);
        QCOMPARE(QString::fromStdString(e->jsonPath()), QStringLiteral("boxes[0].transform.matrix"));
        // A huge uniform scale is no flattening: the rule is relative to the columns' lengths.
        QVERIFY(!refusal(box(R"({ "scale": 1e50 })")));
        const Scene mirrored = parseScene(box(R"({ "scale": [-1, 1, 1] })"), "m.json", fixturesDir().toStdString());
        QVERIFY(mirrors(*mirrored.boxes[0].transform));
    }

    void meshQuadBecomesTwoWorldTrianglesWithSmoothNormalsAndUvs()
    {
        const Scene s = parseScene(minimalScene(R"("meshes": [ { "file": "quad.obj", "material": "red",
                "transform": { "scale": 2, "translate": [0, 0, -2] } } ])"),
            "mesh.json", fixturesDir().toStdString());
        QCOMPARE(s.meshes.size(), std::size_t(1));
        QCOMPARE(QString::fromStdString(s.meshes[0].file), QStringLiteral("quad.obj"));
        QCOMPARE(s.meshes[0].material, 0);
        QCOMPARE(s.meshes[0].firstTriangle, 0);
        QCOMPARE(s.meshes[0].triangleCount, 2);
        QCOMPARE(s.triangles.size(), std::size_t(2));
        // f 1 2 3 4 is the fan (1 2 3), (1 3 4).
        const Triangle &a = s.triangles[0], &b = s.triangles[1];
        QCOMPARE_VEC(a.vertices[0], glm::dvec3(0, 0, -2));
        QCOMPARE_VEC(a.vertices[1], glm::dvec3(2, 0, -2));
        QCOMPARE_VEC(a.vertices[2], glm::dvec3(2, 2, -2));
        QCOMPARE_VEC(b.vertices[1], glm::dvec3(2, 2, -2));
        QCOMPARE_VEC(b.vertices[2], glm::dvec3(0, 2, -2));
        // The file's normals, normalised (a uniform scale keeps their direction).
        const double h = std::sqrt(0.5);
        QVERIFY(glm::length(a.normals[0] - glm::dvec3(-h, 0, h)) < 1e-15);
        QVERIFY(glm::length(a.normals[1] - glm::dvec3(h, 0, h)) < 1e-15);
        QVERIFY(glm::length(b.normals[2] - glm::dvec3(-h, 0, h)) < 1e-15);
        QVERIFY(a.uvs[2] == glm::dvec2(1, 1));
        QVERIFY(b.uvs[2] == glm::dvec2(0, 1));
        QCOMPARE(a.mesh, 0);
    }

    void meshWithoutNormalsOrUvsIsFlatWithBarycentricUvs()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        writeFile(dir.filePath(QStringLiteral("flat.obj")), "v 0 0 0\nv 0 0 -1\nv 0 1 0\nvn 1 0 0\nf 1//1 2//1 3\n");
        const Scene s = parseScene(minimalScene(R"("meshes": [ { "file": "flat.obj", "material": "red",
                "transform": { "rotate": [0, 90, 0] } } ])"),
            "flat.json", dir.path().toStdString());
        const Triangle &t = s.triangles[0];
        // Outward (0 0 -1) x (0 1 0) = +x in the file, turned to -z by the rotation about y.
        for (const glm::dvec3 &n : t.normals)
            QCOMPARE_VEC(n, glm::dvec3(0, 0, -1));
        QVERIFY(t.uvs[0] == glm::dvec2(0, 0) && t.uvs[1] == glm::dvec2(1, 0) && t.uvs[2] == glm::dvec2(0, 1));
    }

    // A closed tetrahedron whose faces turn counter-clockwise seen from outside: under a
    // mirror every geometric normal still points away from the middle, and the smooth
    // normals go with their corners.
    void mirroringTransformKeepsOutwardOutward()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        writeFile(dir.filePath(QStringLiteral("tetra.obj")),
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 -1\nvt 0.25 0.75\n"
            "f 1//1 3//1 2//1\nf 1 2 4\nf 1 4 3\nf 2 3 4\nf 1/1 2/1 3/1\n");
        for (const char *transform :
            {"{}", R"({ "scale": [1, -1, 1] })", R"({ "matrix": [0, 1, 0, 3,  1, 0, 0, 0,  0, 0, 2, 0,  0, 0, 0, 1] })",
                R"({ "scale": [-1, -2, -3], "rotate": [10, 20, 30] })"}) {
            const Scene s = parseScene(minimalScene(R"("meshes": [ { "file": "tetra.obj", "material": "red",
                    "transform": )" + QByteArray(transform)
                                           + " } ]"),
                "tetra.json", dir.path().toStdString());
            QCOMPARE(s.triangles.size(), std::size_t(5));
            glm::dvec3 middle(0.0);
            for (int i = 0; i < 4; ++i)
                middle += s.triangles[i].vertices[0] + s.triangles[i].vertices[1] + s.triangles[i].vertices[2];
            middle /= 12.0;
            for (int i = 0; i < 4; ++i) {
                const Triangle &t = s.triangles[i];
                const glm::dvec3 n = glm::cross(t.vertices[1] - t.vertices[0], t.vertices[2] - t.vertices[0]);
                const glm::dvec3 centre = (t.vertices[0] + t.vertices[1] + t.vertices[2]) / 3.0;
                QVERIFY2(glm::dot(n, centre - middle) > 0.0, transform);
                QVERIFY2(glm::dot(t.normals[0], n) > 0.0, transform);
            }
            // The -z face's file normal is carried by the inverse transpose: along its normal.
            const Triangle &bottom = s.triangles[0];
            const glm::dvec3 n = glm::normalize(
                glm::cross(bottom.vertices[1] - bottom.vertices[0], bottom.vertices[2] - bottom.vertices[0]));
            QVERIFY2(glm::length(bottom.normals[1] - n) < 1e-12, transform);
            // The last face is mapped at every corner: its uvs stay with it (also when v1 and v2 swap).
            // (tinyobjloader reads numbers to within a few units in the last place.)
            QVERIFY(glm::length(s.triangles[4].uvs[1] - glm::dvec2(0.25, 0.75)) < 1e-15);
        }
    }

    void zeroAreaFacesAreDropped()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        // A repeated corner, three corners on a line, and a face of area 1e-200 squared
        // (its cross product's square underflows): dropped. The good face is kept.
        writeFile(dir.filePath(QStringLiteral("some_flat.obj")),
            "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1e-200 0 0\nv 0 1e-200 0\n"
            "f 1 1 2\nf 1 2 3\nf 1 2 4\nf 1 5 6\n");
        const Scene s = parseScene(minimalScene(R"("meshes": [ { "file": "some_flat.obj", "material": "red" },
                { "file": "some_flat.obj", "material": "red", "transform": { "translate": [0, 0, 1] } } ])"),
            "flat.json", dir.path().toStdString());
        QCOMPARE(s.triangles.size(), std::size_t(2));
        QCOMPARE(s.meshes[1].firstTriangle, 1);
        QCOMPARE(s.meshes[1].triangleCount, 1);
        QCOMPARE(s.triangles[1].mesh, 1);
        QCOMPARE_VEC(s.triangles[1].vertices[2], glm::dvec3(0, 1, 1));
        QCOMPARE_VEC(s.triangles[1].normals[0], glm::dvec3(0, 0, 1));
    }

    void meshFileIsFoundBesideTheSceneAsTexturesAre()
    {
        // One file under two names is read once; a relative name is looked up in the scene's
        // folder (here the one parseScene is given), an absolute one where it says.
        const Scene s = parseScene(minimalScene(R"("meshes": [ { "file": "quad.obj", "material": "red" },
                { "file": "./quad.obj", "material": "red" } ])"),
            "two.json", fixturesDir().toStdString());
        QCOMPARE(s.triangles.size(), std::size_t(4));
        QCOMPARE(s.meshes[1].firstTriangle, 2);
        const QByteArray absolute = (fixturesDir() + QStringLiteral("/quad.obj")).toUtf8();
        QCOMPARE(parseScene(minimalScene(R"("meshes": [ { "file": ")" + absolute + R"(", "material": "red" } ])"),
                     "absolute.json", badScenesDir().toStdString())
                     .triangles.size(),
            std::size_t(2));
        const auto e
            = refusal(minimalScene(R"("meshes": [ { "file": "quad.obj", "material": "red" } ])"), badScenesDir());
        QVERIFY(e);
        QVERIFY2(
            QString::fromStdString(e->problem()).contains(badScenesDir() + QStringLiteral("/quad.obj")), e->what());
    }

    void aReloadWithUnchangedMeshFilesSharesTheirTriangles()
    {
        // The loader's mesh cache (scene/MeshCache.h): the same files with the same
        // transforms give the very triangles of the scene still held (the renderer then
        // keeps what it built of them); another transform, or the file saved again, is read
        // again.
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString obj = dir.filePath(QStringLiteral("quad.obj"));
        writeFile(obj, "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
        const QByteArray mesh = R"("meshes": [ { "file": "quad.obj", "material": "red" } ])";
        const std::string base = dir.path().toStdString();
        const Scene first = parseScene(minimalScene(mesh), "a.json", base);
        const Scene edited
            = parseScene(minimalScene(R"("lights": [ { "position": [1, 2, 3] } ], )" + mesh), "a.json", base);
        QVERIFY(edited.triangles.sharesDataWith(first.triangles));
        QCOMPARE(edited.meshes[0].triangleCount, 2);
        const Scene moved = parseScene(
            minimalScene(R"("meshes": [ { "file": "quad.obj", "material": "red", "transform": { "scale": 2 } } ])"),
            "a.json", base);
        QVERIFY(!moved.triangles.sharesDataWith(first.triangles));
        QCOMPARE_VEC(moved.triangles[0].vertices[1], glm::dvec3(2, 0, 0));

        // Saved again (one more face) a second later: read again, the new face in it.
        const Scene again = parseScene(minimalScene(mesh), "a.json", base);
        QCOMPARE(again.triangles.size(), std::size_t(2));
        writeFile(obj, "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\nf 1 3 2\n");
        QFile(obj).setFileTime(QDateTime::currentDateTime().addSecs(1), QFileDevice::FileModificationTime);
        const Scene saved = parseScene(minimalScene(mesh), "a.json", base);
        QVERIFY(!saved.triangles.sharesDataWith(again.triangles));
        QCOMPARE(saved.triangles.size(), std::size_t(3));
    }

    void meshFilesOverTheByteLimitAreRefusedBeforeTheyAreRead()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        // A sparse file: its size is all that is looked at.
        QFile big(dir.filePath(QStringLiteral("big.obj")));
        QVERIFY(big.open(QIODevice::WriteOnly));
        QVERIFY(big.resize(limits::maxSceneMeshFileBytes + 1));
        big.close();
        writeFile(dir.filePath(QStringLiteral("small.obj")), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        QElapsedTimer timer;
        timer.start();
        const auto alone
            = refusal(minimalScene(R"("meshes": [ { "file": "big.obj", "material": "red" } ])"), dir.path());
        QVERIFY(alone);
        QCOMPARE(QString::fromStdString(alone->jsonPath()), QStringLiteral("meshes[0].file"));
        QVERIFY2(QString::fromStdString(alone->problem())
                     .startsWith(QStringLiteral("big.obj: its 268435457 bytes bring the scene's OBJ files to 268435457 "
                                                "bytes, more than the limit of 268435456")),
            alone->what());
        // At the limit by itself, but not after the small one.
        QVERIFY(big.resize(limits::maxSceneMeshFileBytes));
        const auto after = refusal(minimalScene(R"("meshes": [ { "file": "small.obj", "material": "red" },
                { "file": "big.obj", "material": "red" } ])"),
            dir.path());
        QVERIFY(after);
        QCOMPARE(QString::fromStdString(after->jsonPath()), QStringLiteral("meshes[1].file"));
        QVERIFY2(QString::fromStdString(after->problem()).contains(QStringLiteral("more than the limit of 268435456")),
            after->what());
        // Reported, not asserted (a timed test would flake on a busy machine): no byte was read.
        qInfo("both refused in %lld ms", static_cast<long long>(timer.elapsed()));
    }

    void trianglesPastTheSceneLimitAreRefusedAtTheFaceThatGoesPastIt()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        // quad.obj's 2 triangles first leave room for maxTriangles - 2: face number
        // maxTriangles - 1 of this file (line 3 + maxTriangles - 1) is one too many.
        QByteArray obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
        obj.reserve(obj.size() + 8 * limits::maxTriangles);
        for (int i = 0; i < limits::maxTriangles; ++i)
            obj += "f 1 2 3\n";
        writeFile(dir.filePath(QStringLiteral("many.obj")), obj);
        QVERIFY(QFile::copy(fixturesDir() + QStringLiteral("/quad.obj"), dir.filePath(QStringLiteral("quad.obj"))));
        const auto e = refusal(minimalScene(R"("meshes": [ { "file": "quad.obj", "material": "red" },
                { "file": "many.obj", "material": "red" } ])"),
            dir.path());
        QVERIFY(e);
        QCOMPARE(QString::fromStdString(e->jsonPath()), QStringLiteral("meshes[1].file"));
        QVERIFY2(QString::fromStdString(e->problem())
                     .startsWith(QStringLiteral("many.obj:%1: the scene's meshes have more than 1048576 triangles")
                                     .arg(3 + limits::maxTriangles - 1)),
            e->what());
    }

    void skyboxValueOutsideAFileGoesThroughTheSameRule()
    {
        // The window's skybox key: loadSceneSkybox, the "skybox" key's rule and refusal.
        const QByteArray saved = qgetenv("RAYTRACE_SKYBOX_DIR");
        qputenv("RAYTRACE_SKYBOX_DIR", (fixturesDir() + QStringLiteral("/skyboxes")).toUtf8());
        std::optional<CubeMap> sky;
        std::optional<SceneError> unknown;
        try {
            sky = loadSceneSkybox("tiny", "window.json", badScenesDir().toStdString());
            loadSceneSkybox("lake_typo", "window.json", badScenesDir().toStdString());
        } catch (const SceneError &e) {
            unknown = e;
        }
        if (saved.isNull())
            qunsetenv("RAYTRACE_SKYBOX_DIR");
        else
            qputenv("RAYTRACE_SKYBOX_DIR", saved);
        QVERIFY(sky);
        QCOMPARE(sky->size(), 4);
        QVERIFY(unknown);
        QCOMPARE(QString::fromStdString(unknown->file()), QStringLiteral("window.json"));
        QCOMPARE(QString::fromStdString(unknown->jsonPath()), QStringLiteral("skybox"));
    }

    void skyboxIsFoundByItsBundledName()
    {
        // A name with no folder beside the scene is looked up among the bundled skyboxes.
        const QByteArray saved = qgetenv("RAYTRACE_SKYBOX_DIR");
        qputenv("RAYTRACE_SKYBOX_DIR", (fixturesDir() + QStringLiteral("/skyboxes")).toUtf8());
        std::optional<Scene> s;
        std::optional<SceneError> unknown;
        try {
            s = parseScene(minimalScene(R"("skybox": "tiny")"), "bundled.json", badScenesDir().toStdString());
            parseScene(minimalScene(R"("skybox": "lake_typo")"), "bundled.json", badScenesDir().toStdString());
        } catch (const SceneError &e) {
            unknown = e;
        }
        if (saved.isNull())
            qunsetenv("RAYTRACE_SKYBOX_DIR");
        else
            qputenv("RAYTRACE_SKYBOX_DIR", saved);
        QVERIFY(s && s->skybox);
        QCOMPARE(s->skybox->size(), 4);
        QVERIFY(unknown);
        QCOMPARE(QString::fromStdString(unknown->jsonPath()), QStringLiteral("skybox"));
        QVERIFY2(
            QString::fromStdString(unknown->problem()).contains(QStringLiteral("(bundled: tiny)")), unknown->what());
    }

    void missingFileIsRefusedWithAnEmptyPath()
    {
        const std::string path = (badScenesDir() + QStringLiteral("/does_not_exist.json")).toStdString();
        try {
            loadSceneFile(path);
            QFAIL("a missing file was accepted");
        } catch (const SceneError &e) {
            QVERIFY(e.jsonPath().empty());
            QCOMPARE(QString::fromUtf8(e.what()), QString::fromStdString(path + ": no such file"));
        }
        try {
            loadSceneFile(badScenesDir().toStdString());
            QFAIL("a folder was accepted");
        } catch (const SceneError &e) {
            QVERIFY(QString::fromStdString(e.problem()).contains(QStringLiteral("is a folder")));
        }
    }

    void oversizedFileIsRefusedBeforeParsing()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString path = dir.filePath(QStringLiteral("huge.json"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        const QByteArray padding(static_cast<int>(limits::maxSceneFileBytes), ' ');
        file.write(minimalScene() + padding);
        file.close();
        for (int viaFile = 0; viaFile < 2; ++viaFile) {
            try {
                if (viaFile) {
                    loadSceneFile(path.toStdString());
                } else {
                    parseScene(minimalScene() + padding, "huge.json", ".");
                }
                QFAIL("an oversized scene was accepted");
            } catch (const SceneError &e) {
                QVERIFY(e.jsonPath().empty());
                QVERIFY2(QString::fromStdString(e.problem())
                             .contains(QStringLiteral("more than the limit of 33554432 bytes")),
                    e.what());
            }
        }
    }

    void nestingAtTheLimitIsAccepted()
    {
        // The top-level object is level 1: "extra" holding 14 more levels reaches 16.
        QByteArray nested = "{}";
        for (int i = 0; i < 14; ++i)
            nested = "{\"n\": " + nested + "}";
        QVERIFY(!refusal(minimalScene("\"extra\": " + nested)));
        const auto e = refusal(minimalScene("\"extra\": {\"n\": " + nested + "}"));
        QVERIFY(e);
        QVERIFY2(QString::fromStdString(e->problem()).contains(QStringLiteral("nested deeper than 16")), e->what());
    }

    void refusedSceneLeavesTheLastGoodSceneUntouched()
    {
        // The window keeps its last good scene: a refusal must not hand out part of a new one,
        // even when it comes last, after everything else has been read (a missing texture).
        Scene shown
            = parseScene(minimalScene(R"("spheres": [ { "center": [0, 0, 0], "radius": 1, "material": "red" } ])"),
                "good.json", fixturesDir().toStdString());
        const QByteArray bad = R"({ "version": 1,
            "camera": { "position": [0, 1, 5], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 45 },
            "materials": { "red": { "phong_factor": 1, "eta": 0, "texture": "missing.png" } },
            "spheres": [ { "center": [0, 0, 0], "radius": 2, "material": "red" },
                         { "center": [3, 0, 0], "radius": 1, "material": "red" } ] })";
        bool refused = false;
        try {
            shown = parseScene(bad, "bad.json", fixturesDir().toStdString());
        } catch (const SceneError &e) {
            refused = true;
            QCOMPARE(QString::fromStdString(e.jsonPath()), QStringLiteral("materials.red.texture"));
        }
        QVERIFY(refused);
        QCOMPARE(QString::fromStdString(shown.fileName), QStringLiteral("good.json"));
        QCOMPARE(shown.spheres.size(), std::size_t(1));
        QCOMPARE(shown.spheres[0].radius, 1.0);
    }

    void keptViewCameraFollowsTheCameraRules()
    {
        // A kept view's camera is read by the scene format's camera rules.
        const Camera camera = parseViewCamera(
            R"({"version": 1, "camera": {"position": [0.1, 2, 8], "target": [0, 0.8, 0], "up": [0, 1, 0],
                "fov_y": 37.5}, "size": [640, 480], "scene": "x.json", "render": {}})",
            "view.json");
        QCOMPARE(camera.position, glm::dvec3(0.1, 2, 8));
        QCOMPARE(camera.fovYDegrees, 37.5);
        const auto refusal = [](const char *json) {
            try {
                parseViewCamera(json, "view.json");
            } catch (const SceneError &e) {
                return std::string(e.what());
            }
            return std::string("accepted");
        };
        QCOMPARE(refusal(R"({"camera": {"position": [0, 0, 0], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 45}})"),
            std::string("view.json: camera.target: must differ from camera.position"));
        QVERIFY(refusal(R"({"size": [1, 1]})").find("view.json: camera") != std::string::npos);
        QVERIFY(refusal(R"({"camera": {}, "lights": []})").find("lights") != std::string::npos);
    }

    void sampleSceneLoads_data()
    {
        QTest::addColumn<QString>("file");
        const QStringList files = QDir(test::scenesDir()).entryList({QStringLiteral("*.json")}, QDir::Files);
        QVERIFY(files.contains(QStringLiteral("default.json")));
        for (const QString &file : files)
            QTest::newRow(qPrintable(file)) << file;
    }

    void sampleSceneLoads()
    {
        QFETCH(QString, file);
        const QString path = test::scenesDir() + QLatin1Char('/') + file;
        try {
            const Scene s = loadSceneFile(path.toStdString());
            QVERIFY(!s.materials.empty());
            // The render tests draw every sample scene at 160x120: one sample per pixel keeps them fast.
            QCOMPARE(s.render.samplesPerPixel, 1);
        } catch (const SceneError &e) {
            QFAIL(e.what());
        }
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject extra = QJsonDocument::fromJson(f.readAll()).object().value("extra").toObject();
        QVERIFY2(!extra.value("title").toString().isEmpty(), "a sample scene has a title for people");
        QVERIFY2(!extra.value("description").toString().isEmpty(), "a sample scene has a description for people");
        // What the window's gallery shows is the file's own text.
        const Scene s = loadSceneFile(path.toStdString());
        QCOMPARE(QString::fromStdString(s.title), extra.value("title").toString());
        QCOMPARE(QString::fromStdString(s.description), extra.value("description").toString());
    }
};

QTEST_GUILESS_MAIN(SceneLoaderTest)
#include "test_scene_loader.moc"
