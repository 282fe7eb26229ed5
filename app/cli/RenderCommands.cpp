#include "cli/RenderCommands.h"

#include "cli/ExplainCommand.h"
#include "cli/FramePattern.h"
#include "cli/FrameTiming.h"
#include "gl/RayRenderer.h"
#include "image/ImageFile.h"
#include "motion/SceneAtTime.h"
#include "reference/ReferenceTracer.h"
#include "scene/BuiltinScene.h"
#include "scene/KeptView.h"
#include "scene/SceneLoader.h"
#include "shader/EffectMask.h"
#include "shader/ShaderSource.h"
#include "views/ViewColours.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <iostream>
#include <thread>

namespace rt {

namespace {

// The median of the timed frames; the first frame (shader compilation by LLVM, cache
// warm-up) is left out whenever there is more than one.
double medianOfWarmFrames(std::vector<double> times)
{
    if (times.size() > 1)
        times.erase(times.begin());
    return median(times);
}

QJsonArray featureList(const ShaderFeatures &features)
{
    QJsonArray list;
    for (const std::string &name : features.names())
        list.append(QString::fromStdString(name));
    return list;
}

// What --view and --effects-off add to --stats: the view's name, the effects off and, for
// the heatmap, the frame's totals.
void addViewStats(QJsonObject &stats, FrameView view, const Effects &effects, const Image &data)
{
    stats.insert(QStringLiteral("view"), QString::fromStdString(frameViewName(view)));
    QJsonArray off;
    for (const std::string &name : effectsOff(effects))
        off.append(QString::fromStdString(name));
    stats.insert(QStringLiteral("effects_off"), off);
    if (view != FrameView::Heatmap)
        return;
    const HeatmapTotals totals = heatmapTotals(data);
    stats.insert(QStringLiteral("queue_rays"), static_cast<double>(totals.queueRays));
    stats.insert(QStringLiteral("shadow_rays"), static_cast<double>(totals.shadowRays));
    stats.insert(QStringLiteral("max_rays_per_pixel"), totals.maxRaysPerPixel);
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

struct TracedFrames {
    Image image; // the last frame
    std::vector<double> milliseconds;
};

// Traces the frame `frames` times, timing each trace from start to finished image.
TracedFrames traceFrames(int frames, const std::function<Image()> &trace)
{
    TracedFrames result;
    for (int frame = 0; frame < frames; ++frame) {
        const FrameClock::time_point start = FrameClock::now();
        result.image = trace();
        result.milliseconds.push_back(millisecondsSince(start));
    }
    return result;
}

// What both commands report; each adds its own keys.
QJsonObject commonStats(const CliOptions &options, const TracedFrames &traced, const ShaderFeatures &features)
{
    return {{QStringLiteral("width"), options.width}, {QStringLiteral("height"), options.height},
        {QStringLiteral("frames"), options.frames},
        {QStringLiteral("ms_per_frame_median"), medianOfWarmFrames(traced.milliseconds)},
        {QStringLiteral("features"), featureList(features)}, {QStringLiteral("time"), options.time},
        {QStringLiteral("output"), QString::fromStdString(options.outputPath)}};
}

// Loads the scene (exit 2 on refusal), runs the command, maps failures to exit 1.
int withScene(const CliOptions &options, const std::function<void(const Scene &)> &command)
{
    Scene scene;
    try {
        scene = loadSceneOrBuiltin(options.scenePath);
        if (!options.cameraPath.empty())
            scene.camera = loadKeptViewCamera(options.cameraPath);
    } catch (const SceneError &e) {
        return fail(2, e.what());
    }
    try {
        command(scene);
        return 0;
    } catch (const GlContextError &e) {
        return fail(1, std::string("no GL context: ") + e.what());
    } catch (const std::exception &e) {
        return fail(1, e.what());
    }
}

// --sequence: frame k is the scene at options.time + k / fps, written to the pattern's
// k-th name, with one progress line per frame on stderr. traceAt(t) traces time t.
void writeSequence(const CliOptions &options, const std::function<Image(double)> &traceAt)
{
    const FramePattern pattern(options.outputPath);
    const int frames = sequenceFrameCount(options.sequenceFps, options.sequenceDuration);
    for (int frame = 0; frame < frames; ++frame) {
        const double t = options.time + frame / options.sequenceFps;
        const std::string file = pattern.fileName(frame);
        // A sequence goes to a folder of its own, made when it is missing.
        const QString folder = QFileInfo(QString::fromStdString(file)).absolutePath();
        if (!QDir().mkpath(folder))
            throw ImageError("cannot make the folder " + folder.toStdString() + " for " + file);
        writeImage(file, traceAt(t));
        std::cerr << "raytrace: frame " << frame + 1 << "/" << frames << " (t = " << t << " s) " << file << std::endl;
    }
}

} // namespace

int runRender(const CliOptions &options)
{
    return withScene(options, [&](const Scene &scene) {
        auto context = createHeadlessContext(options.backend, GlProfile::Core);
        RayRenderer renderer(context->resolver());
        renderer.setScene(motion::sceneAtTime(scene, options.time), options.specialize);
        renderer.setView(options.view);
        renderer.setEffects(options.effects);
        if (options.sequenceFps > 0.0) {
            // The program and the images are uploaded once; each frame moves the spheres.
            const std::vector<int> moving = motion::movingSpheres(scene);
            writeSequence(options, [&](double t) {
                renderer.updateSpheres(moving, motion::spheresAtTime(scene, t));
                return colourView(options.view, renderer.renderImage(options.width, options.height));
            });
            return;
        }
        // renderImage ends with a readback, so the GPU has finished when it returns.
        const TracedFrames traced
            = traceFrames(options.frames, [&] { return renderer.renderImage(options.width, options.height); });
        const Scene placed = motion::sceneAtTime(scene, options.time);
        writeImage(options.outputPath, withRayTree(options, placed, colourView(options.view, traced.image)));
        if (renderer.loopCutPixels() > 0)
            std::cerr << "raytrace: warning: " << renderer.loopCutPixels()
                      << " pixels ran out of llvmpipe's loop budget even at one sample a draw; their rays were cut"
                         " short (fewer light samples or a lower max_depth would fit it)"
                      << std::endl;
        if (!options.stats)
            return;
        QJsonObject stats = commonStats(options, traced, renderer.features());
        addViewStats(stats, options.view, options.effects, traced.image);
        stats.insert(QStringLiteral("ms_first_frame"), traced.milliseconds.front());
        stats.insert(QStringLiteral("backend"), QString::fromStdString(backendName(context->backend())));
        stats.insert(QStringLiteral("gl_renderer"), QString::fromStdString(renderer.glRenderer()));
        stats.insert(QStringLiteral("gl_version"), QString::fromStdString(renderer.glVersion()));
        stats.insert(QStringLiteral("glsl_version"), tracerGlslVersion);
        stats.insert(QStringLiteral("specialized"), options.specialize);
        stats.insert(QStringLiteral("queue_entries"), renderer.features().queueSize);
        stats.insert(QStringLiteral("samples_per_draw"), renderer.samplesPerDraw());
        stats.insert(QStringLiteral("loop_cut_pixels"), static_cast<double>(renderer.loopCutPixels()));
        printStats(stats);
    });
}

int runReference(const CliOptions &options)
{
    return withScene(options, [&](const Scene &scene) {
        const int threads = options.threads > 0 ? options.threads
                                                : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        ReferenceStats referenceStats;
        const bool plain = options.view == FrameView::Shaded && options.effects == Effects {};
        const auto trace = [&](const Scene &placed, ReferenceStats *stats) {
            return plain
                ? renderReference(placed, options.width, options.height, threads, stats)
                : renderReferenceView(placed, options.view, options.width, options.height, threads, options.effects);
        };
        if (options.sequenceFps > 0.0) {
            writeSequence(options,
                [&](double t) { return colourView(options.view, trace(motion::sceneAtTime(scene, t), nullptr)); });
            return;
        }
        const Scene placed = motion::sceneAtTime(scene, options.time);
        const TracedFrames traced = traceFrames(options.frames, [&] { return trace(placed, &referenceStats); });
        writeImage(options.outputPath, withRayTree(options, placed, colourView(options.view, traced.image)));
        if (!options.stats)
            return;
        QJsonObject stats = commonStats(options, traced, withEffects(featuresFor(scene), options.effects));
        addViewStats(stats, options.view, options.effects, traced.image);
        stats.insert(QStringLiteral("backend"), QStringLiteral("cpu-reference"));
        stats.insert(QStringLiteral("gl_renderer"), QStringLiteral("none (CPU, double precision)"));
        stats.insert(QStringLiteral("threads"), threads);
        if (plain)
            stats.insert(QStringLiteral("rays_traced"), static_cast<double>(referenceStats.raysTraced));
        printStats(stats);
    });
}

} // namespace rt
