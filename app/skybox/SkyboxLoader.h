// Finding and reading skyboxes: the one loader both the ray tracer and bounce_demo use.
#pragma once

#include "image/ImageBudget.h"
#include "skybox/CubeMap.h"

#include <optional>
#include <string>
#include <vector>

namespace rt {

// The folder of bundled skyboxes: $RAYTRACE_SKYBOX_DIR if set, else skyboxes/ in the
// data directory (installed share/raytrace, or the source tree: program/DataDirectory.h).
std::string bundledSkyboxRoot();

// Names of the bundled skyboxes (sub-folders of bundledSkyboxRoot() holding faces), sorted.
std::vector<std::string> bundledSkyboxNames();

// The scene format's rule: `value` is a folder relative to baseDir if such a folder
// exists, else the name of a bundled skybox. Empty when neither exists.
std::optional<std::string> findSkyboxFolder(const std::string &value, const std::string &baseDir);

// Reads px nx py ny pz nz (any extension OpenImageIO reads) from folder, each face
// charged to budget (readImage). Throws ImageError naming the missing or bad face: a
// face is missing, not square, not of the others' size, or over the budget.
CubeMap loadCubeMap(const std::string &folder, ImageBudget &budget);
// The same with a budget of its own: six faces of at most maxSide pixels a side.
CubeMap loadCubeMap(const std::string &folder, int maxSide);

} // namespace rt
