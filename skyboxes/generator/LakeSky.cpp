#include "generator/LakeSky.h"

#include "generator/Angles.h"
#include "generator/Noise.h"
#include "generator/Terrain.h"
#include "generator/Water.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <cmath>

namespace rt::skygen {

namespace {

// High enough to be out of most renders' frame, low enough that its glow tints the
// sky to the right of the default view and its glitter path crosses the lake.
const glm::dvec3 sunDirection = directionAt(radians(35.0), radians(24.0));
const double sunRadius = radians(1.6); // about 3x the real sun, so it reads at 512 texels a face

const glm::dvec3 zenithBlue(0.13, 0.33, 0.74);
const glm::dvec3 horizonHaze(0.70, 0.82, 0.93);
const glm::dvec3 sunWhite(1.0, 0.97, 0.88);

// Three ranges, farthest (highest, hazy, snow-capped) to nearest (low forested shore).
const Ridge farRange {radians(0.6), radians(10.0), 16, radians(22.0), radians(1.8), 11U};
const Ridge midRange {radians(0.4), radians(4.5), 22, radians(12.0), radians(1.0), 17U};
const Ridge shoreHills {radians(0.3), radians(1.2), 40, radians(9.0), radians(0.5), 23U};

double smooth(double edge0, double edge1, double x)
{
    return glm::smoothstep(edge0, edge1, x);
}

glm::dvec3 clearSky(const glm::dvec3 &d)
{
    const double up = glm::clamp(d.y, 0.0, 1.0);
    glm::dvec3 sky = glm::mix(horizonHaze, zenithBlue, std::pow(up, 0.5));
    // Forward scattering around the sun: a wide warm haze and a tight bright halo.
    const double angle = angleBetween(d, sunDirection);
    sky += glm::dvec3(0.30, 0.26, 0.18) * std::exp(-angle * 3.5)
        + glm::dvec3(0.5, 0.45, 0.35) * std::exp(-angle * 25.0);
    return sky;
}

// Fair-weather cumulus on a flat layer overhead, lit from the sun's side.
glm::dvec3 withClouds(const glm::dvec3 &d, const glm::dvec3 &sky)
{
    if (d.y <= 0.0)
        return sky;
    // Where the ray meets a cloud layer at height 1; the +0.1 keeps the horizon finite.
    const glm::dvec3 layer(d.x / (d.y + 0.1), d.z / (d.y + 0.1), 0.0);
    const glm::dvec3 p = layer * 1.3 + glm::dvec3(3.7, 1.9, 0.0);
    // Clouds thin out into the haze toward the horizon.
    const double horizonFade = smooth(0.02, 0.3, d.y);
    if (horizonFade <= 0.0)
        return sky;
    const double density = fbm(p, 6, 101U);
    const double cover = smooth(0.50, 0.72, density) * horizonFade;
    if (cover <= 0.0)
        return sky;
    // Thinner toward the sun means lit: compare the density one step sunward.
    const glm::dvec3 toSun = glm::normalize(glm::dvec3(sunDirection.x, sunDirection.z, 0.0));
    const double sunward = fbm(p + toSun * 0.08, 6, 101U);
    const double lit = glm::clamp(0.65 + (density - sunward) * 9.0, 0.0, 1.0);
    const glm::dvec3 shade(0.60, 0.66, 0.76);
    const glm::dvec3 cloud = glm::mix(shade, glm::dvec3(1.0, 0.99, 0.96), lit);
    return glm::mix(sky, cloud, cover * 0.92);
}

glm::dvec3 withSun(const glm::dvec3 &d, const glm::dvec3 &sky)
{
    const double disc = smooth(sunRadius * 1.1, sunRadius * 0.9, angleBetween(d, sunDirection));
    return glm::mix(sky, sunWhite * 1.3, disc);
}

// How much light a mountain's face gets, 0 to 1: the flank on the sun's side is lit,
// and a mountain opposite the sun shows its lit face, one toward it its shaded face.
// The line between the flanks leans and wanders as it runs down from the summit, so
// that it reads as a ridge, not a seam.
double mountainLight(const SkylinePoint &skyline, double azimuth, double elevation, std::uint32_t seed)
{
    const double towardSun = std::sin(azimuthOf(sunDirection) - azimuth);
    const double facingAway = 0.5 - 0.5 * std::cos(azimuthOf(sunDirection) - azimuth);
    const double lean = 8.0 * (fbm(cylinderCoordinates(azimuth, elevation, 6.0), 3, seed) - 0.5);
    const double wander = radians(1.5) * (fbm(cylinderCoordinates(azimuth, elevation, 40.0), 4, seed + 1U) - 0.5);
    const double ridgeLine = lean * (skyline.elevation - elevation) + wander;
    const double side = glm::smoothstep(-radians(0.4), radians(0.4), skyline.flank + ridgeLine) * 2.0 - 1.0;
    return glm::clamp(0.25 + 0.35 * facingAway + 0.4 * side * towardSun, 0.0, 1.0);
}

// A range's face colour: `shade` where it gets no light, `lit` where it gets full light, mottled.
glm::dvec3 rangeColour(const SkylinePoint &skyline, double azimuth, double elevation, const glm::dvec3 &shade,
    const glm::dvec3 &lit, std::uint32_t seed)
{
    const double mottle = fbm(cylinderCoordinates(azimuth, elevation, 120.0), 4, seed + 7U) - 0.5;
    const double light = mountainLight(skyline, azimuth, elevation, seed);
    return glm::mix(shade, lit, glm::clamp(light + 0.35 * mottle, 0.0, 1.0));
}

// Mountains, painted nearest range first: each hides the ones behind it. Farther
// ranges take on more of the horizon haze (aerial perspective).
glm::dvec3 withMountains(const glm::dvec3 &d, const glm::dvec3 &sky)
{
    const double elevation = elevationOf(d);
    if (elevation >= farRange.baseElevation + farRange.peakElevation + farRange.roughness)
        return sky; // above any summit: skip the skylines
    const double azimuth = azimuthOf(d);
    const SkylinePoint shore = skylineAt(shoreHills, azimuth);
    if (elevation < shore.elevation) {
        // Forest: too small to show flanks, so only mottled, darker toward the waterline.
        const double mottle = fbm(cylinderCoordinates(azimuth, elevation, 150.0), 4, 31U);
        const double height = glm::clamp(elevation / shore.elevation, 0.0, 1.0);
        const glm::dvec3 forest = glm::mix(
            glm::dvec3(0.04, 0.08, 0.05), glm::dvec3(0.16, 0.26, 0.11), 0.25 + 0.5 * mottle * (0.5 + height));
        return glm::mix(forest, horizonHaze, 0.12);
    }
    const SkylinePoint mid = skylineAt(midRange, azimuth);
    if (elevation < mid.elevation) {
        const glm::dvec3 wooded = rangeColour(mid, azimuth, elevation, {0.10, 0.17, 0.16}, {0.30, 0.40, 0.25}, 37U);
        return glm::mix(wooded, horizonHaze, 0.35);
    }
    const SkylinePoint far = skylineAt(farRange, azimuth);
    if (elevation >= far.elevation)
        return sky;
    const double light = mountainLight(far, azimuth, elevation, 41U);
    glm::dvec3 rock = rangeColour(far, azimuth, elevation, {0.24, 0.28, 0.38}, {0.58, 0.56, 0.56}, 41U);
    // Snow above a wandering snowline, and on every summit's last degree.
    const double wander = fbm(cylinderCoordinates(azimuth, elevation, 40.0), 4, 43U) - 0.5;
    const double snowline = std::min(radians(6.0), far.elevation - radians(1.0)) + radians(2.5) * wander;
    const double snow = glm::smoothstep(snowline, snowline + radians(0.3), elevation);
    rock = glm::mix(rock, glm::mix(glm::dvec3(0.62, 0.68, 0.82), glm::dvec3(1.0, 0.99, 0.97), light), snow);
    return glm::mix(rock, horizonHaze, 0.42);
}

glm::dvec3 aboveWater(const glm::dvec3 &d)
{
    return withMountains(d, withSun(d, withClouds(d, clearSky(d))));
}

// A still lake: faint ripples nearby, a sharp mirror toward the far shore.
const WaterStyle lakeWater {glm::dvec3(0.03, 0.09, 0.11), 0.25, 0.08, 0.06, 1.0, 61U};

} // namespace

glm::dvec3 lakeSky(const glm::dvec3 &direction)
{
    if (direction.y >= 0.0)
        return aboveWater(direction);
    return waterColour(direction, lakeWater, aboveWater);
}

} // namespace rt::skygen
