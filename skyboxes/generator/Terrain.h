// Distant mountain ranges around the horizon: a skyline height for every azimuth.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>

namespace rt::skygen {

// A ring of mountains: `mountains` peaks spread around the circle with seeded jitter
// in position, height and width, crags on their slopes.
struct Ridge {
    double baseElevation; // radians: the skyline never drops below this
    double peakElevation; // radians above the base that the tallest summit reaches
    int mountains; // summits around the full circle
    double halfWidth; // radians: a typical mountain's half-width at its foot
    double roughness; // radians: height of the crags on a mountain's slopes
    std::uint32_t seed;
};

struct SkylinePoint {
    double elevation; // radians: the skyline's height here
    double flank; // radians from the summit of the mountain that forms the skyline here, signed by azimuth
};

// The ridge's skyline at `azimuth`. Periodic in azimuth, so it closes on itself
// around the cube; never above baseElevation + peakElevation + roughness.
SkylinePoint skylineAt(const Ridge &ridge, double azimuth);

// Coordinates for texturing a skyline with noise, `scale` noise cells per radian:
// (azimuth, elevation) wrapped onto a cylinder, so the texture has no seam where
// azimuth jumps from pi to -pi.
glm::dvec3 cylinderCoordinates(double azimuth, double elevation, double scale);

} // namespace rt::skygen
