// The sample scenes' textures, in the tracers' (u, v) convention (u left to right,
// v = 1 the image's top row).
#pragma once

#include <glm/vec3.hpp>

namespace rt::skygen {

// 8x8 squares of 0.1 and 0.9 grey (not 0 and 1, so lighting shows on both), the
// square at u, v near 0 dark.
glm::dvec3 checkerTexture(double u, double v);

// An equirectangular "planet" for a sphere's longitude/latitude mapping (u =
// longitude, u = 0.5 facing +Z; v = latitude, v = 1 the north pole): oceans and
// continents from noise on the sphere, so the map has no seam and no pole pinch,
// deserts near the equator, forest and tundra toward the poles, and polar ice caps.
glm::dvec3 planetTexture(double u, double v);

} // namespace rt::skygen
