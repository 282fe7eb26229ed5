// A kept view: the camera the window was looking through, with the render settings and
// the frame's size, as JSON (docs/cli.md, "Kept views"). The window writes it beside the
// scene (key C) and into its screenshots' metadata (key P); `raytrace --render --camera
// FILE` traces the scene through that camera again.
#pragma once

#include "scene/Scene.h"

#include <QByteArray>

#include <string>

namespace rt {

// The PNG text keyword a screenshot keeps its view under.
constexpr const char *keptViewKeyword = "raytrace:view";

// {"version": 1, "camera": {...}, "render": {...}, "size": [w, h], "scene": path}: the
// camera and render settings as the scene format writes them (numbers round-trip exactly).
QByteArray keptViewJson(
    const Camera &camera, const RenderSettings &render, int width, int height, const std::string &scenePath);

// The camera of a kept view: a JSON file (keptViewJson's, or any object with a scene
// format "camera"), or a PNG screenshot with keptViewKeyword text. Throws SceneError
// naming the file (and the JSON path) for anything else.
Camera loadKeptViewCamera(const std::string &path);

} // namespace rt
