// The names a ray tree's rows are printed with: the kind of ray, why it was dropped, what it
// hit. The JSON keys' values and the table's words (docs/cli.md, "--explain"); the window's
// panel translates its own.
#pragma once

#include "reference/RayTree.h"
#include "scene/Scene.h"

#include <string>

namespace rt {

// "primary", "reflected", "refracted", "shadow".
std::string rayKindName(reference::RayKind kind);
// "" (not dropped), "too_deep", "below_min_power", "queue_full".
std::string rayDropName(reference::RayDrop why);
// The object-id view's object number as its kind and index among its kind: "sphere 2",
// "plane 0", "box 1", "mesh 0"; "sky" for -1.
std::string objectLabel(const Scene &scene, int object);
// The material's name in the scene file, or "material N" for an unnamed one; "" for -1.
std::string materialLabel(const Scene &scene, int material);

} // namespace rt
