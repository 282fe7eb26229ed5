// The window's number keys on a scene whose spheres list key_materials (scene format):
// key k gives each such sphere the k-th material of its list, as bounce_demo's keys
// 1-5 choose the ball's material. Pure: the window shows the scene this returns.
#pragma once

#include "scene/Scene.h"

namespace rt {

// Whether some sphere of the scene lists key materials.
bool hasKeyMaterials(const Scene &scene);

// Gives every sphere that lists at least `choice` (1-based) key materials that one;
// the others stay as they are. Returns whether any sphere's material changed.
bool chooseKeyMaterial(Scene &scene, int choice);

} // namespace rt
