#include "bench/MeshLoadBench.h"

#include "bench/BenchReport.h"
#include "meshgen/ObjWriter.h"
#include "platform/SystemFacts.h"
#include "scene/SceneLoader.h"

#include <QDir>
#include <QJsonArray>

#include <ctime>

#include <algorithm>
#include <chrono>
#include <optional>
#include <stdexcept>

namespace rt {

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The process's CPU time, all threads together (std::clock: standard C++).
double processCpuMilliseconds()
{
    return 1e3 * static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

// The document with its first light's colour changed: what a user editing the light saves.
GeneratedScene withLightEdited(GeneratedScene generated)
{
    QJsonArray lights = generated.document.value(QStringLiteral("lights")).toArray();
    if (lights.isEmpty())
        throw std::runtime_error("the mesh benchmark's scene has no light to edit");
    QJsonObject light = lights.first().toObject();
    light.insert(QStringLiteral("color"), QJsonArray {0.9, 0.85, 0.8});
    lights.replace(0, light);
    generated.document.insert(QStringLiteral("lights"), lights);
    return generated;
}

} // namespace

MeshLoadResult runMeshLoadBench(const QJsonObject &showcase, const std::string &sceneDir,
    const MeshBenchOptions &options, const MeshBenchProgress &progress)
{
    MeshLoadResult result;
    result.options = options;
    result.knot = meshBenchKnot(options.triangles);
    const QDir imageDir(QDir(QString::fromStdString(options.outDir)).filePath(QStringLiteral("images")));
    if (!QDir().mkpath(imageDir.path()))
        throw std::runtime_error("cannot create the folder " + imageDir.path().toStdString());
    auto imagePath
        = [&](const std::string &file) { return imageDir.filePath(QString::fromStdString(file)).toStdString(); };

    std::string name;
    GeneratedScene generated;
    {
        const GeneratedMesh mesh = torusKnot(result.knot);
        name = "mesh-" + std::to_string(mesh.faces.size());
        progress(name + ": writing " + name + ".obj (" + mesh.description + ") and " + name + ".json ...");
        writeObjFile(mesh, imagePath(name + ".obj"));
    }
    generated = meshBenchScene(showcase, name + ".obj");
    rebaseTexturePaths(generated, sceneDir, imageDir.path().toStdString());
    const std::string sceneFile = imagePath(name + ".json");
    writeTextFile(sceneFile, generated.json().toStdString());

    progress(name + ": loading, building, uploading, the first frame and a reload ...");
    auto started = Clock::now();
    double cpu = processCpuMilliseconds();
    std::optional<Scene> scene(loadSceneFile(sceneFile));
    result.loadMs = millisecondsSince(started);
    result.loadCpuMs = processCpuMilliseconds() - cpu;
    result.triangles = static_cast<int>(scene->triangles.size());
    result.sceneTriangleBytes = scene->triangles.byteSize();

    started = Clock::now();
    const std::unique_ptr<HeadlessContext> context = createHeadlessContext(options.backend, GlProfile::Core);
    std::optional<RayRenderer> renderer(std::in_place, context->resolver());
    result.contextMs = millisecondsSince(started);
    result.glRenderer = renderer->glRenderer();

    started = Clock::now();
    cpu = processCpuMilliseconds();
    renderer->setScene(*scene);
    result.setupMs = millisecondsSince(started);
    result.setupCpuMs = processCpuMilliseconds() - cpu;
    result.setup = renderer->lastSetupTimes();
    const int width = options.timing.width, height = options.timing.height;
    started = Clock::now();
    cpu = processCpuMilliseconds();
    renderer->renderImage(width, height);
    result.firstFrameMs = millisecondsSince(started);
    result.firstFrameCpuMs = processCpuMilliseconds() - cpu;
    result.warmFrameMs = 1e300;
    for (int i = 0; i < 2; ++i) {
        started = Clock::now();
        renderer->renderImage(width, height);
        result.warmFrameMs = std::min(result.warmFrameMs, millisecondsSince(started));
    }

    // The edited file reloaded as the window does: the new scene loaded while the old one
    // is still set (so the loader finds its meshes), then set in its place.
    const std::string editedFile = imagePath(name + "-light.json");
    writeTextFile(editedFile, withLightEdited(generated).json().toStdString());
    started = Clock::now();
    const Scene edited = loadSceneFile(editedFile);
    result.reloadLoadMs = millisecondsSince(started);
    started = Clock::now();
    renderer->setScene(edited);
    result.reloadSetupMs = millisecondsSince(started);
    result.reloadSetup = renderer->lastSetupTimes();
    result.hierarchyBuilds = renderer->hierarchyBuilds();
    scene.reset();
    result.peakResidentKb = platform::peakResidentKilobytes();

    progress(name + ": load " + formatted("%.0f", result.loadMs) + " ms, set " + formatted("%.0f", result.setupMs)
        + " ms, first frame " + formatted("%.0f", result.firstFrameMs) + " ms, reload "
        + formatted("%.0f", result.reloadLoadMs + result.reloadSetupMs) + " ms");
    context->makeCurrent();
    renderer.reset();
    return result;
}

std::string meshLoadCsv(const MeshLoadResult &r)
{
    const RayRenderer::SetupTimes &s = r.setup;
    std::string csv = "step,ms\n";
    const auto row
        = [&](const char *step, double ms) { csv += std::string(step) + "," + formatted("%.1f", ms) + "\n"; };
    row("load", r.loadMs);
    row("context", r.contextMs);
    row("program", s.programMs);
    row("hierarchy", s.hierarchyMs);
    row("images", s.imagesMs);
    row("pack", s.packMs);
    row("upload", s.uploadMs);
    row("first_frame", r.firstFrameMs);
    row("warm_frame", r.warmFrameMs);
    row("reload_load", r.reloadLoadMs);
    row("reload_set", r.reloadSetupMs);
    return csv;
}

std::string meshLoadMarkdown(const MeshLoadResult &r, const std::string &machine)
{
    const RayRenderer::SetupTimes &s = r.setup;
    const double loadBuildUpload = r.loadMs + s.hierarchyMs + s.packMs + s.uploadMs;
    const double fileToFrame = r.loadMs + r.contextMs + r.setupMs + r.firstFrameMs;
    std::string md = "# From the file to the first frame: a glass mesh\n\n";
    md += "`raytrace --bench --mesh --load`: the glass (2, 3) torus knot of " + std::to_string(r.triangles)
        + " triangles (" + std::to_string(r.knot.segments) + " segments x " + std::to_string(r.knot.sides)
        + " sides) on the showcase's floor, loaded from its OBJ file, then set, traced at "
        + std::to_string(r.options.timing.width) + "x" + std::to_string(r.options.timing.height)
        + " and reloaded after its light's colour was edited, in one process.\n\n";
    md += "Machine: " + machine + "\n\n";
    md += "| step | ms |\n| --- | ---: |\n";
    const auto row
        = [&](const std::string &step, double ms) { md += "| " + step + " | " + formatted("%.0f", ms) + " |\n"; };
    row("loading the scene file (the OBJ read and checked, the transform)", r.loadMs);
    row("the GL context and the renderer", r.contextMs);
    row("the program (compiled, or from the cache)", s.programMs);
    row("building the bounding hierarchy", s.hierarchyMs);
    row("textures and skybox", s.imagesMs);
    row("packing the hierarchy", s.packMs);
    row("uploading it", s.uploadMs);
    row("the first frame (draw and readback)", r.firstFrameMs);
    row("a warm frame (the better of two)", r.warmFrameMs);
    row("**loading + building + packing + uploading**", loadBuildUpload);
    row("**file to first frame**", fileToFrame);
    row("reload after a light edit: loading", r.reloadLoadMs);
    row("reload: setting the scene (hierarchy " + std::string(r.reloadSetup.hierarchyKept ? "kept" : "rebuilt")
            + ", buffers " + (r.reloadSetup.buffersKept ? "kept" : "uploaded again") + ")",
        r.reloadSetupMs);
    md += "\nCPU time of the process (all threads): loading " + formatted("%.0f", r.loadCpuMs)
        + " ms, setting the scene " + formatted("%.0f", r.setupCpuMs) + " ms, the first frame "
        + formatted("%.0f", r.firstFrameCpuMs) + " ms.\n";
    md += "\nScene triangles: " + std::to_string(r.sceneTriangleBytes) + " bytes ("
        + formatted("%.1f", double(r.sceneTriangleBytes) / std::max(1, r.triangles)) + " a triangle); hierarchy "
        + "builds: " + std::to_string(r.hierarchyBuilds) + "; peak resident memory "
        + formatted("%.0f", double(r.peakResidentKb) / 1024.0) + " MiB.\n";
    return md;
}

} // namespace rt
