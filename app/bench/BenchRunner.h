// Runs a BenchPlan: times every variant and measures its error against the converged
// reference, following docs/headless-gl.md ("Speed of llvmpipe"): each variant is
// warmed up first (LLVM compiles a program at its first draw), then every variant of the
// scene, all knobs together, is timed round-robin, one frame each per round, so that a
// slow-down of the machine (the second core throttles after about a minute) falls on all
// of them alike and the Pareto front compares times taken under the same conditions.
// Each variant gets the median of its rounds.
#pragma once

#include "bench/BenchPlan.h"
#include "context/HeadlessContext.h"
#include "image/ImageCompare.h"
#include "scene/Scene.h"

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rt {

class RayRenderer;

struct PointResult {
    BenchPoint point;
    double msMedian = 0.0; // per frame: draw to the end of the readback, or one CPU render
    ImageDifference error; // against the converged reference, at the bench size
    bool pareto = false; // set by markParetoFront (BenchReport.h)
};

struct SceneResult {
    std::string name; // the scene file's base name
    std::string path;
    std::string glRenderer; // GL_RENDERER of the context the GLSL variants ran in
    int width = 0, height = 0;
    int rounds = 0;
    Variant sceneSettings;
    Variant converged;
    std::vector<std::size_t> areaLights; // indices of the lights with radius > 0
    double referenceMs = 0.0; // the one converged CPU render
    std::vector<PointResult> points;
    std::vector<SkippedKnob> skipped;
    // The GLSL image against the CPU one at the scene's own settings: the error of
    // float precision alone (set when the precision knob ran).
    std::optional<ImageDifference> floatVsDouble;
};

// The share of a channel that counts a pixel as visibly off: one 8-bit level.
constexpr double visibleThreshold = 1.0 / 255.0;

// Bilinear scaling (texel centres, clamped at the edges) to width x height: how the
// window shows a frame rendered below its size, so a reduced resolution is judged by
// what the user sees.
Image scaleBilinear(const Image &image, int width, int height);

class BenchRunner {
public:
    using Progress = std::function<void(const std::string &line)>;

    // Creates the headless GL context (throws GlContextError). totalPoints numbers the
    // progress lines ("[3/27] ...") across every scene of the run.
    BenchRunner(Backend backend, int rounds, std::size_t totalPoints, Progress progress);
    ~BenchRunner();
    BenchRunner(const BenchRunner &) = delete;
    BenchRunner &operator=(const BenchRunner &) = delete;

    SceneResult run(const std::string &name, const std::string &path, const Scene &scene, const BenchPlan &plan);

private:
    RayRenderer &rendererFor(int width, int height);
    // Renders one frame of point into image and returns its time in ms.
    double timedFrame(Scene &working, const BenchPoint &point, Image &image);
    void warmUp(const std::string &name, const std::vector<const BenchPoint *> &points, Scene &working);
    // Frame times per point, one per round; images gets each point's last image.
    std::vector<std::vector<double>> timeRounds(const std::string &name, const std::vector<const BenchPoint *> &points,
        Scene &working, std::vector<Image> &images);

    std::unique_ptr<HeadlessContext> m_context;
    // One renderer per image size, so that its float target is never re-allocated
    // between timed frames; each keeps its compiled programs across variants.
    std::map<std::pair<int, int>, std::unique_ptr<RayRenderer>> m_renderers;
    int m_rounds;
    std::size_t m_totalPoints;
    std::size_t m_pointsStarted = 0;
    Progress m_progress;
};

} // namespace rt
