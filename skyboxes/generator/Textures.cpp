#include "generator/Textures.h"

#include "generator/Angles.h"
#include "generator/Noise.h"

#include <glm/common.hpp>

#include <cmath>

namespace rt::skygen {

namespace {

double smooth(double edge0, double edge1, double x)
{
    return glm::smoothstep(edge0, edge1, x);
}

// The unit normal a sphere has where the tracers map (u, v): the inverse of
// u = 0.5 + atan2(n.x, n.z)/(2 pi), v = 0.5 + asin(n.y)/pi.
glm::dvec3 sphereNormal(double u, double v)
{
    const double longitude = (u - 0.5) * 2.0 * pi;
    const double latitude = (v - 0.5) * pi;
    return {std::sin(longitude) * std::cos(latitude), std::sin(latitude), std::cos(longitude) * std::cos(latitude)};
}

} // namespace

glm::dvec3 checkerTexture(double u, double v)
{
    const int squares = 8;
    const int i = static_cast<int>(std::floor(u * squares));
    const int j = static_cast<int>(std::floor(v * squares));
    return glm::dvec3((i + j) % 2 == 0 ? 0.1 : 0.9);
}

glm::dvec3 planetTexture(double u, double v)
{
    const glm::dvec3 n = sphereNormal(u, v);
    const double latitude = std::abs(std::asin(glm::clamp(n.y, -1.0, 1.0)));
    const double height = fbm(n * 1.8 + glm::dvec3(4.0), 7, 301U);
    const double seaLevel = 0.5;

    if (height < seaLevel) {
        // Ocean: shallow shelves near the coasts, deep blue offshore.
        const glm::dvec3 deep(0.02, 0.07, 0.24), shallow(0.06, 0.30, 0.46);
        glm::dvec3 ocean = glm::mix(deep, shallow, smooth(seaLevel - 0.04, seaLevel, height));
        const double seaIce = smooth(radians(74.0), radians(77.0), latitude + radians(30.0) * (height - 0.5));
        return glm::mix(ocean, glm::dvec3(0.86, 0.90, 0.95), seaIce);
    }
    // Land: climate from latitude and a moisture field, mountains from height.
    const double moisture = fbm(n * 3.1 + glm::dvec3(9.0), 5, 307U);
    const double tropics = smooth(radians(35.0), radians(10.0), latitude);
    const double dry = tropics * smooth(0.50, 0.40, moisture);
    glm::dvec3 land = glm::mix(glm::dvec3(0.16, 0.36, 0.12), glm::dvec3(0.10, 0.26, 0.10), smooth(0.4, 0.6, moisture));
    land = glm::mix(land, glm::dvec3(0.70, 0.58, 0.34), dry);
    land = glm::mix(land, glm::dvec3(0.42, 0.44, 0.34), smooth(radians(50.0), radians(62.0), latitude)); // tundra
    land = glm::mix(land, glm::dvec3(0.42, 0.34, 0.26), smooth(seaLevel + 0.10, seaLevel + 0.18, height)); // mountains
    land = glm::mix(land, glm::dvec3(0.93, 0.94, 0.96), smooth(seaLevel + 0.2, seaLevel + 0.24, height)); // peaks
    const double ice = smooth(radians(68.0), radians(71.0), latitude + radians(30.0) * (moisture - 0.5));
    return glm::mix(land, glm::dvec3(0.94, 0.96, 0.99), ice);
}

} // namespace rt::skygen
