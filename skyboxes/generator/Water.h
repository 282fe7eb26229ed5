// A rippled water surface below the horizon that mirrors what lies above it.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>

namespace rt::skygen {

// What a sky model shows above the horizon, for the water to reflect.
using ColourAbove = glm::dvec3 (*)(const glm::dvec3 &direction);

struct WaterStyle {
    glm::dvec3 bodyColour; // the water's own colour, seen looking straight down
    double minReflectance; // reflectance looking straight down; Fresnel raises it toward the horizon
    double rippleSlope; // how far ripples tilt the surface normal
    double rippleLength; // ripple wavelength nearby, in eye heights above the water
    double calmDistance; // eye heights: ripples beyond this flatten out (a lake's sharp far mirror)
    std::uint32_t seed;
};

// The colour of the water seen along d (d.y < 0) by an eye one unit above it.
glm::dvec3 waterColour(const glm::dvec3 &d, const WaterStyle &style, ColourAbove above);

} // namespace rt::skygen
