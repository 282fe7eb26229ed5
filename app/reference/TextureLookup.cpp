#include "reference/TextureLookup.h"

#include "reference/BilinearFilter.h"

#include <glm/common.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>

namespace rt::reference {

TextureCoords sphereTextureCoords(const glm::dvec3 &n)
{
    // Clamp the latitude's sine: a normal of rounded length may have |n.y| just above 1.
    const double pi = glm::pi<double>();
    return {0.5 + std::atan2(n.x, n.z) / (2.0 * pi), 0.5 + std::asin(glm::clamp(n.y, -1.0, 1.0)) / pi};
}

glm::dvec3 textureLookup(const Image &texture, TextureCoords uv)
{
    // v counts from the bottom while the image's rows count from the top: row coordinate
    // (1 - v) H puts v = 1 on the top edge and v's texel centres at (y + 0.5)/H from below.
    return bilinearTexel(texture, uv.u * texture.width, (1.0 - uv.v) * texture.height, TexelWrap::Repeat);
}

} // namespace rt::reference
