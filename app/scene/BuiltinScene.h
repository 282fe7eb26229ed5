// The scene built into the program (scenes/default.json, compiled in as a resource),
// shown when raytrace is started without a scene.
#pragma once

#include "scene/Scene.h"

namespace rt {

// Throws SceneError only if the built-in file itself is broken (a test guards that).
Scene loadBuiltinScene();

// The folder of sample scenes: $RAYTRACE_SCENE_DIR if set, else scenes/ in the data
// directory (installed share/raytrace, or the source tree: program/DataDirectory.h).
std::string sampleSceneDir();

// The scene named on the command line, or the built-in one for an empty path.
// Throws SceneError.
Scene loadSceneOrBuiltin(const std::string &path);

} // namespace rt
