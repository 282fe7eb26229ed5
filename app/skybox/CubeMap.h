// Six cube-map faces, the form both demos and both tracers use a skybox in.
#pragma once

#include "image/Image.h"

#include <array>
#include <string>

namespace rt {

// Face order of OpenGL's GL_TEXTURE_CUBE_MAP_POSITIVE_X + i: +X -X +Y -Y +Z -Z,
// file names px nx py ny pz nz. Each face is square, all of one size, stored top row
// first and used as is (no sRGB decoding).
struct CubeMap {
    std::array<Image, 6> faces;
    std::string folder; // where it was read from, for messages and --stats

    int size() const { return faces[0].width; }
};

constexpr std::array<const char *, 6> cubeMapFaceNames = {"px", "nx", "py", "ny", "pz", "nz"};

} // namespace rt
