// The command-line contract (docs/cli.md), parsed into options.
#pragma once

#include "context/HeadlessContext.h"

#include <QStringList>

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
    enum class Mode { Window, Render, Reference, Bench, Help, Version };
    Mode mode = Mode::Window;
    std::string scenePath; // empty: the built-in scene
    std::string outputPath;
    int width = 0, height = 0;
    Backend backend = Backend::Egl;
    int frames = 1;
    bool stats = false;
    bool specialize = true; // --no-specialize compiles every effect in (the baseline)
    int threads = 0; // CPU reference: 0 = all cores
    // A moving scene (docs/scene-format.md, Motion) at --time T seconds; with
    // --sequence FPS DURATION the frames at T + k / FPS for every k with k / FPS <
    // DURATION, written to outputPath's frame-number pattern.
    double time = 0.0;
    double sequenceFps = 0.0; // 0: one image, no sequence
    double sequenceDuration = 0.0;
    std::string language; // --lang zh_CN|en: the window's language; empty: the locale's

    // --bench SCENE... (app/bench); with --bench, --size defaults to 320x240.
    std::vector<std::string> benchScenes;
    std::string benchOutDir = "bench-out"; // --out DIR
    int benchRounds = 5; // --rounds N: timed frames per variant, interleaved
    std::vector<std::string> benchKnobs; // --knobs a,b: empty = every knob
};

// The number of frames --sequence FPS DURATION writes: the k >= 0 with k / FPS < DURATION.
int sequenceFrameCount(double fps, double duration);

// Throws UsageError for anything the contract does not allow.
CliOptions parseCommandLine(const QStringList &arguments);

std::string usageText();

} // namespace rt
