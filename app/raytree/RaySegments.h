// A ray tree as the 3D segments drawn for it, in world coordinates: each traced ray from
// its origin to where it ended (its hit, its blocker, its light's sample point), a ray that
// left for the sky a fixed length along its direction. Dropped rays were never traced and
// have none. Made once per tree, so that the drawing stays where it is in the world while
// the camera moves.
#pragma once

#include "reference/RayTree.h"

#include <glm/vec3.hpp>

#include <vector>

namespace rt {

struct RaySegment {
    glm::dvec3 from {0.0}, to {0.0};
    reference::RayKind kind = reference::RayKind::Primary;
    double power = 1.0; // the ray's power: the drawing's opacity follows it
    bool toSky = false; // ends in an arrow: the ray goes on for ever
    bool blocked = false; // a shadow ray that ends at its blocker (drawn with a cross)
    int ray = 0; // the row of the tree it draws
};

// skyLength: how long a sky ray is drawn, in world units.
std::vector<RaySegment> raySegments(const reference::RayTree &tree, double skyLength);

// A sky length that reads well for a camera: a third of its distance to the target.
double skyLengthFor(const Camera &camera);

} // namespace rt
