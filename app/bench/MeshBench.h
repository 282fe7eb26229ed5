// raytrace --bench --mesh [--triangles N]: the cost of a frame of a glass triangle mesh,
// beside POV-Ray on the same scene.
//
// The mesh is the torus knot of app/meshgen (the (2, 3) knot, tube radius 0.35, stood
// upright as scenes/glass_torus_knot.json stands it) with about N triangles, in glass, on the
// showcase's floor under its skybox with its light, camera and render settings (depth 8).
// It goes end to end: the OBJ file and a scene file naming it are written to
// DIR/images/, and the scene file is loaded through the scene loader, as a user's would
// be; then it is timed as the scaling sweep times a row (InterleavedTiming.h), the tracer
// against POV-Ray (the same Scene exported as a mesh2, PovRayExport.h).
#pragma once

#include "bench/InterleavedTiming.h"
#include "bench/ScalingScene.h"
#include "context/HeadlessContext.h"
#include "meshgen/TorusKnot.h"

#include <QJsonObject>

#include <functional>
#include <string>

namespace rt {

struct MeshBenchOptions {
    int triangles = 100000; // about: the knot's are 2 · segments · sides (meshBenchKnot)
    InterleavedSettings timing; // 640x480, 5 rounds, POV-Ray on 2 threads where named
    Backend backend = Backend::FirstAvailable;
    // outDir/images/ gets the OBJ file, the scene file, the .pov with its images, the
    // tracer's last frame (mesh-N-raytrace.png) and POV-Ray's render (mesh-N-povray.png).
    std::string outDir;
};

struct MeshBenchResult {
    std::string glRenderer;
    MeshBenchOptions options;
    TorusKnotShape knot;
    int triangles = 0; // as loaded
    InterleavedTiming timing;
};

// The knot of about `triangles` triangles: sides around the tube and segments along it
// in the proportion of the tube's length to its girth (about 9 to 1, so that the
// triangles are near equilateral), sides = round(sqrt(triangles / 18)), at least 3.
TorusKnotShape meshBenchKnot(int triangles);

// The scene file: the showcase's floor document with one mesh, objFile (a path relative
// to the scene file's folder) in the showcase's glass.
GeneratedScene meshBenchScene(const QJsonObject &showcase, const std::string &objFile);

using MeshBenchProgress = std::function<void(const std::string &line)>;

// showcase is the showcase's scene file (the built-in scene), sceneDir the folder its
// texture paths are relative to. Throws SceneError (the loader refused the scene),
// GlContextError, GlError, std::runtime_error.
MeshBenchResult runMeshBench(const QJsonObject &showcase, const std::string &sceneDir, const MeshBenchOptions &options,
    const MeshBenchProgress &progress);

// triangles,segments,sides,raytrace_first_ms,raytrace_ms,povray_ms,ratio,note.
std::string meshBenchCsv(const MeshBenchResult &result);

// The row as a table, with the settings and the machine.
std::string meshBenchMarkdown(const MeshBenchResult &result, const std::string &machine);

} // namespace rt
