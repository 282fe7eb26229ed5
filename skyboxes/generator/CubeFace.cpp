#include "generator/CubeFace.h"

#include <glm/geometric.hpp>

#include <stdexcept>

namespace rt::skygen {

glm::dvec3 cubeFaceDirection(int face, double s, double t)
{
    // OpenGL 4.6 §8.13, table 8.19, inverted. The lookup picks the face by the major
    // axis ma of d and takes s = (sc/|ma| + 1)/2, t = (tc/|ma| + 1)/2 with
    //   +X: sc = -z, tc = -y    -X: sc = +z, tc = -y
    //   +Y: sc = +x, tc = +z    -Y: sc = +x, tc = -z
    //   +Z: sc = +x, tc = -y    -Z: sc = -x, tc = -y
    // With |ma| = 1, sc = 2s - 1 and tc = 2t - 1 give the other two components.
    const double sc = 2.0 * s - 1.0;
    const double tc = 2.0 * t - 1.0;
    glm::dvec3 d;
    switch (face) {
    case 0:
        d = {1.0, -tc, -sc};
        break;
    case 1:
        d = {-1.0, -tc, sc};
        break;
    case 2:
        d = {sc, 1.0, tc};
        break;
    case 3:
        d = {sc, -1.0, -tc};
        break;
    case 4:
        d = {sc, -tc, 1.0};
        break;
    case 5:
        d = {-sc, -tc, -1.0};
        break;
    default:
        throw std::out_of_range("cube-map face index " + std::to_string(face) + " is not in 0..5");
    }
    return glm::normalize(d);
}

glm::dvec3 texelDirection(int face, int x, int y, int size)
{
    return cubeFaceDirection(face, (x + 0.5) / size, (y + 0.5) / size);
}

} // namespace rt::skygen
