// A ray tree as text for `raytrace --explain` (docs/cli.md): a readable table, one row per
// ray in the order the queue met them, or a JSON document with one object per ray. Both
// end with the sum of the contributions, which is the pixel's value.
#pragma once

#include "reference/RayTree.h"
#include "scene/Scene.h"

#include <QJsonObject>

#include <string>

namespace rt {

// The table; scene names the objects and materials, and its render settings head the table.
std::string rayTreeTable(const reference::RayTree &tree, const Scene &scene);

// {"pixel": [x, y], "size": [w, h], "samples_per_pixel", "max_depth", "queue_size",
//  "min_power", "rays": [one object per ray], "sum": [r, g, b], "value": [r, g, b]}.
QJsonObject rayTreeJson(const reference::RayTree &tree, const Scene &scene);

} // namespace rt
