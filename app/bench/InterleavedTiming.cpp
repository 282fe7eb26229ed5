#include "bench/InterleavedTiming.h"

#include "bench/PovRayRun.h"
#include "cli/FrameTiming.h"

#include <vector>

namespace rt {

InterleavedTiming timeInterleaved(RayRenderer &renderer, const Scene *scene, const std::string &povFile,
    const std::string &povImage, const InterleavedSettings &settings)
{
    InterleavedTiming timing;
    if (scene) {
        const FrameClock::time_point start = FrameClock::now();
        renderer.setScene(*scene);
        renderer.renderImage(settings.width, settings.height);
        timing.msFirstFrame = millisecondsSince(start);
        // The frame after the first compiles the queue entries the first one filled
        // (docs/shader-features.md): untimed, so that no warm round is a compilation.
        renderer.renderImage(settings.width, settings.height);
    }
    std::vector<double> frames, povFrames;
    for (int round = 0; round < settings.rounds; ++round) {
        if (scene) {
            const FrameClock::time_point start = FrameClock::now();
            timing.lastFrame = renderer.renderImage(settings.width, settings.height);
            frames.push_back(millisecondsSince(start));
        }
        if (!povFile.empty() && timing.povRayError.empty()) {
            const PovRayResult result = runPovRay(
                settings.povRay, povFile, povImage, settings.width, settings.height, settings.povRayThreads);
            if (result.ok)
                povFrames.push_back(result.traceMs);
            else
                timing.povRayError = result.error;
        }
    }
    timing.msMedian = median(frames);
    if (!povFrames.empty() && timing.povRayError.empty())
        timing.povRayMs = median(povFrames);
    return timing;
}

} // namespace rt
