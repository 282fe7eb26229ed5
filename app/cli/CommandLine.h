// The command-line contract (docs/cli.md), parsed into options.
#pragma once

#include "cli/PixelArgument.h"
#include "context/HeadlessContext.h"
#include "scene/Effects.h"
#include "scene/FrameView.h"

#include <QStringList>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rt {

// Bad arguments: exit status 2 with this one-line message.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct CliOptions {
    enum class Mode { Window, Render, Reference, Explain, Bench, BallField, Help, Version };
    Mode mode = Mode::Window;
    std::string scenePath; // empty: the built-in scene
    std::string outputPath;
    int width = 0, height = 0;
    Backend backend = Backend::FirstAvailable; // --backend; without it egl, then osmesa, then qt
    int frames = 1;
    bool stats = false;
    bool specialize = true; // --no-specialize compiles every effect in (the baseline)
    int threads = 0; // CPU reference: 0 = all cores
    FrameView view = FrameView::Shaded; // --view NAME (docs/views.md)
    Effects effects; // --effects-off LIST (docs/views.md, "Effect toggles")
    std::string cameraPath; // --camera FILE: a kept view's camera instead of the scene's
    // A moving scene (docs/scene-format.md, Motion) at --time T seconds; with
    // --sequence FPS DURATION the frames at T + k / FPS for every k with k / FPS <
    // DURATION, written to outputPath's frame-number pattern.
    double time = 0.0;
    double sequenceFps = 0.0; // 0: one image, no sequence
    double sequenceDuration = 0.0;
    std::string language; // --lang zh_CN|en: the window's language; empty: the locale's

    // --explain X,Y [SCENE] (--size defaults to 640x480): the pixel's ray tree as a table,
    // or as JSON with --json. --render/--reference --ray-tree X,Y: drawn over the image.
    std::optional<PickedPixel> explainPixel, rayTreePixel;
    bool json = false;

    // --bench SCENE... (app/bench); with --bench, --size defaults to 320x240.
    std::vector<std::string> benchScenes;
    std::string benchOutDir = "bench-out"; // --out DIR
    int benchRounds = 5; // --rounds N: timed frames per variant, interleaved
    std::vector<std::string> benchKnobs; // --knobs a,b: empty = every knob
    // --bench --scaling [--counts LIST] [--no-povray]: time against the number of spheres
    // (app/bench/ScalingSweep.h); with --scaling, --size defaults to 640x480.
    bool benchScaling = false;
    std::vector<int> scalingCounts {8, 64, 256, 1024, 4096, 16384};
    bool povRay = true; // --no-povray: leave POV-Ray out even where it is installed
    // --bench --mesh [--triangles N] [--no-povray]: a glass mesh of about N triangles
    // beside POV-Ray (app/bench/MeshBench.h); with --mesh, --size defaults to 640x480.
    bool benchMesh = false;
    int meshTriangles = 100000;
    // --bench --mesh --load: the mesh's load, build, upload, first frame and a reload
    // instead (app/bench/MeshLoadBench.h); --size defaults to 320x240.
    bool benchMeshLoad = false;

    // --ball-field N -o OUT.json: writes the generated sample scene (app/bench/ScalingScene.h).
    int ballFieldBalls = 0;
};

// The number of frames --sequence FPS DURATION writes: the k >= 0 with k / FPS < DURATION.
int sequenceFrameCount(double fps, double duration);

// Throws UsageError for anything the contract does not allow.
CliOptions parseCommandLine(const QStringList &arguments);

std::string usageText();

} // namespace rt
