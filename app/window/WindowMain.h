// The window mode of raytrace: `raytrace [SCENE]` with a display.
#pragma once

#include <string>

namespace rt {

// What the command line tells the window (docs/cli.md); main.cpp fills it, so the
// window does not depend on the command-line parser.
struct WindowOptions {
    std::string scenePath; // empty: the built-in scene
    std::string language; // --lang: "zh_CN", "en", or empty for the system locale's
    bool specialize = true; // --no-specialize: every shader effect compiled in
};

// Creates the QGuiApplication, opens the RayWindow on options.scenePath (the built-in
// scene when empty) and runs until the window closes. Returns the exit status: 0, or
// 2 for a refused scene (the message on stderr, as the headless commands do), 1 when
// the window cannot get a GL context.
int runWindow(const WindowOptions &options, int argc, char **argv);

} // namespace rt
