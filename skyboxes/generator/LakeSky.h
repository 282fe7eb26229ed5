// "lake": a clear summer afternoon over a mountain lake, the default backdrop of the
// sample scenes.
#pragma once

#include <glm/vec3.hpp>

namespace rt::skygen {

// Blue sky with soft fair-weather clouds, the sun high to the right of the default
// view, a ring of hazy mountains with a forested shore, and a dark, slightly rippled
// lake below the horizon mirroring all of it.
glm::dvec3 lakeSky(const glm::dvec3 &direction);

} // namespace rt::skygen
