// Where the programs find their bundled data: the skyboxes and the sample scenes (with
// their textures). One rule for raytrace, bounce_demo and the tests:
//   1. installed: share/raytrace beside the program's prefix (<prefix>/bin/raytrace finds
//      <prefix>/share/raytrace), so an installed tree can be moved anywhere;
//   2. the build tree: the source tree the build was configured from.
// Environment overrides for single folders stay where they are used
// (RAYTRACE_SKYBOX_DIR, RAYTRACE_SCENE_DIR).
#pragma once

#include <string>

namespace rt {

// The folder holding skyboxes/ and scenes/ (no trailing slash).
std::string dataDirectory();

} // namespace rt
