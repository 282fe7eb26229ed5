#include "bench/BenchCommand.h"

#include "bench/BenchPlan.h"
#include "bench/BenchPlot.h"
#include "bench/BenchReport.h"
#include "bench/BenchRunner.h"
#include "bench/MeshBench.h"
#include "bench/MeshLoadBench.h"
#include "bench/PovRayRun.h"
#include "bench/ScalingScene.h"
#include "bench/ScalingSweep.h"
#include "image/ImageFile.h"
#include "platform/SystemFacts.h"
#include "scene/BuiltinScene.h"
#include "scene/SceneLoader.h"

#include <QDir>
#include <QFileInfo>
#include <QGuiApplication>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <thread>

namespace rt {

namespace {

int fail(int status, const std::string &message)
{
    std::cerr << "raytrace: " << message << std::endl;
    return status;
}

std::string knobList()
{
    std::string list;
    for (const Knob knob : allKnobs())
        list += (list.empty() ? "" : ", ") + knobName(knob);
    return list;
}

// QPainter's text needs a QGuiApplication. The bench shows no window, so it takes the
// offscreen platform unless the user chose one.
std::unique_ptr<QGuiApplication> ensureGuiApplication()
{
    if (QCoreApplication::instance()) {
        if (!qobject_cast<QGuiApplication *>(QCoreApplication::instance()))
            throw std::runtime_error("the bench plot needs a QGuiApplication, and a non-GUI application exists");
        return nullptr;
    }
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    static int argc = 1;
    static char name[] = "raytrace";
    static char *argv[] = {name, nullptr};
    return std::make_unique<QGuiApplication>(argc, argv);
}

// "AMD EPYC, 2 cores, llvmpipe (...); load average 1.9 at the start, 2.1 at the end".
std::string machineText(const std::string &glRenderer, const std::string &loadAtStart)
{
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    return platform::cpuModel() + ", " + std::to_string(cores) + " cores, " + glRenderer + "; load average "
        + loadAtStart + " at the start, " + platform::loadAverage() + " at the end";
}

QJsonObject showcaseDocument()
{
    return QJsonDocument::fromJson(builtinSceneJson()).object();
}

// The povray program where options ask for it and it is installed; empty otherwise (the
// tracer is then timed alone, and the user is told why).
std::string povRayIfAsked(const CliOptions &options)
{
    if (!options.povRay)
        return {};
    std::string povRay = findPovRay();
    if (povRay.empty())
        std::cerr << "raytrace: povray is not installed (Debian package povray): timing the tracer alone" << std::endl;
    return povRay;
}

// The command line's side of the interleaved timing both generated-scene benches share.
InterleavedSettings interleavedSettings(const CliOptions &options)
{
    InterleavedSettings timing;
    timing.width = options.width;
    timing.height = options.height;
    timing.rounds = options.benchRounds;
    timing.povRay = povRayIfAsked(options);
    return timing;
}

// What the generated-scene benches share around their work: the output folder made, and
// one message for a missing GL context, a generated scene the loader refused, or any
// other error. bench writes into the folder and returns the exit status.
int runGeneratedSceneBench(const CliOptions &options, const std::function<int(const QString &outDir)> &bench)
{
    try {
        const QString outDir = QString::fromStdString(options.benchOutDir);
        if (!QDir().mkpath(outDir))
            return fail(1, "cannot create the folder " + options.benchOutDir);
        return bench(outDir);
    } catch (const GlContextError &e) {
        return fail(1, std::string("no GL context: ") + e.what());
    } catch (const SceneError &e) {
        return fail(1, std::string("the generated scene was refused: ") + e.what());
    } catch (const std::exception &e) {
        return fail(1, e.what());
    }
}

void printProgress(const std::string &line)
{
    std::cerr << line << std::endl;
}

int runScalingBench(const CliOptions &options)
{
    return runGeneratedSceneBench(options, [&](const QString &outDir) {
        const std::unique_ptr<QGuiApplication> application = ensureGuiApplication(); // the plot's QPainter
        ScalingOptions scaling;
        scaling.counts = options.scalingCounts;
        scaling.timing = interleavedSettings(options);
        scaling.backend = options.backend;
        scaling.outDir = options.benchOutDir;
        const std::string loadAtStart = platform::loadAverage();
        const ScalingResult result = runScalingSweep(showcaseDocument(), sampleSceneDir(), scaling, printProgress);
        const std::string machine = machineText(result.glRenderer, loadAtStart);
        const std::string base = QDir(outDir).filePath(QStringLiteral("scaling")).toStdString();
        writeTextFile(base + ".csv", scalingCsv(result));
        const std::string markdown = scalingMarkdown(result, machine);
        writeTextFile(base + ".md", markdown);
        writeImage(base + ".png", imageFromQImage(plotScaling(result, machine)));
        std::cout << markdown << "raytrace: wrote " << base << ".csv, .md and .png" << std::endl;
        return 0;
    });
}

int runMeshLoadBenchCommand(const CliOptions &options)
{
    return runGeneratedSceneBench(options, [&](const QString &outDir) {
        MeshBenchOptions mesh;
        mesh.triangles = options.meshTriangles;
        mesh.timing.width = options.width;
        mesh.timing.height = options.height;
        mesh.backend = options.backend;
        mesh.outDir = options.benchOutDir;
        const std::string loadAtStart = platform::loadAverage();
        const MeshLoadResult result = runMeshLoadBench(showcaseDocument(), sampleSceneDir(), mesh, printProgress);
        const std::string machine = machineText(result.glRenderer, loadAtStart);
        const std::string base = QDir(outDir).filePath(QStringLiteral("mesh-load")).toStdString();
        writeTextFile(base + ".csv", meshLoadCsv(result));
        const std::string markdown = meshLoadMarkdown(result, machine);
        writeTextFile(base + ".md", markdown);
        std::cout << markdown << "raytrace: wrote " << base << ".csv and .md" << std::endl;
        return 0;
    });
}

int runMeshBenchCommand(const CliOptions &options)
{
    if (options.benchMeshLoad)
        return runMeshLoadBenchCommand(options);
    return runGeneratedSceneBench(options, [&](const QString &outDir) {
        MeshBenchOptions mesh;
        mesh.triangles = options.meshTriangles;
        mesh.timing = interleavedSettings(options);
        mesh.backend = options.backend;
        mesh.outDir = options.benchOutDir;
        const std::string loadAtStart = platform::loadAverage();
        const MeshBenchResult result = runMeshBench(showcaseDocument(), sampleSceneDir(), mesh, printProgress);
        const std::string machine = machineText(result.glRenderer, loadAtStart);
        const std::string base = QDir(outDir).filePath(QStringLiteral("mesh")).toStdString();
        writeTextFile(base + ".csv", meshBenchCsv(result));
        const std::string markdown = meshBenchMarkdown(result, machine);
        writeTextFile(base + ".md", markdown);
        std::cout << markdown << "raytrace: wrote " << base << ".csv and .md" << std::endl;
        return 0;
    });
}

} // namespace

int writeBallField(const CliOptions &options)
{
    try {
        GeneratedScene field = ballField(showcaseDocument(), options.ballFieldBalls);
        // The showcase's texture is named from the sample scenes' folder: name it from OUT's.
        rebaseTexturePaths(field, sampleSceneDir(),
            QFileInfo(QString::fromStdString(options.outputPath)).absolutePath().toStdString());
        writeTextFile(options.outputPath, field.json().toStdString());
        std::cout << "raytrace: wrote " << options.outputPath << " (" << options.ballFieldBalls + 3 << " balls)"
                  << std::endl;
        return 0;
    } catch (const std::exception &e) {
        return fail(1, e.what());
    }
}

int runBench(const CliOptions &options)
{
    if (options.benchScaling)
        return runScalingBench(options);
    if (options.benchMesh)
        return runMeshBenchCommand(options);

    std::vector<Knob> knobs;
    for (const std::string &name : options.benchKnobs) {
        const auto knob = parseKnob(name);
        if (!knob)
            return fail(2, "--knobs: unknown knob \"" + name + "\" (known: " + knobList() + ")");
        knobs.push_back(*knob);
    }
    if (knobs.empty())
        knobs = allKnobs();

    std::vector<Scene> scenes;
    try {
        for (const std::string &path : options.benchScenes)
            scenes.push_back(loadSceneFile(path));
    } catch (const SceneError &e) {
        return fail(2, e.what());
    }

    try {
        const std::unique_ptr<QGuiApplication> application = ensureGuiApplication();
        const QString outDir = QString::fromStdString(options.benchOutDir);
        if (!QDir().mkpath(outDir))
            return fail(1, "cannot create the folder " + options.benchOutDir);

        std::vector<BenchPlan> plans;
        std::size_t totalPoints = 0;
        for (const Scene &scene : scenes) {
            plans.push_back(planBench(scene, knobs, options.width, options.height));
            totalPoints += plans.back().pointCount();
        }
        const std::string loadAtStart = platform::loadAverage();
        BenchRunner runner(options.backend, options.benchRounds, totalPoints,
            [](const std::string &line) { std::cerr << line << std::endl; });
        std::vector<SceneResult> results;
        for (std::size_t i = 0; i < scenes.size(); ++i) {
            const std::string &path = options.benchScenes[i];
            const std::string name = QFileInfo(QString::fromStdString(path)).completeBaseName().toStdString();
            results.push_back(runner.run(name, path, scenes[i], plans[i]));
            markParetoFront(results.back().points);
        }

        const std::string machine
            = machineText(results.empty() ? std::string("no GL") : results.front().glRenderer, loadAtStart);
        const std::string base = QDir(outDir).filePath(QStringLiteral("bench")).toStdString();
        writeTextFile(base + ".csv", benchCsv(results));
        writeTextFile(base + ".md", benchMarkdown(results, machine));
        writeImage(base + ".png", imageFromQImage(plotBench(results, machine)));
        for (const SceneResult &result : results) {
            if (const auto speedup = specializationSpeedup(result)) {
                std::fprintf(stdout, "%s: specialised shader %.1f ms, full %.1f ms per frame: %.2fx\n",
                    result.name.c_str(), speedup->specializedMs, speedup->fullMs, speedup->ratio());
            }
        }
        std::cout << "raytrace: wrote " << base << ".csv, .md and .png" << std::endl;
        return 0;
    } catch (const GlContextError &e) {
        return fail(1, std::string("no GL context: ") + e.what());
    } catch (const std::exception &e) {
        return fail(1, e.what());
    }
}

} // namespace rt
