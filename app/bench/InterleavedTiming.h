// The timing both POV-Ray comparisons share (the scaling sweep, ScalingSweep.h, and the
// mesh case, MeshBench.h): the tracer's first frame of a scene once (program
// compilation, scene upload and LLVM's compilation at the first draw), one untimed frame
// (where a glass scene's learned queue entries compile), then `rounds` rounds of one warm
// frame of the tracer followed by one POV-Ray render of the same scene
// exported to SDL, so that both columns are measured under the same load of the machine
// (the second core throttles after a minute; interleave what you compare).
#pragma once

#include "gl/RayRenderer.h"
#include "image/Image.h"
#include "scene/Scene.h"

#include <optional>
#include <string>

namespace rt {

struct InterleavedSettings {
    int width = 640, height = 480;
    int rounds = 5;
    std::string povRay; // the povray program; empty: POV-Ray is not timed
    int povRayThreads = 2;
};

struct InterleavedTiming {
    double msFirstFrame = 0.0; // setScene and the first frame
    double msMedian = 0.0; // median of the warm frames
    std::optional<double> povRayMs; // median trace time
    std::string povRayError; // where POV-Ray was asked for and failed
    Image lastFrame; // the tracer's last warm frame; empty where it did not trace
};

// scene: what the tracer draws, or null where the loader refused it (then POV-Ray alone is
// timed). povFile: the exported scene, or empty (POV-Ray is not timed); POV-Ray writes its
// render to povImage. Once POV-Ray has failed, the tracer's rounds go on without it.
InterleavedTiming timeInterleaved(RayRenderer &renderer, const Scene *scene, const std::string &povFile,
    const std::string &povImage, const InterleavedSettings &settings);

} // namespace rt
