// What `raytrace --bench` measures: the accuracy knobs of a scene, each swept on its own
// from the scene's settings, as a list of variants to time and compare (pure: no GL).
//
// Every error is taken against a converged reference: the CPU tracer at generous
// settings (convergedSettings below). A variant is the scene's render settings and
// light samples with one knob changed, so it is applied to one working copy of the
// scene instead of copying the scene (its skybox alone is 18 MB) per variant.
#pragma once

#include "scene/Scene.h"

#include <optional>
#include <string>
#include <vector>

namespace rt {

enum class Knob {
    MaxDepth, // render.max_depth
    QueueSize, // render.queue_size
    MinPower, // render.min_power
    SamplesPerPixel, // render.samples_per_pixel
    LightSamples, // samples of every area light (radius > 0)
    Resolution, // a fraction of the bench size, scaled up to it as the window shows it
    Precision, // float (the GLSL tracer) vs double (the CPU reference) at the scene's settings
    Shader, // the specialised shader vs the one with every effect compiled in (same image)
};

// The CSV name of a knob ("max_depth", ...), and back; parseKnob is empty for an unknown name.
std::string knobName(Knob knob);
std::optional<Knob> parseKnob(const std::string &name);
std::vector<Knob> allKnobs();

enum class Tracer { Glsl, CpuReference };

// The settings one variant renders with: applied to a copy of the scene by applyVariant.
struct Variant {
    RenderSettings render;
    std::vector<int> lightSamples; // one per light of the scene, in its order
};

Variant sceneVariant(const Scene &scene);
void applyVariant(const Variant &variant, Scene &scene);

// The lights with radius > 0, whose samples the light_samples knob sets.
std::vector<std::size_t> areaLightIndices(const Scene &scene);

// "max_depth 8, queue_size 16, min_power 0.001, samples_per_pixel 1[, shadow rays per
// area light 16]" for progress lines and the report.
std::string describeSettings(const Variant &variant, const std::vector<std::size_t> &areaLights);

// The converged reference: max_depth 16, queue_size 64, min_power 1e-5 (the tops of
// their sweeps, past which nothing changes), samples_per_pixel 32 and 64 samples per area
// light (twice the tops of their sweeps), or the scene's own where it asks for more.
// Spelt out in docs/accuracy-costs.md.
Variant convergedVariant(const Scene &scene);

struct BenchPoint {
    Knob knob = Knob::MaxDepth;
    std::string value; // as the CSV writes it: "4", "0.001", "160x120", "float", "full"
    bool isSceneSetting = false; // the scene's own value of this knob
    Variant variant;
    int width = 0, height = 0; // the render size; errors are taken at the bench size
    Tracer tracer = Tracer::Glsl;
    bool specialize = true;
};

// The variants of one knob, cheapest first: they are timed interleaved.
struct KnobSweep {
    Knob knob = Knob::MaxDepth;
    std::vector<BenchPoint> points;
};

// A knob that cannot change this scene's picture, and why.
struct SkippedKnob {
    Knob knob = Knob::MaxDepth;
    std::string reason;
};

struct BenchPlan {
    int width = 0, height = 0;
    Variant converged;
    std::vector<KnobSweep> sweeps;
    std::vector<SkippedKnob> skipped;

    std::size_t pointCount() const;
};

// The sweeps of the given knobs (in allKnobs() order) for scene at width x height.
BenchPlan planBench(const Scene &scene, const std::vector<Knob> &knobs, int width, int height);

} // namespace rt
