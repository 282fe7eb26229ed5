#include "generator/SunsetSky.h"

#include "generator/Angles.h"
#include "generator/Noise.h"
#include "generator/Water.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <cmath>

namespace rt::skygen {

namespace {

const glm::dvec3 sunDirection = directionAt(radians(-20.0), radians(3.5));
const double sunRadius = radians(2.0);

double smooth(double edge0, double edge1, double x)
{
    return glm::smoothstep(edge0, edge1, x);
}

// 1 facing the sun's azimuth, 0 facing away.
double towardSun(const glm::dvec3 &d)
{
    const double flat = std::sqrt(d.x * d.x + d.z * d.z);
    if (flat < 1e-9)
        return 0.5;
    const double sunFlat = std::sqrt(sunDirection.x * sunDirection.x + sunDirection.z * sunDirection.z);
    return 0.5 + 0.5 * (d.x * sunDirection.x + d.z * sunDirection.z) / (flat * sunFlat);
}

glm::dvec3 clearSky(const glm::dvec3 &d)
{
    const double up = glm::clamp(d.y, 0.0, 1.0);
    const double sunward = std::pow(towardSun(d), 2.0);
    // Three bands from horizon to zenith; the sun's side of the sky is the warmer one.
    const glm::dvec3 horizon = glm::mix(glm::dvec3(0.78, 0.36, 0.36), glm::dvec3(1.0, 0.58, 0.22), sunward);
    const glm::dvec3 middle = glm::mix(glm::dvec3(0.40, 0.20, 0.40), glm::dvec3(0.80, 0.32, 0.32), sunward);
    const glm::dvec3 zenith(0.12, 0.09, 0.26);
    const double h = std::pow(up, 0.6);
    glm::dvec3 sky = h < 0.35 ? glm::mix(horizon, middle, h / 0.35) : glm::mix(middle, zenith, (h - 0.35) / 0.65);
    const double angle = angleBetween(d, sunDirection);
    sky += glm::dvec3(0.55, 0.30, 0.10) * std::exp(-angle * 2.5) + glm::dvec3(0.6, 0.45, 0.2) * std::exp(-angle * 18.0);
    return sky;
}

// Long stratus bands; the sun below them lights their undersides orange and pink,
// far from it they are dusky purple against the sky.
glm::dvec3 withClouds(const glm::dvec3 &d, const glm::dvec3 &sky)
{
    if (d.y <= 0.0)
        return sky;
    const glm::dvec3 layer(d.x / (d.y + 0.06), d.z / (d.y + 0.06), 0.0);
    // Stretched 4:1 along x so the bands lie across the sun's direction.
    const glm::dvec3 p(layer.x * 0.35 + 7.1, layer.y * 1.4 + 2.3, 0.0);
    const double horizonFade = smooth(0.01, 0.12, d.y);
    if (horizonFade <= 0.0)
        return sky;
    const double density = fbm(p, 6, 201U);
    const double cover = smooth(0.48, 0.70, density) * horizonFade;
    if (cover <= 0.0)
        return sky;
    const double sunward = towardSun(d);
    const double angle = angleBetween(d, sunDirection);
    const glm::dvec3 underside = glm::mix(glm::dvec3(0.85, 0.32, 0.42), glm::dvec3(1.0, 0.62, 0.30), sunward);
    const glm::dvec3 glow = underside + glm::dvec3(0.4, 0.3, 0.1) * std::exp(-angle * 4.0);
    const glm::dvec3 dusk(0.22, 0.12, 0.24);
    // Thick cores let no light through: dark toward the middle of each cloud, lit at the rims.
    const double core = smooth(0.58, 0.85, density);
    const glm::dvec3 cloud = glm::mix(glow, dusk, core * (0.85 - 0.45 * sunward));
    return glm::mix(sky, cloud, cover);
}

glm::dvec3 withSun(const glm::dvec3 &d, const glm::dvec3 &sky)
{
    const double disc = smooth(sunRadius * 1.08, sunRadius * 0.92, angleBetween(d, sunDirection));
    return glm::mix(sky, glm::dvec3(1.0, 0.92, 0.65) * 1.2, disc);
}

glm::dvec3 aboveSea(const glm::dvec3 &d)
{
    return withSun(d, withClouds(d, clearSky(d)));
}

// An open sea: a steady swell all the way to the horizon spreads the sun into a glitter path.
const WaterStyle sea {glm::dvec3(0.06, 0.04, 0.10), 0.10, 0.05, 0.03, 1e6, 251U};

} // namespace

glm::dvec3 sunsetSky(const glm::dvec3 &direction)
{
    if (direction.y >= 0.0)
        return aboveSea(direction);
    return waterColour(direction, sea, aboveSea);
}

} // namespace rt::skygen
