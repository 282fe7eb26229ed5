// Tests for app/cli: the command-line contract (docs/cli.md) run as a user runs it,
// as a separate process: exit statuses, messages, output files, --stats.
#include "image/ImageCompare.h"
#include "image/ImageFile.h"
#include "support/TestSupport.h"

#include <QtTest>

using namespace rt;

namespace {

struct Run {
    int status = -1;
    QString out, err;
};

Run raytrace(const QStringList &arguments)
{
    QProcess process;
    process.start(QStringLiteral(RT_RAYTRACE_BINARY), arguments);
    Run run;
    if (!process.waitForFinished(240000))
        return run;
    run.status = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    run.out = QString::fromUtf8(process.readAllStandardOutput());
    run.err = QString::fromUtf8(process.readAllStandardError());
    return run;
}

QString output(const QString &name)
{
    return test::outputDir() + QLatin1Char('/') + name;
}

QJsonArray badSceneCases()
{
    QFile file(test::testDataDir() + QStringLiteral("/bad_scenes/cases.json"));
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(file.readAll()).array();
}

} // namespace

class CliTest : public QObject {
    Q_OBJECT
    // Runs of every bad scene, by file name, made up front a few processes at a time:
    // one after another they took two minutes, most of it process start-up.
    QHash<QString, Run> m_badSceneRuns;

private slots:
    void initTestCase()
    {
        constexpr int concurrent = 6;
        const QJsonArray cases = badSceneCases();
        for (int first = 0; first < cases.size(); first += concurrent) {
            std::vector<std::pair<QString, std::unique_ptr<QProcess>>> batch;
            for (int i = first; i < std::min<int>(first + concurrent, cases.size()); ++i) {
                const QString file = cases[i].toObject().value(QStringLiteral("file")).toString();
                auto process = std::make_unique<QProcess>();
                process->start(QStringLiteral(RT_RAYTRACE_BINARY),
                    {QStringLiteral("--render"), test::testDataDir() + QStringLiteral("/bad_scenes/") + file,
                        QStringLiteral("-o"), output(file + QStringLiteral(".png")), QStringLiteral("--size"),
                        QStringLiteral("16x12")});
                batch.emplace_back(file, std::move(process));
            }
            for (auto &[file, process] : batch) {
                Run run;
                if (process->waitForFinished(240000) && process->exitStatus() == QProcess::NormalExit)
                    run.status = process->exitCode();
                run.out = QString::fromUtf8(process->readAllStandardOutput());
                run.err = QString::fromUtf8(process->readAllStandardError());
                m_badSceneRuns.insert(file, run);
            }
        }
    }

