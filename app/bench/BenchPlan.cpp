#include "bench/BenchPlan.h"

#include "shader/ShaderFeatures.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <sstream>

namespace rt {

namespace {

// Depth, queue and power have a limit past which nothing changes (every ray kept), so the
// reference sits at the top of their ladders. Pixel and light samples only estimate an
// integral: the reference takes twice the top of their ladders (the sample patterns are
// not nested), so that the top point's error is its own and not zero.
constexpr int convergedMaxDepth = 16;
constexpr int convergedQueueSize = 64;
constexpr double convergedMinPower = 1e-5;
constexpr int convergedSamplesPerPixel = 32;
constexpr int convergedLightSamples = 64;

// The ladders each knob climbs; the scene's own value is always added to them.
const std::vector<int> depthLadder = {0, 1, 2, 3, 4, 6, 8, 12, convergedMaxDepth};
const std::vector<int> queueLadder = {1, 2, 4, 8, 16, 32, convergedQueueSize};
const std::vector<double> minPowerLadder = {0.1, 0.03, 0.01, 1e-3, 1e-4, convergedMinPower};
const std::vector<int> samplesPerPixelLadder = {1, 2, 4, 8, convergedSamplesPerPixel / 2};
const std::vector<int> lightSamplesLadder = {1, 2, 4, 8, 16, convergedLightSamples / 2};
// Shares of the bench size per side, as the window's resolution governor would choose.
const std::vector<double> resolutionScales = {0.25, 0.5, 0.75, 1.0};

struct KnobInfo {
    Knob knob;
    const char *name;
};

const KnobInfo knobTable[] = {
    {Knob::MaxDepth, "max_depth"},
    {Knob::QueueSize, "queue_size"},
    {Knob::MinPower, "min_power"},
    {Knob::SamplesPerPixel, "samples_per_pixel"},
    {Knob::LightSamples, "light_samples"},
    {Knob::Resolution, "resolution"},
    {Knob::Precision, "precision"},
    {Knob::Shader, "shader"},
};

std::string formatNumber(double value)
{
    std::ostringstream text;
    text << value;
    return text.str();
}

bool isAreaLight(const Light &light)
{
    return light.radius > 0.0;
}

// Every area light's sample count, when they all agree; empty otherwise.
std::optional<int> uniformAreaLightSamples(const Scene &scene)
{
    std::optional<int> samples;
    for (const Light &light : scene.lights) {
        if (!isAreaLight(light))
            continue;
        if (samples && *samples != light.samples)
            return std::nullopt;
        samples = light.samples;
    }
    return samples;
}

Variant withAreaLightSamples(Variant variant, const Scene &scene, int samples)
{
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        if (isAreaLight(scene.lights[i]))
            variant.lightSamples[i] = samples;
    }
    return variant;
}

BenchPoint scenePoint(Knob knob, const std::string &value, const Variant &variant, int width, int height)
{
    BenchPoint point;
    point.knob = knob;
    point.value = value;
    point.variant = variant;
    point.width = width;
    point.height = height;
    return point;
}

// One point per value of ladder + the scene's value, in the ladder's order (ascending,
// or descending for min_power, where smaller is the more accurate).
template<typename T>
std::vector<BenchPoint> ladderPoints(Knob knob, std::vector<T> ladder, std::optional<T> sceneValue, bool descending,
    const std::function<Variant(T)> &variantFor, int width, int height)
{
    if (sceneValue)
        ladder.push_back(*sceneValue);
    std::sort(ladder.begin(), ladder.end());
    ladder.erase(std::unique(ladder.begin(), ladder.end()), ladder.end());
    if (descending)
        std::reverse(ladder.begin(), ladder.end());
    std::vector<BenchPoint> points;
    for (const T value : ladder) {
        BenchPoint point = scenePoint(knob, formatNumber(static_cast<double>(value)), variantFor(value), width, height);
        point.isSceneSetting = sceneValue && value == *sceneValue;
        points.push_back(std::move(point));
    }
    return points;
}

} // namespace

std::string knobName(Knob knob)
{
    for (const KnobInfo &info : knobTable) {
        if (info.knob == knob)
            return info.name;
    }
    return "unknown";
}

std::optional<Knob> parseKnob(const std::string &name)
{
    for (const KnobInfo &info : knobTable) {
        if (name == info.name)
            return info.knob;
    }
    return std::nullopt;
}

std::vector<Knob> allKnobs()
{
    std::vector<Knob> knobs;
    for (const KnobInfo &info : knobTable)
        knobs.push_back(info.knob);
    return knobs;
}

Variant sceneVariant(const Scene &scene)
{
    Variant variant;
    variant.render = scene.render;
    for (const Light &light : scene.lights)
        variant.lightSamples.push_back(light.samples);
    return variant;
}

void applyVariant(const Variant &variant, Scene &scene)
{
    scene.render = variant.render;
    for (std::size_t i = 0; i < scene.lights.size() && i < variant.lightSamples.size(); ++i)
        scene.lights[i].samples = variant.lightSamples[i];
}

std::vector<std::size_t> areaLightIndices(const Scene &scene)
{
    std::vector<std::size_t> indices;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        if (isAreaLight(scene.lights[i]))
            indices.push_back(i);
    }
    return indices;
}

