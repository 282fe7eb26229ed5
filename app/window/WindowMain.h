// The window mode of raytrace: `raytrace [SCENE]` with a display.
#pragma once

#include "cli/CommandLine.h"

namespace rt {

// Creates the QGuiApplication, opens the RayWindow on options.scenePath (the built-in
// scene when empty) and runs until the window closes. Returns the exit status: 0, or
// 2 for a refused scene (the message on stderr, as the headless commands do), 1 when
// the window cannot get a GL context.
int runWindow(const CliOptions &options, int argc, char **argv);

} // namespace rt
