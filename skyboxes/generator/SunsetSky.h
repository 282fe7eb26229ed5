// "sunset": a warm evening over the sea.
#pragma once

#include <glm/vec3.hpp>

namespace rt::skygen {

// The sun just above the sea ahead and a little left of the default view; an
// orange-to-purple sky, bands of stratus lit from below, and a dark sea with the
// sun's glitter path.
glm::dvec3 sunsetSky(const glm::dvec3 &direction);

} // namespace rt::skygen
