// Texture mapping and lookup (docs/tracing-conventions.md, "Textures").
//
// A plane maps (u, v) over its width and height; a sphere by longitude and latitude.
// u runs left to right over the image, v bottom to top (v = 1 the image's top row);
// bilinear with texel centres at ((x + 0.5)/W, (y + 0.5)/H), repeat on both axes, no mipmaps.
#pragma once

#include "image/Image.h"

#include <glm/vec3.hpp>

namespace rt::reference {

struct TextureCoords {
    double u = 0.0;
    double v = 0.0;
};

// Longitude/latitude of a unit outward sphere normal n: u = 0.5 + atan2(n.x, n.z) / 2 pi
// (u = 0.5 facing +Z), v = 0.5 + asin(n.y) / pi (v = 1 at the north pole, +Y).
TextureCoords sphereTextureCoords(const glm::dvec3 &n);

// The filtered texture colour at (u, v).
glm::dvec3 textureLookup(const Image &texture, TextureCoords uv);

} // namespace rt::reference
