#include "bench/BenchRunner.h"

#include "cli/FrameTiming.h"
#include "gl/RayRenderer.h"
#include "reference/ReferenceTracer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace rt {

namespace {

std::string resultText(const PointResult &result)
{
    char text[160];
    std::snprintf(text, sizeof text, "%s=%s: %.1f ms/frame, RMSE %.3g, PSNR %.1f dB, %.1f%% of pixels off",
        knobName(result.point.knob).c_str(), result.point.value.c_str(), result.msMedian, result.error.rmse,
        result.error.psnr, 100.0 * result.error.fractionOver);
    return text;
}

} // namespace

Image scaleBilinear(const Image &image, int width, int height)
{
    if (image.width == width && image.height == height)
        return image;
    Image scaled(width, height);
    // The source coordinate of a target texel centre, and its clamped neighbours.
    auto taps = [](int target, int targetSize, int sourceSize, int &low, int &high, float &weight) {
        const double s = (target + 0.5) * sourceSize / targetSize - 0.5;
        const double clamped = std::clamp(s, 0.0, static_cast<double>(sourceSize - 1));
        low = static_cast<int>(std::floor(clamped));
        high = std::min(low + 1, sourceSize - 1);
        weight = static_cast<float>(clamped - low);
    };
    for (int y = 0; y < height; ++y) {
        int y0, y1;
        float fy;
        taps(y, height, image.height, y0, y1, fy);
        for (int x = 0; x < width; ++x) {
            int x0, x1;
            float fx;
            taps(x, width, image.width, x0, x1, fx);
            const glm::vec3 top = image.at(x0, y0) * (1.0f - fx) + image.at(x1, y0) * fx;
            const glm::vec3 bottom = image.at(x0, y1) * (1.0f - fx) + image.at(x1, y1) * fx;
            scaled.set(x, y, top * (1.0f - fy) + bottom * fy);
        }
    }
    return scaled;
}

BenchRunner::BenchRunner(Backend backend, int rounds, std::size_t totalPoints, Progress progress)
    : m_context(createHeadlessContext(backend, GlProfile::Core))
    , m_rounds(std::max(rounds, 1))
    , m_totalPoints(totalPoints)
    , m_progress(std::move(progress))
{
}

BenchRunner::~BenchRunner()
{
    // GL objects are released with their context current.
    m_context->makeCurrent();
    m_renderers.clear();
}

RayRenderer &BenchRunner::rendererFor(int width, int height)
{
    std::unique_ptr<RayRenderer> &renderer = m_renderers[{width, height}];
    if (!renderer)
        renderer = std::make_unique<RayRenderer>(m_context->resolver());
    return *renderer;
}

double BenchRunner::timedFrame(Scene &working, const BenchPoint &point, Image &image)
{
    applyVariant(point.variant, working);
    if (point.tracer == Tracer::CpuReference) {
        const FrameClock::time_point start = FrameClock::now();
        image = renderReference(working, point.width, point.height);
        return millisecondsSince(start);
    }
    // The upload is left out of the time: the window uploads a scene once, then draws it
    // frame after frame. renderImage ends with a readback, so the frame is finished.
    RayRenderer &renderer = rendererFor(point.width, point.height);
    renderer.setScene(working, point.specialize);
    const FrameClock::time_point start = FrameClock::now();
    image = renderer.renderImage(point.width, point.height);
    return millisecondsSince(start);
}

void BenchRunner::warmUp(const std::string &name, const std::vector<const BenchPoint *> &points, Scene &working)
{
    for (const BenchPoint *point : points) {
        ++m_pointsStarted;
        m_progress("[" + std::to_string(m_pointsStarted) + "/" + std::to_string(m_totalPoints) + "] " + name + ": "
            + knobName(point->knob) + "=" + point->value + " ...");
        // The first draw of a program is LLVM compiling it; the CPU tracer has nothing
        // to warm up and one of its frames costs as much as dozens of GLSL ones.
        if (point->tracer == Tracer::Glsl) {
            Image warmUpImage;
            timedFrame(working, *point, warmUpImage);
        }
    }
}

std::vector<std::vector<double>> BenchRunner::timeRounds(
    const std::string &name, const std::vector<const BenchPoint *> &points, Scene &working, std::vector<Image> &images)
{
    std::vector<std::vector<double>> times(points.size());
    for (int round = 0; round < m_rounds; ++round) {
        m_progress(name + ": round " + std::to_string(round + 1) + "/" + std::to_string(m_rounds) + " over "
            + std::to_string(points.size()) + " variants");
        for (std::size_t i = 0; i < points.size(); ++i)
            times[i].push_back(timedFrame(working, *points[i], images[i]));
    }
    return times;
}

SceneResult BenchRunner::run(
    const std::string &name, const std::string &path, const Scene &scene, const BenchPlan &plan)
{
    SceneResult result;
    result.name = name;
    result.path = path;
    result.width = plan.width;
    result.height = plan.height;
    result.rounds = m_rounds;
    result.sceneSettings = sceneVariant(scene);
    result.converged = plan.converged;
    result.skipped = plan.skipped;
    result.areaLights = areaLightIndices(scene);
    result.glRenderer = rendererFor(plan.width, plan.height).glRenderer();
    for (const SkippedKnob &skipped : plan.skipped)
        m_progress(name + ": " + knobName(skipped.knob) + " skipped: " + skipped.reason);

    Scene working = scene;
    m_progress(name + ": converged CPU reference at " + std::to_string(plan.width) + "x" + std::to_string(plan.height)
        + " (" + describeSettings(plan.converged, result.areaLights) + ") ...");
    applyVariant(plan.converged, working);
    const FrameClock::time_point start = FrameClock::now();
    const Image reference = renderReference(working, plan.width, plan.height);
    result.referenceMs = millisecondsSince(start);
    char took[64];
    std::snprintf(took, sizeof took, "      took %.1f s", result.referenceMs / 1000.0);
    m_progress(took);

    std::vector<const BenchPoint *> points;
    for (const KnobSweep &sweep : plan.sweeps) {
        for (const BenchPoint &point : sweep.points)
            points.push_back(&point);
    }
    warmUp(name, points, working);
    std::vector<Image> images(points.size());
    const std::vector<std::vector<double>> times = timeRounds(name, points, working, images);

    std::optional<std::size_t> glslAtSceneSettings, cpuAtSceneSettings;
    for (std::size_t i = 0; i < points.size(); ++i) {
        PointResult point;
        point.point = *points[i];
        point.msMedian = median(times[i]);
        point.error = compareImages(scaleBilinear(images[i], result.width, result.height), reference, visibleThreshold);
        m_progress("      " + resultText(point));
        result.points.push_back(std::move(point));
        if (points[i]->knob == Knob::Precision)
            (points[i]->tracer == Tracer::Glsl ? glslAtSceneSettings : cpuAtSceneSettings) = i;
    }
    if (glslAtSceneSettings && cpuAtSceneSettings)
        result.floatVsDouble
            = compareImages(images[*glslAtSceneSettings], images[*cpuAtSceneSettings], visibleThreshold);
    return result;
}

} // namespace rt
