// The colour a ray that leaves the scene takes from the cube map (OpenGL 4.6 §8.13).
//
// docs/scene-format.md, "Skybox", and docs/tracing-conventions.md, "Skybox": the
// major axis of the direction picks the face (ties to X, then Y, then Z), table 8.19 gives
// (sc, tc, ma), s = (sc/|ma| + 1)/2, t = (tc/|ma| + 1)/2 with t = 0 the image's top row;
// bilinear within the face, clamped to its edge, no filtering across faces.
#pragma once

#include "skybox/CubeMap.h"

#include <glm/vec3.hpp>

#include <optional>

namespace rt::reference {

// Where a direction lands on the cube map: the face (index into CubeMap::faces, in the
// order +X -X +Y -Y +Z -Z) and the face coordinates s, t in [0, 1].
struct CubeMapCoords {
    int face = 0;
    double s = 0.5;
    double t = 0.5;
};

// Table 8.19 for a non-zero direction.
CubeMapCoords cubeMapCoords(const glm::dvec3 &direction);

// The filtered colour along a non-zero direction.
glm::dvec3 skyboxLookup(const CubeMap &cubeMap, const glm::dvec3 &direction);

// As skyboxLookup, black where the scene has no skybox (the contract's null).
glm::dvec3 skyboxLookup(const std::optional<CubeMap> &cubeMap, const glm::dvec3 &direction);

} // namespace rt::reference
