#include "bench/ScalingSweep.h"

#include "bench/BenchReport.h"
#include "bench/InterleavedTiming.h"
#include "bench/PovRayExport.h"
#include "bench/ScalingScene.h"
#include "gl/RayRenderer.h"
#include "image/ImageFile.h"
#include "scene/SceneLoader.h"

#include <QDir>

#include <cstdio>
#include <stdexcept>

namespace rt {

namespace {

std::string sceneName(int spheres)
{
    return "scaling-" + std::to_string(spheres);
}

} // namespace

ScalingResult runScalingSweep(const QJsonObject &showcase, const std::string &sceneDir, const ScalingOptions &options,
    const ScalingProgress &progress)
{
    ScalingResult result;
    result.options = options;
    result.povRay = options.timing.povRay;
    const QDir imageDir(QDir(QString::fromStdString(options.outDir)).filePath(QStringLiteral("images")));
    if (!QDir().mkpath(imageDir.path()))
        throw std::runtime_error("cannot create the folder " + imageDir.path().toStdString());
    auto imagePath
        = [&](const std::string &file) { return imageDir.filePath(QString::fromStdString(file)).toStdString(); };

    const std::unique_ptr<HeadlessContext> context = createHeadlessContext(options.backend, GlProfile::Core);
    std::optional<RayRenderer> renderer(std::in_place, context->resolver());
    result.glRenderer = renderer->glRenderer();

    for (const int count : options.counts) {
        ScalingRow row;
        row.spheres = count;
        const std::string name = sceneName(count);
        const GeneratedScene generated = scalingScene(showcase, count, options.seed);

        std::optional<Scene> scene;
        try {
            scene = parseScene(generated.json(), name + ".json", sceneDir);
        } catch (const SceneError &e) {
            row.refusal = e.what();
            progress(name + ": refused: " + e.what());
        }

        std::string povFile, povImage;
        if (!options.timing.povRay.empty()) {
            // POV-Ray has no sphere limit: it gets the scene the loader refused too.
            const Scene povScene = scene ? *scene : sceneBeyondLimits(generated, name + ".json", sceneDir);
            povFile = writePovRayScene(povRayScene(povScene, options.timing.width, options.timing.height),
                imageDir.path().toStdString(), name);
            povImage = imagePath(name + "-povray.png");
        }

        if (scene)
            progress(name + ": first frame (compile, upload, first draw), then " + std::to_string(options.timing.rounds)
                + " rounds ...");
        const InterleavedTiming timing
            = timeInterleaved(*renderer, scene ? &*scene : nullptr, povFile, povImage, options.timing);
        if (!timing.lastFrame.empty())
            writeImage(imagePath(name + "-raytrace.png"), timing.lastFrame);
        row.msFirstFrame = timing.msFirstFrame;
        row.msMedian = timing.msMedian;
        row.povRayMs = timing.povRayMs;
        row.povRayError = timing.povRayError;

        std::string line = name + ": raytrace "
            + (scene ? formatted("%.1f", row.msMedian) + " ms/frame (first " + formatted("%.0f", row.msFirstFrame)
                        + " ms)"
                     : std::string("refused"));
        if (row.povRayMs)
            line += ", POV-Ray " + formatted("%.1f", *row.povRayMs) + " ms trace time";
        if (!row.povRayError.empty())
            line += ", POV-Ray failed: " + row.povRayError;
        progress(line);
        result.rows.push_back(row);
    }
    // GL objects are released with their context current.
    context->makeCurrent();
    renderer.reset();
    return result;
}

std::string scalingCsv(const ScalingResult &result)
{
    std::string csv = "spheres,raytrace_first_ms,raytrace_ms,povray_ms,ratio,note\n";
    for (const ScalingRow &row : result.rows) {
        const bool traced = !row.refusal;
        csv += std::to_string(row.spheres) + "," + (traced ? formatted("%.1f", row.msFirstFrame) : "") + ","
            + (traced ? formatted("%.2f", row.msMedian) : "") + ","
            + (row.povRayMs ? formatted("%.2f", *row.povRayMs) : "") + ","
            + (traced && row.povRayMs ? formatted("%.3f", row.msMedian / *row.povRayMs) : "") + ","
            + csvField(row.refusal ? "refused: " + *row.refusal : row.povRayError) + "\n";
    }
    return csv;
}

std::string scalingMarkdown(const ScalingResult &result, const std::string &machine)
{
    const InterleavedSettings &o = result.options.timing;
    std::string md = "# Time per frame against the number of spheres\n\n";
    md += "`raytrace --bench --scaling`: N spheres on a jittered grid (70 % Phong, 15 % mirror, 15 % glass, seed "
        + std::to_string(result.options.seed) + ") on the showcase's floor under its skybox, one point light, depth 8, "
        + std::to_string(o.width) + "x" + std::to_string(o.height) + ", " + std::to_string(o.rounds)
        + " rounds, each a warm frame of the tracer and then a POV-Ray render of the same scene. raytrace: the "
          "median warm frame (draw to the end of the readback); first frame: loading the program, uploading the "
          "scene and the first draw (LLVM compiles the program then). POV-Ray: the median \"Trace Time\" of its "
          "statistics, "
        + std::to_string(o.povRayThreads) + " threads.\n\n";
    md += "Machine: " + machine + "\n\n";

    md += "| N spheres |";
    std::string rule = "| --- |";
    for (const ScalingRow &row : result.rows) {
        md += " " + std::to_string(row.spheres) + " |";
        rule += " ---: |";
    }
    md += "\n" + rule + "\n| raytrace |";
    for (const ScalingRow &row : result.rows)
        md += row.refusal ? " refused |" : " " + formatted("%.0f", row.msMedian) + " ms |";
    md += "\n| POV-Ray |";
    for (const ScalingRow &row : result.rows)
        md += row.povRayMs ? " " + formatted("%.0f", *row.povRayMs) + " ms |"
                           : (result.povRay.empty() ? " not run |" : " failed |");
    md += "\n| raytrace / POV-Ray |";
    for (const ScalingRow &row : result.rows)
        md += (!row.refusal && row.povRayMs) ? " " + formatted("%.2f", row.msMedian / *row.povRayMs) + " |" : " – |";
    md += "\n| raytrace first frame |";
    for (const ScalingRow &row : result.rows)
        md += row.refusal ? " – |" : " " + formatted("%.2f", row.msFirstFrame / 1000.0) + " s |";
    md += "\n\n";

    for (const ScalingRow &row : result.rows) {
        if (row.refusal)
            md += "- N = " + std::to_string(row.spheres) + ": the loader refused the scene: `" + *row.refusal + "`\n";
        if (!row.povRayError.empty())
            md += "- N = " + std::to_string(row.spheres) + ": POV-Ray failed: " + row.povRayError + "\n";
    }
    return md;
}

} // namespace rt
