// "orientation": a test pattern that shows at a glance which face is which and which
// way is up, for checking a cube-map lookup by eye.
#pragma once

#include <glm/vec3.hpp>

namespace rt::skygen {

// Each face a base colour (+X red, -X cyan, +Y pale green "sky", -Y dark magenta
// "ground", +Z blue, -Z yellow) with its name in white block letters. The labels
// read correctly (not mirrored) from the cube's centre: on the four side faces with
// +Y up; on +Y as seen tilting the head up from facing -Z (+Z at the top), on -Y
// tilting it down (-Z at the top). The side faces brighten toward +Y and carry an
// arrow pointing to +Y. Dark grid lines every 15 degrees of azimuth and elevation,
// the horizon twice as thick, run continuously across the faces.
glm::dvec3 orientationPattern(const glm::dvec3 &direction);

} // namespace rt::skygen
