// A moving scene at a time: where each sphere that carries a motion (Scene::motions)
// is t seconds after the scene's time 0, computed from scratch by the exact physics
// (motion/BallPhysics), so any time can be asked for in any order and the answer does
// not depend on the frames asked before. Pure: no GL, no clock.
//
// The GLSL renderer's callers (raytrace --render, the window), the CPU reference and
// the tests all place the scene with these functions, so they trace one scene.
#pragma once

#include "scene/Scene.h"

#include <vector>

namespace rt::motion {

// Whether some object of the scene moves.
bool hasMotion(const Scene &scene);

// The indices (into Scene::spheres) of the spheres that move, ascending: the only
// ones whose data changes from one time to another.
std::vector<int> movingSpheres(const Scene &scene);

// Every sphere of the scene at time t >= 0 seconds: the moving ones placed, the others
// as they are. Throws std::invalid_argument for a negative or non-finite t.
std::vector<Sphere> spheresAtTime(const Scene &scene, double t);

// The scene at time t: spheresAtTime in place of its spheres. Copies the scene's
// images; a caller that traces many times of one scene keeps the images uploaded and
// replaces only movingSpheres() (RayRenderer::updateSpheres).
Scene sceneAtTime(const Scene &scene, double t);

} // namespace rt::motion
