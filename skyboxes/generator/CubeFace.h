// Which way each texel of a cube-map face looks: the one place the generator applies
// the scene format's cube-map rule.
#pragma once

#include <glm/vec3.hpp>

namespace rt::skygen {

// Faces in OpenGL's order GL_TEXTURE_CUBE_MAP_POSITIVE_X + i: +X -X +Y -Y +Z -Z
// (the file names px nx py ny pz nz of rt::cubeMapFaceNames).
constexpr int cubeFaceCount = 6;

// The unit direction that OpenGL's cube-map lookup sends to face `face` at
// coordinates (s, t), t = 0 the image's top row.
glm::dvec3 cubeFaceDirection(int face, double s, double t);

// The direction through the centre of texel (x, y), y = 0 the top row, of a face
// `size` texels a side.
glm::dvec3 texelDirection(int face, int x, int y, int size);

} // namespace rt::skygen
