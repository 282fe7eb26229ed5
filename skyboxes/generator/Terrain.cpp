#include "generator/Terrain.h"

#include "generator/Angles.h"
#include "generator/Noise.h"

#include <glm/vec3.hpp>

#include <cmath>

namespace rt::skygen {

namespace {

// a - b wrapped into [-pi, pi).
double angleDifference(double a, double b)
{
    const double d = std::fmod(a - b + pi, 2.0 * pi);
    return (d < 0.0 ? d + 2.0 * pi : d) - pi;
}

} // namespace

glm::dvec3 cylinderCoordinates(double azimuth, double elevation, double scale)
{
    return {std::cos(azimuth) * scale, std::sin(azimuth) * scale, elevation * scale};
}

SkylinePoint skylineAt(const Ridge &ridge, double azimuth)
{
    // The tallest of the mountains' profiles at this azimuth forms the skyline.
    SkylinePoint best {0.0, 0.0};
    double envelope = 0.0;
    for (int i = 0; i < ridge.mountains; ++i) {
        const double jitter = latticeValue({i, 0, 0}, ridge.seed) - 0.5;
        const double summit = (i + 0.5 + 1.4 * jitter) * (2.0 * pi / ridge.mountains);
        const double height = ridge.peakElevation * (0.25 + 0.75 * latticeValue({i, 1, 0}, ridge.seed));
        const double halfWidth = ridge.halfWidth * (0.5 + 1.1 * latticeValue({i, 2, 0}, ridge.seed));
        const double flank = angleDifference(azimuth, summit);
        const double x = std::abs(flank) / halfWidth;
        if (x >= 1.0)
            continue;
        // Concave flanks rising to a pointed summit, as eroded mountains have.
        const double profile = height * std::pow(1.0 - x, 1.6);
        if (profile > best.elevation) {
            best = {profile, flank};
            envelope = profile / ridge.peakElevation;
        }
    }
    // Crags: ridged noise (1 - |2n - 1|) along the skyline, larger on larger mountains.
    const double n = fbm(cylinderCoordinates(azimuth, 0.0, 30.0 / ridge.halfWidth), 5, ridge.seed + 101U);
    const double crags = ridge.roughness * std::sqrt(envelope) * (1.0 - std::abs(2.0 * n - 1.0));
    best.elevation += ridge.baseElevation + crags;
    return best;
}

} // namespace rt::skygen