    void badSceneIsRefusedWithExit2AndItsPath_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("jsonPath");
        const QJsonArray cases = badSceneCases();
        QVERIFY2(cases.size() >= 25, "tests/data/bad_scenes/cases.json holds the table of bad scenes");
        for (const QJsonValue &entry : cases) {
            const QJsonObject c = entry.toObject();
            QTest::newRow(qPrintable(c.value(QStringLiteral("file")).toString()))
                << c.value(QStringLiteral("file")).toString() << c.value(QStringLiteral("json_path")).toString();
        }
    }

    void badSceneIsRefusedWithExit2AndItsPath()
    {
        QFETCH(QString, file);
        QFETCH(QString, jsonPath);
        QVERIFY2(m_badSceneRuns.contains(file), "run in initTestCase");
        const Run &run = m_badSceneRuns[file];
        QCOMPARE(run.status, 2);
        const QStringList lines = run.err.trimmed().split(QLatin1Char('\n'));
        QCOMPARE(lines.size(), 1); // one clear message
        QVERIFY2(run.err.contains(file), qPrintable(run.err));
        if (!jsonPath.isEmpty())
            QVERIFY2(run.err.contains(jsonPath), qPrintable(run.err));
        QVERIFY2(!QFile::exists(output(file + QStringLiteral(".png"))), "nothing is drawn from a refused scene");
    }

    void referenceRefusesTheSameScenes()
    {
        const QString scene = test::testDataDir() + QStringLiteral("/bad_scenes/radius_string.json");
        const Run run = raytrace({QStringLiteral("--reference"), scene, QStringLiteral("-o"),
            output(QStringLiteral("r.png")), QStringLiteral("--size"), QStringLiteral("16x12")});
        QCOMPARE(run.status, 2);
    }

    void badArgumentsExitWith2_data()
    {
        QTest::addColumn<QStringList>("arguments");
        const QString scene = test::scenesDir() + QStringLiteral("/glass_ball.json");
        const QString png = output(QStringLiteral("args.png"));
        QTest::newRow("unknown option") << QStringList {QStringLiteral("--frobnicate")};
        QTest::newRow("no output") << QStringList {
            QStringLiteral("--render"), scene, QStringLiteral("--size"), QStringLiteral("8x8")};
        QTest::newRow("no size") << QStringList {QStringLiteral("--render"), scene, QStringLiteral("-o"), png};
        QTest::newRow("bad size") << QStringList {QStringLiteral("--render"), scene, QStringLiteral("-o"), png,
            QStringLiteral("--size"), QStringLiteral("8by8")};
        QTest::newRow("zero size") << QStringList {QStringLiteral("--render"), scene, QStringLiteral("-o"), png,
            QStringLiteral("--size"), QStringLiteral("0x8")};
        QTest::newRow("bad backend") << QStringList {QStringLiteral("--render"), scene, QStringLiteral("-o"), png,
            QStringLiteral("--size"), QStringLiteral("8x8"), QStringLiteral("--backend"), QStringLiteral("vulkan")};
        QTest::newRow("bad frames") << QStringList {QStringLiteral("--render"), scene, QStringLiteral("-o"), png,
            QStringLiteral("--size"), QStringLiteral("8x8"), QStringLiteral("--frames"), QStringLiteral("0")};
        QTest::newRow("unknown format") << QStringList {QStringLiteral("--render"), scene, QStringLiteral("-o"),
            output(QStringLiteral("x.unknownformat")), QStringLiteral("--size"), QStringLiteral("8x8")};
        QTest::newRow("both modes") << QStringList {QStringLiteral("--render"), scene, QStringLiteral("--reference"),
            scene, QStringLiteral("-o"), png, QStringLiteral("--size"), QStringLiteral("8x8")};
        const QString moving = test::scenesDir() + QStringLiteral("/bouncing_ball.json");
        const QStringList movingRender {
            QStringLiteral("--render"), moving, QStringLiteral("--size"), QStringLiteral("8x8"), QStringLiteral("-o")};
        QTest::newRow("negative time") << movingRender
                + QStringList {png, QStringLiteral("--time"), QStringLiteral("-1")};
        QTest::newRow("time not a number")
            << movingRender + QStringList {png, QStringLiteral("--time"), QStringLiteral("soon")};
        QTest::newRow("time in window mode") << QStringList {moving, QStringLiteral("--time"), QStringLiteral("1")};
        const QString frames = output(QStringLiteral("bad-seq/f_%03d.png"));
        QTest::newRow("sequence one value")
            << movingRender + QStringList {frames, QStringLiteral("--sequence"), QStringLiteral("24")};
        QTest::newRow("sequence zero fps") << movingRender
                + QStringList {frames, QStringLiteral("--sequence"), QStringLiteral("0"), QStringLiteral("1")};
        QTest::newRow("sequence negative duration") << movingRender
                + QStringList {frames, QStringLiteral("--sequence"), QStringLiteral("24"), QStringLiteral("-2")};
        QTest::newRow("sequence without a frame number") << movingRender
                + QStringList {png, QStringLiteral("--sequence"), QStringLiteral("24"), QStringLiteral("1")};
        QTest::newRow("sequence with two frame numbers") << movingRender
                + QStringList {output(QStringLiteral("f_%d_%d.png")), QStringLiteral("--sequence"),
                    QStringLiteral("24"), QStringLiteral("1")};
        QTest::newRow("sequence with a string conversion") << movingRender
                + QStringList {output(QStringLiteral("f_%s.png")), QStringLiteral("--sequence"), QStringLiteral("24"),
                    QStringLiteral("1")};
        QTest::newRow("sequence with --frames") << movingRender
                + QStringList {frames, QStringLiteral("--sequence"), QStringLiteral("24"), QStringLiteral("1"),
                    QStringLiteral("--frames"), QStringLiteral("2")};
        QTest::newRow("unknown language") << QStringList {QStringLiteral("--lang"), QStringLiteral("fr")};
        QTest::newRow("language for a headless render")
            << QStringList {QStringLiteral("--render"), scene, QStringLiteral("-o"), png, QStringLiteral("--size"),
                   QStringLiteral("8x8"), QStringLiteral("--lang"), QStringLiteral("zh_CN")};
        QTest::newRow("language for the bench")
            << QStringList {QStringLiteral("--bench"), scene, QStringLiteral("--lang"), QStringLiteral("en")};
        QTest::newRow("unknown view") << QStringList {QStringLiteral("--render"), scene, QStringLiteral("-o"), png,
            QStringLiteral("--size"), QStringLiteral("8x8"), QStringLiteral("--view"), QStringLiteral("xray")};
        QTest::newRow("unknown effect") << QStringList {QStringLiteral("--render"), scene, QStringLiteral("-o"), png,
            QStringLiteral("--size"), QStringLiteral("8x8"), QStringLiteral("--effects-off"),
            QStringLiteral("shadows,fog")};
        QTest::newRow("view without a headless mode")
            << QStringList {QStringLiteral("--view"), QStringLiteral("depth")};
        QTest::newRow("missing scene file")
            << QStringList {QStringLiteral("--render"), QStringLiteral("/no/such/scene.json"), QStringLiteral("-o"),
                   png, QStringLiteral("--size"), QStringLiteral("8x8")};
    }

    void badArgumentsExitWith2()
    {
        QFETCH(QStringList, arguments);
        const Run run = raytrace(arguments);
        QCOMPARE(run.status, 2);
        QVERIFY2(!run.err.trimmed().isEmpty(), "a message on stderr");
    }

    void renderWritesPngAndStatsJson()
    {
        const QString out = output(QStringLiteral("stats.png"));
        QFile::remove(out);
        const Run run = raytrace({QStringLiteral("--render"), test::scenesDir() + QStringLiteral("/glass_ball.json"),
            QStringLiteral("-o"), out, QStringLiteral("--size"), QStringLiteral("40x30"), QStringLiteral("--frames"),
            QStringLiteral("3"), QStringLiteral("--stats")});
        QVERIFY2(run.status == 0, qPrintable(run.err));
        const QJsonObject stats = QJsonDocument::fromJson(run.out.toUtf8()).object();
        for (const char *key :
            {"width", "height", "frames", "ms_per_frame_median", "backend", "gl_renderer", "features"})
            QVERIFY2(stats.contains(QLatin1String(key)), key);
        QCOMPARE(stats.value(QStringLiteral("width")).toInt(), 40);
        QCOMPARE(stats.value(QStringLiteral("frames")).toInt(), 3);
        QCOMPARE(stats.value(QStringLiteral("backend")).toString(), QStringLiteral("egl"));
        QVERIFY(stats.value(QStringLiteral("ms_per_frame_median")).toDouble() > 0.0);
        QVERIFY(stats.value(QStringLiteral("features")).toArray().contains(QStringLiteral("refraction")));
        const Image image = readImage(out.toStdString(), 64);
        QCOMPARE(image.width, 40);
        QCOMPARE(image.height, 30);
    }

    void exrKeepsUnclampedFloatsAndPngClamps()
    {
        // A white light of intensity 3 on a white plane: linear values far above 1.
        const QString scene = test::testDataDir() + QStringLiteral("/cli/overexposed.json");
        const QString exr = output(QStringLiteral("bright.exr")), png = output(QStringLiteral("bright.png"));
        for (const QString &out : {exr, png}) {
            const Run run = raytrace({QStringLiteral("--render"), scene, QStringLiteral("-o"), out,
                QStringLiteral("--size"), QStringLiteral("21x21")});
            QVERIFY2(run.status == 0, qPrintable(run.err));
        }
        const Image floats = readImage(exr.toStdString(), 64), bytes = readImage(png.toStdString(), 64);
        QVERIFY2(floats.at(10, 10).r > 1.5f, "EXR keeps the linear value");
        QCOMPARE(bytes.at(10, 10).r, 1.0f);
    }

    void referenceWritesTheImageAndStats()
    {
        const QString out = output(QStringLiteral("reference.exr"));
        const Run run = raytrace({QStringLiteral("--reference"), test::scenesDir() + QStringLiteral("/glass_ball.json"),
            QStringLiteral("-o"), out, QStringLiteral("--size"), QStringLiteral("32x24"), QStringLiteral("--stats")});
        QVERIFY2(run.status == 0, qPrintable(run.err));
        const QJsonObject stats = QJsonDocument::fromJson(run.out.toUtf8()).object();
        QCOMPARE(stats.value(QStringLiteral("backend")).toString(), QStringLiteral("cpu-reference"));
        QCOMPARE(readImage(out.toStdString(), 64).width, 32);
    }

    void heatmapViewWritesTheFramesTotalsAndAgreesWithTheReference()
    {
        // The same counts from both tracers (docs/views.md): the same totals in --stats and
        // the same picture, glass_ball without its refraction (a mirror ball then).
        QJsonObject totals[2];
        Image pictures[2];
        const QString modes[2] = {QStringLiteral("--render"), QStringLiteral("--reference")};
        for (int k = 0; k < 2; ++k) {
            const QString out = output(QStringLiteral("heatmap%1.png").arg(k));
            const Run run = raytrace({modes[k], test::scenesDir() + QStringLiteral("/glass_ball.json"),
                QStringLiteral("-o"), out, QStringLiteral("--size"), QStringLiteral("40x30"), QStringLiteral("--view"),
                QStringLiteral("heatmap"), QStringLiteral("--effects-off"), QStringLiteral("refraction"),
                QStringLiteral("--stats")});
            QVERIFY2(run.status == 0, qPrintable(run.err));
            totals[k] = QJsonDocument::fromJson(run.out.toUtf8()).object();
            pictures[k] = readImage(out.toStdString(), 64);
            QCOMPARE(totals[k].value(QStringLiteral("view")).toString(), QStringLiteral("heatmap"));
            QCOMPARE(
                totals[k].value(QStringLiteral("effects_off")).toArray(), QJsonArray {QStringLiteral("refraction")});
            QVERIFY(!totals[k].value(QStringLiteral("features")).toArray().contains(QStringLiteral("refraction")));
        }
        // A primary ray per pixel, and the reflected ray of each pixel on the ball.
        const double queueRays = totals[0].value(QStringLiteral("queue_rays")).toDouble();
        QVERIFY(queueRays > 40 * 30 && queueRays < 2 * 40 * 30);
        // test_frame_views' tolerance: at most 0.5% of pixels (silhouettes) may differ.
        QVERIFY(std::abs(queueRays - totals[1].value(QStringLiteral("queue_rays")).toDouble()) <= 0.005 * queueRays);
        QCOMPARE(totals[0].value(QStringLiteral("max_rays_per_pixel")).toInt(), 2);
        QVERIFY(compareImages(pictures[0], pictures[1], 0.0).fractionOver <= 0.005);
    }

    void cameraOfAKeptViewIsTheCameraTraced()
    {
        // --camera VIEW traces the scene through VIEW's camera: the same image as the scene
        // file with that camera written in (docs/cli.md, "Kept views").
        const QString view = output(QStringLiteral("kept.view.json"));
        const QByteArray camera
            = R"({"position": [1.5, 0.8, 3.6], "target": [0, 0.1, 0], "up": [0, 1, 0], "fov_y": 50})";
        QFile viewFile(view);
        QVERIFY(viewFile.open(QIODevice::WriteOnly | QIODevice::Truncate));
        viewFile.write(R"({"version": 1, "camera": )" + camera + "}");
        viewFile.close();
        QFile sceneFile(test::scenesDir() + QStringLiteral("/glass_ball.json"));
        QVERIFY(sceneFile.open(QIODevice::ReadOnly));
        QJsonObject scene = QJsonDocument::fromJson(sceneFile.readAll()).object();
        scene.insert(QStringLiteral("camera"), QJsonDocument::fromJson(camera).object());
        const QString moved = output(QStringLiteral("glass_ball_moved.json"));
        QFile movedFile(moved);
        QVERIFY(movedFile.open(QIODevice::WriteOnly | QIODevice::Truncate));
        movedFile.write(QJsonDocument(scene).toJson());
        movedFile.close();

        const QString viaView = output(QStringLiteral("via-view.exr")),
                      viaScene = output(QStringLiteral("via-scene.exr"));
        Run run = raytrace({QStringLiteral("--render"), test::scenesDir() + QStringLiteral("/glass_ball.json"),
            QStringLiteral("--camera"), view, QStringLiteral("-o"), viaView, QStringLiteral("--size"),
            QStringLiteral("40x30")});
        QVERIFY2(run.status == 0, qPrintable(run.err));
        run = raytrace({QStringLiteral("--render"), moved, QStringLiteral("-o"), viaScene, QStringLiteral("--size"),
            QStringLiteral("40x30")});
        QVERIFY2(run.status == 0, qPrintable(run.err));
        QCOMPARE(compareImages(readImage(viaView.toStdString(), 64), readImage(viaScene.toStdString(), 64), 0.0).maxAbs,
            0.0);

        // A file without a camera: exit 2, the file named.
        run = raytrace({QStringLiteral("--render"), test::scenesDir() + QStringLiteral("/glass_ball.json"),
            QStringLiteral("--camera"), viaScene, QStringLiteral("-o"), viaView, QStringLiteral("--size"),
            QStringLiteral("8x8")});
        QCOMPARE(run.status, 2);
        QVERIFY2(run.err.contains(QStringLiteral("via-scene.exr")), qPrintable(run.err));
    }

    void osmesaBackendRenders()
    {
        const QString out = output(QStringLiteral("osmesa.png"));
        const Run run = raytrace({QStringLiteral("--render"), test::scenesDir() + QStringLiteral("/glass_ball.json"),
            QStringLiteral("-o"), out, QStringLiteral("--size"), QStringLiteral("24x16"), QStringLiteral("--backend"),
            QStringLiteral("osmesa"), QStringLiteral("--stats")});
        QVERIFY2(run.status == 0, qPrintable(run.err));
        QCOMPARE(QJsonDocument::fromJson(run.out.toUtf8()).object().value(QStringLiteral("backend")).toString(),
            QStringLiteral("osmesa"));
    }

    void timeRendersTheMovingSceneAtThatTime()
    {
        // The ball is dropped from 2 m: at 0.5 s it is near the floor, another picture.
        const QString scene = test::scenesDir() + QStringLiteral("/bouncing_ball.json");
        const QString atZero = output(QStringLiteral("time-0.exr")), later = output(QStringLiteral("time-0.5.exr"));
        const Run first = raytrace({QStringLiteral("--render"), scene, QStringLiteral("-o"), atZero,
            QStringLiteral("--size"), QStringLiteral("48x36")});
        const Run second
            = raytrace({QStringLiteral("--render"), scene, QStringLiteral("-o"), later, QStringLiteral("--size"),
                QStringLiteral("48x36"), QStringLiteral("--time"), QStringLiteral("0.5"), QStringLiteral("--stats")});
        QVERIFY2(first.status == 0 && second.status == 0, qPrintable(first.err + second.err));
        QCOMPARE(QJsonDocument::fromJson(second.out.toUtf8()).object().value(QStringLiteral("time")).toDouble(), 0.5);
        const ImageDifference d
            = compareImages(readImage(later.toStdString(), 64), readImage(atZero.toStdString(), 64), 0.1);
        qInfo("--time 0.5 vs 0: %s", d.summary().c_str());
        QVERIFY(d.fractionOver > 0.005);
    }

    void sequenceWritesTheExpectedFrames()
    {
        // 10 frames per second for 0.25 s from 0.2 s: k / 10 < 0.25 for k = 0, 1, 2, the
        // frames at 0.2, 0.3 and 0.4 s, into a folder that does not exist yet. Each must
        // be the --render --time of its time, exactly (one renderer, one scene).
        const QString scene = test::scenesDir() + QStringLiteral("/bouncing_ball.json");
        QDir(output(QStringLiteral("sequence"))).removeRecursively();
        const QString pattern = output(QStringLiteral("sequence/ball_%03d.exr"));
        const Run run = raytrace({QStringLiteral("--render"), scene, QStringLiteral("-o"), pattern,
            QStringLiteral("--size"), QStringLiteral("48x36"), QStringLiteral("--time"), QStringLiteral("0.2"),
            QStringLiteral("--sequence"), QStringLiteral("10"), QStringLiteral("0.25")});
        QVERIFY2(run.status == 0, qPrintable(run.err));
        const QStringList written = QDir(output(QStringLiteral("sequence"))).entryList(QDir::Files, QDir::Name);
        QCOMPARE(written,
            QStringList(
                {QStringLiteral("ball_000.exr"), QStringLiteral("ball_001.exr"), QStringLiteral("ball_002.exr")}));
        for (const char *progress : {"frame 1/3 (t = 0.2 s)", "frame 2/3 (t = 0.3 s)", "frame 3/3 (t = 0.4 s)"})
            QVERIFY2(run.err.contains(QLatin1String(progress)), qPrintable(run.err));
        const QString single = output(QStringLiteral("sequence-single.exr"));
        const Run alone = raytrace({QStringLiteral("--render"), scene, QStringLiteral("-o"), single,
            QStringLiteral("--size"), QStringLiteral("48x36"), QStringLiteral("--time"), QStringLiteral("0.3")});
        QVERIFY2(alone.status == 0, qPrintable(alone.err));
        const Image frame1 = readImage(output(QStringLiteral("sequence/ball_001.exr")).toStdString(), 64);
        const ImageDifference d = compareImages(frame1, readImage(single.toStdString(), 64), 0.0);
        qInfo("sequence frame 1 vs --render --time 0.3: %s", d.summary().c_str());
        QCOMPARE(d.maxAbs, 0.0);
        const Image frame0 = readImage(output(QStringLiteral("sequence/ball_000.exr")).toStdString(), 64);
        QVERIFY(compareImages(frame0, frame1, 0.1).fractionOver > 0.0);
    }

    void unwritableOutputExitsWith1()
    {
        const Run run = raytrace(
            {QStringLiteral("--render"), test::scenesDir() + QStringLiteral("/glass_ball.json"), QStringLiteral("-o"),
                QStringLiteral("/no/such/folder/out.png"), QStringLiteral("--size"), QStringLiteral("8x8")});
        QCOMPARE(run.status, 1);
        QVERIFY(run.err.contains(QStringLiteral("/no/such/folder/out.png")));
    }
};

QTEST_GUILESS_MAIN(CliTest)
#include "test_cli.moc"
