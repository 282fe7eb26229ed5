#include "reference/SkyboxLookup.h"

#include "reference/BilinearFilter.h"

#include <cmath>

namespace rt::reference {

namespace {
// Face indices in GL_TEXTURE_CUBE_MAP_POSITIVE_X + i order (skybox/CubeMap.h).
enum Face { PositiveX, NegativeX, PositiveY, NegativeY, PositiveZ, NegativeZ };
} // namespace

CubeMapCoords cubeMapCoords(const glm::dvec3 &d)
{
    // Major axis selection, ties to the earlier axis of the table (X, then Y, then Z).
    const double ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
    int face = 0;
    double sc = 0.0, tc = 0.0, ma = 0.0;
    if (ax >= ay && ax >= az) {
        // +X: sc = -rz, tc = -ry; -X: sc = +rz, tc = -ry.
        face = d.x >= 0.0 ? PositiveX : NegativeX;
        sc = d.x >= 0.0 ? -d.z : d.z;
        tc = -d.y;
        ma = ax;
    } else if (ay >= az) {
        // +Y: sc = +rx, tc = +rz; -Y: sc = +rx, tc = -rz.
        face = d.y >= 0.0 ? PositiveY : NegativeY;
        sc = d.x;
        tc = d.y >= 0.0 ? d.z : -d.z;
        ma = ay;
    } else {
        // +Z: sc = +rx, tc = -ry; -Z: sc = -rx, tc = -ry.
        face = d.z >= 0.0 ? PositiveZ : NegativeZ;
        sc = d.z >= 0.0 ? d.x : -d.x;
        tc = -d.y;
        ma = az;
    }
    // §8.13: from the major-axis plane to face coordinates in [0, 1]^2.
    return {face, (sc / ma + 1.0) / 2.0, (tc / ma + 1.0) / 2.0};
}

glm::dvec3 skyboxLookup(const CubeMap &cubeMap, const glm::dvec3 &direction)
{
    // t = 0 is the face image's top row, which is the image's first stored row.
    const CubeMapCoords c = cubeMapCoords(direction);
    const Image &face = cubeMap.faces[static_cast<std::size_t>(c.face)];
    return bilinearTexel(face, c.s * face.width, c.t * face.height, TexelWrap::ClampToEdge);
}

glm::dvec3 skyboxLookup(const std::optional<CubeMap> &cubeMap, const glm::dvec3 &direction)
{
    return cubeMap ? skyboxLookup(*cubeMap, direction) : glm::dvec3(0.0);
}

} // namespace rt::reference
