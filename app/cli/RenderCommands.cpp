#include "cli/RenderCommands.h"

#include "cli/BuiltinScene.h"
#include "gl/GlFunctions.h"
#include "gl/RayRenderer.h"
#include "image/ImageFile.h"
#include "reference/ReferenceTracer.h"
#include "scene/SceneLoader.h"
#include "shader/ShaderSource.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>

namespace rt {

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The median of the timed frames; the first frame (shader compilation by LLVM, cache
// warm-up) is left out whenever there is more than one.
double medianOfWarmFrames(std::vector<double> times)
{
    if (times.size() > 1)
        times.erase(times.begin());
    std::sort(times.begin(), times.end());
    const std::size_t n = times.size();
    return n % 2 ? times[n / 2] : 0.5 * (times[n / 2 - 1] + times[n / 2]);
}

QJsonArray featureList(const ShaderFeatures &features)
{
    QJsonArray list;
    for (const std::string &name : features.names())
        list.append(QString::fromStdString(name));
    return list;
}

void printStats(const QJsonObject &stats)
{
    std::cout << QJsonDocument(stats).toJson(QJsonDocument::Compact).toStdString() << std::endl;
}

int fail(int status, const std::string &message)
{
    std::cerr << "raytrace: " << message << std::endl;
    return status;
}

} // namespace

Scene loadSceneOrBuiltin(const std::string &path)
{
    return path.empty() ? loadBuiltinScene() : loadSceneFile(path);
}

int runRender(const CliOptions &options)
{
    Scene scene;
    try {
        scene = loadSceneOrBuiltin(options.scenePath);
    } catch (const SceneError &e) {
        return fail(2, e.what());
    }
    try {
        auto context = createHeadlessContext(options.backend, GlProfile::Core45);
        RayRenderer renderer(context->resolver());
        renderer.setScene(scene, options.specialize);
        std::vector<double> times;
        Image image;
        for (int frame = 0; frame < options.frames; ++frame) {
            const Clock::time_point start = Clock::now();
            // renderImage ends with a readback, so the GPU has finished when it returns.
            image = renderer.renderImage(options.width, options.height);
            times.push_back(millisecondsSince(start));
        }
        writeImage(options.outputPath, image);
        if (options.stats) {
            QJsonObject stats {{QStringLiteral("width"), options.width}, {QStringLiteral("height"), options.height},
                {QStringLiteral("frames"), options.frames},
                {QStringLiteral("ms_per_frame_median"), medianOfWarmFrames(times)},
                {QStringLiteral("ms_first_frame"), times.front()},
                {QStringLiteral("backend"), QString::fromStdString(backendName(options.backend))},
                {QStringLiteral("gl_renderer"), QString::fromStdString(renderer.glRenderer())},
                {QStringLiteral("gl_version"), QString::fromStdString(renderer.glVersion())},
                {QStringLiteral("specialized"), options.specialize},
                {QStringLiteral("features"), featureList(renderer.features())},
                {QStringLiteral("queue_entries"), renderer.features().queueSize},
                {QStringLiteral("output"), QString::fromStdString(options.outputPath)}};
            printStats(stats);
        }
        return 0;
    } catch (const GlContextError &e) {
        return fail(1, std::string("no GL context: ") + e.what());
    } catch (const std::exception &e) {
        return fail(1, e.what());
    }
}

int runReference(const CliOptions &options)
{
    Scene scene;
    try {
        scene = loadSceneOrBuiltin(options.scenePath);
    } catch (const SceneError &e) {
        return fail(2, e.what());
    }
    try {
        const int threads = options.threads > 0 ? options.threads
                                                : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        std::vector<double> times;
        Image image;
        ReferenceStats referenceStats;
        for (int frame = 0; frame < options.frames; ++frame) {
            const Clock::time_point start = Clock::now();
            image = renderReference(scene, options.width, options.height, threads, &referenceStats);
            times.push_back(millisecondsSince(start));
        }
        writeImage(options.outputPath, image);
        if (options.stats) {
            QJsonObject stats {{QStringLiteral("width"), options.width}, {QStringLiteral("height"), options.height},
                {QStringLiteral("frames"), options.frames},
                {QStringLiteral("ms_per_frame_median"), medianOfWarmFrames(times)},
                {QStringLiteral("backend"), QStringLiteral("cpu-reference")},
                {QStringLiteral("gl_renderer"), QStringLiteral("none (CPU, double precision)")},
                {QStringLiteral("threads"), threads},
                {QStringLiteral("rays_traced"), static_cast<double>(referenceStats.raysTraced)},
                {QStringLiteral("features"), featureList(featuresFor(scene))},
                {QStringLiteral("output"), QString::fromStdString(options.outputPath)}};
            printStats(stats);
        }
        return 0;
    } catch (const std::exception &e) {
        return fail(1, e.what());
    }
}

} // namespace rt