std::string describeSettings(const Variant &variant, const std::vector<std::size_t> &areaLights)
{
    std::ostringstream text;
    text << "max_depth " << variant.render.maxDepth << ", queue_size " << variant.render.queueSize << ", min_power "
         << variant.render.minPower << ", samples_per_pixel " << variant.render.samplesPerPixel;
    for (std::size_t i = 0; i < areaLights.size(); ++i)
        text << (i ? "/" : ", shadow rays per area light ") << variant.lightSamples.at(areaLights[i]);
    return text.str();
}

Variant convergedVariant(const Scene &scene)
{
    Variant variant = sceneVariant(scene);
    variant.render.maxDepth = std::max(scene.render.maxDepth, convergedMaxDepth);
    variant.render.queueSize = convergedQueueSize;
    variant.render.minPower = std::min(scene.render.minPower, convergedMinPower);
    variant.render.samplesPerPixel = std::max(scene.render.samplesPerPixel, convergedSamplesPerPixel);
    int lightSamples = convergedLightSamples;
    for (const Light &light : scene.lights) {
        if (isAreaLight(light))
            lightSamples = std::max(lightSamples, light.samples);
    }
    return withAreaLightSamples(variant, scene, lightSamples);
}

std::size_t BenchPlan::pointCount() const
{
    std::size_t count = 0;
    for (const KnobSweep &sweep : sweeps)
        count += sweep.points.size();
    return count;
}

BenchPlan planBench(const Scene &scene, const std::vector<Knob> &knobs, int width, int height)
{
    BenchPlan plan;
    plan.width = width;
    plan.height = height;
    plan.converged = convergedVariant(scene);
    const Variant base = sceneVariant(scene);
    const ShaderFeatures features = featuresFor(scene);
    const std::set<Knob> wanted(knobs.begin(), knobs.end());

    for (const Knob knob : allKnobs()) {
        if (!wanted.count(knob))
            continue;
        KnobSweep sweep;
        sweep.knob = knob;
        switch (knob) {
        case Knob::MaxDepth:
            if (!features.transport) {
                plan.skipped.push_back({knob, "no mirror or glass: no hit ever spawns a ray"});
                continue;
            }
            sweep.points = ladderPoints<int>(
                knob, depthLadder, scene.render.maxDepth, false,
                [&](int depth) {
                    Variant v = base;
                    v.render.maxDepth = depth;
                    return v;
                },
                width, height);
            break;
        case Knob::QueueSize:
            if (!features.refraction) {
                plan.skipped.push_back({knob, "no glass: a hit spawns at most one ray, so one queue entry is enough"});
                continue;
            }
            sweep.points = ladderPoints<int>(
                knob, queueLadder, scene.render.queueSize, false,
                [&](int entries) {
                    Variant v = base;
                    v.render.queueSize = entries;
                    return v;
                },
                width, height);
            break;
        case Knob::MinPower:
            if (!features.transport) {
                plan.skipped.push_back({knob, "no mirror or glass: no hit ever spawns a ray"});
                continue;
            }
            sweep.points = ladderPoints<double>(
                knob, minPowerLadder, scene.render.minPower, true,
                [&](double power) {
                    Variant v = base;
                    v.render.minPower = power;
                    return v;
                },
                width, height);
            break;
        case Knob::SamplesPerPixel:
            sweep.points = ladderPoints<int>(
                knob, samplesPerPixelLadder, scene.render.samplesPerPixel, false,
                [&](int samples) {
                    Variant v = base;
                    v.render.samplesPerPixel = samples;
                    return v;
                },
                width, height);
            break;
        case Knob::LightSamples:
            if (!features.shadows || std::none_of(scene.lights.begin(), scene.lights.end(), isAreaLight)) {
                plan.skipped.push_back({knob, "no shadow-tested area light (radius > 0): shadows are hard or off"});
                continue;
            }
            sweep.points = ladderPoints<int>(
                knob, lightSamplesLadder, uniformAreaLightSamples(scene), false,
                [&](int samples) { return withAreaLightSamples(base, scene, samples); }, width, height);
            break;
        case Knob::Resolution:
            for (const double scale : resolutionScales) {
                const int w = std::max(1, static_cast<int>(std::lround(width * scale)));
                const int h = std::max(1, static_cast<int>(std::lround(height * scale)));
                BenchPoint point = scenePoint(knob, std::to_string(w) + "x" + std::to_string(h), base, w, h);
                point.isSceneSetting = scale == 1.0;
                sweep.points.push_back(std::move(point));
            }
            break;
        case Knob::Precision: {
            BenchPoint glsl = scenePoint(knob, "float", base, width, height);
            glsl.isSceneSetting = true;
            BenchPoint cpu = scenePoint(knob, "double", base, width, height);
            cpu.tracer = Tracer::CpuReference;
            sweep.points = {std::move(glsl), std::move(cpu)};
            break;
        }
        case Knob::Shader: {
            BenchPoint full = scenePoint(knob, "full", base, width, height);
            full.specialize = false;
            BenchPoint specialized = scenePoint(knob, "specialized", base, width, height);
            specialized.isSceneSetting = true;
            sweep.points = {std::move(full), std::move(specialized)};
            break;
        }
        }
        plan.sweeps.push_back(std::move(sweep));
    }
    return plan;
}

} // namespace rt
