// raytrace --explain X,Y and --ray-tree X,Y (docs/cli.md): one pixel's ray tree, traced by
// the CPU reference's own queue loop (reference/RayTreeRecorder), printed or drawn.
#pragma once

#include "cli/CommandLine.h"
#include "image/Image.h"
#include "scene/Scene.h"

namespace rt {

// Prints the tree of options.explainPixel: the table, or JSON with --json. Exit status:
// 0, 2 for a scene or camera refused, 1 for any other failure.
int runExplain(const CliOptions &options);

// image with the tree of options.rayTreePixel drawn over it, traced in `placed` (the scene
// at its time, as the image was) at the image's size; image itself without --ray-tree.
Image withRayTree(const CliOptions &options, const Scene &placed, Image image);

} // namespace rt
