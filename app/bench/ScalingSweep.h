// raytrace --bench --scaling: the cost of a frame against the number of spheres.
//
// For each N a scene is generated (ScalingScene.h) and loaded through the scene loader;
// the tracer's first frame (program compilation, scene upload and LLVM's compilation at
// the first draw) is timed once, then `rounds` warm frames, each followed by one
// POV-Ray render of the same scene exported to SDL (PovRayExport.h), so that both
// columns are measured under the same load of the machine (docs/headless-gl.md: the
// second core throttles after a minute; interleave what you compare). Where the loader
// refuses a scene (more spheres than rt::limits allows) the row says "refused" with its
// message and POV-Ray is still timed.
#pragma once

#include <QJsonObject>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bench/InterleavedTiming.h"
#include "context/HeadlessContext.h"

namespace rt {

struct ScalingOptions {
    std::vector<int> counts {8, 64, 256, 1024, 4096, 16384};
    InterleavedSettings timing; // 640x480, 5 rounds, POV-Ray on 2 threads where named
    std::uint32_t seed = 12;
    Backend backend = Backend::FirstAvailable;
    // outDir/images/ gets each N's last frame (scaling-N-raytrace.png), its .pov file with
    // the images it reads, and POV-Ray's render of it (scaling-N-povray.png).
    std::string outDir;
};

struct ScalingRow {
    int spheres = 0;
    std::optional<std::string> refusal; // the loader's message where it refused the scene
    double msFirstFrame = 0.0; // setScene and the first frame
    double msMedian = 0.0; // median of the warm frames
    std::optional<double> povRayMs; // median trace time
    std::string povRayError; // where POV-Ray was asked for and failed
};

struct ScalingResult {
    std::string glRenderer;
    std::string povRay; // the program, empty where it was not timed
    ScalingOptions options;
    std::vector<ScalingRow> rows;
};

using ScalingProgress = std::function<void(const std::string &line)>;

// showcase is the showcase's scene file (the built-in scene). Throws GlContextError,
// GlError, std::runtime_error.
ScalingResult runScalingSweep(const QJsonObject &showcase, const std::string &sceneDir, const ScalingOptions &options,
    const ScalingProgress &progress);

// spheres,raytrace_first_ms,raytrace_ms,povray_ms,ratio,note: empty cells where a
// column was not measured, note the refusal or POV-Ray's error.
std::string scalingCsv(const ScalingResult &result);

// The sweep's table (N across, raytrace and POV-Ray and their ratio down, the first
// frame below), the settings and the machine.
std::string scalingMarkdown(const ScalingResult &result, const std::string &machine);

} // namespace rt
