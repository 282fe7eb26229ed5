// Tests for app/scene's SceneLoader: every refusal of the table tests/data/bad_scenes/cases.json
// (shared with the CLI test) names its path and problem; a valid scene fills every field and
// every default of the contract; "extra" is ignored; the sample scenes load.
#include "scene/SceneLoader.h"
#include "support/TestSupport.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <optional>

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
